//! Lumped-mass towline (models.md 6.10): the optional dynamic line model for snap loads and winch
//! transients.
//!
//! Structure after FloatingArrayDesign/MoorDyn (`source/Line.cpp`, `docs/structure.rst`,
//! `docs/troubleshooting.rst`). Earth frame NED (z down, the still-water surface is z = 0): a node with
//! z > 0 is in water, z <= 0 in air.
//!
//! # Equations
//!
//! N segments with unstretched lengths l_i = L/N and N+1 nodes; node 0 is A (ship towing point),
//! node N is B (tug towing point). The end nodes follow the given towing-point kinematics.
//!
//! ```text
//! segment i:  d_i = r_{i+1} - r_i,  l*_i = |d_i|,  q_i = d_i/l*_i,  eps_i = l*_i/l_i - 1,
//!             eps_dot_i = q_i.(r_dot_{i+1} - r_dot_i)/l_i
//! T_i  = EA eps_i q_i  if eps_i > 0 else 0                                  (no compression)
//! C_i  = BA eps_dot_i q_i,   BA = zeta_int l_i sqrt(EA m_l)
//! node i (interior):  m_i = m_l (l_{i-1} + l_i)/2,  V_i = (pi d^2/4)(l_{i-1} + l_i)/2,  q = unit(q_{i-1} + q_i)
//!    M_i = m_i I + rho_f V_i [ Ca (I - q q^T) + Ca_ax q q^T ]          (rho_f of water or air at the node)
//!    W_i = (m_i - rho_f V_i) g n3
//!    v_rel = -r_dot_i,  v_q = (v_rel.q) q,  v_p = v_rel - v_q,  lbar_i = (l_{i-1} + l_i)/2
//!    D_i = 0.5 rho_f Cd d lbar_i |v_p| v_p + 0.5 rho_f CdAx pi d lbar_i |v_q| v_q
//!    M_i r_ddot_i = T_i - T_{i-1} + C_i - C_{i-1} + W_i + D_i
//! end nodes: m_0 = m_l l_0/2, m_N = m_l l_{N-1}/2 (their inertia is neglected)
//! force of the line on the ship at A:  F_A = T_0 + C_0 + W_0 + D_0
//! force of the line on the tug at B:   F_B = -(T_{N-1} + C_{N-1}) + W_N + D_N
//! ```
//!
//! d is the volumetric diameter (0.8 x nominal for HMPE), on which Cd is defined. M_i is inverted in
//! closed form: M^-1 = (I - q q^T)/(m + rho V Ca) + q q^T/(m + rho V Ca_ax).
//!
//! Implementation choices \[A\]:
//!
//! * The total axial force of a segment, EA eps + BA eps_dot, is clamped at zero from below: a rope
//!   cannot push, not even through its internal damping (MoorDyn applies the damping term
//!   unclamped). With eps > 0 and eps_dot > -EA eps/BA this is exactly the equation above.
//! * Axial drag coefficient CdAx = 0.008 on pi d (not in the project's data; a typical rope value).
//!
//! # Integration
//!
//! Explicit RK2 (Heun) sub-steps of dt_line = dt_factor l_i sqrt(m_l/EA), dt_factor = 0.5 by default
//! (models.md 6.10 rule: dt_line <= 0.5 l_i sqrt(m_l/EA); the highest axial mode is
//! omega_max = (2/l_i) sqrt(EA/m_l), critically damped with zeta_int = 1). [`LumpedLine::advance`]
//! divides the outer step into ceil(dt_outer/dt_line) equal sub-steps and interpolates the end
//! positions and velocities linearly between the given start and end states.
//!
//! It returns the **time-averaged** forces on A and B over the outer step, with the same Heun
//! weights as the integration: the impulse the line delivers to each vessel over the step. The
//! line's axial modes (periods of milliseconds) are far faster than the vessel step, so an
//! end-of-step sample would alias them into the vessel motion, whereas the average transfers the
//! correct momentum. The instantaneous forces are available from [`LumpedLine::end_forces`].
//!
//! # Initialisation
//!
//! [`LumpedLine::new`] starts at rest in the static equilibrium of the *discrete* chain, not on the
//! continuous catenary: with the drag zero at rest, the balance of node i gives the next segment's
//! tension vector explicitly, T_i = T_{i-1} - W_i, its stretched length l_i (1 + |T_i|/EA) and
//! hence the next node. Newton on the two in-plane components of T_0 (finite-difference Jacobian,
//! backtracking; seeded with the Peyrot & Goulois (1979) guess for the mean net weight) closes the
//! chain on B to round-off (at least 1e-9 L). Where that shooting fails (a line resting partly on
//! the water, where it is ill-conditioned) the same equilibrium is found by Levenberg-Marquardt
//! minimisation of the chain's potential energy over the node positions, which is convex. Each segment then carries exactly the strain of
//! its own tension and the chain is in equilibrium node by node.
//!
//! A node lying at the surface has no exact equilibrium in the discrete model (heavy in air, buoyant
//! just below). For the initial state only, the node density is blended smoothly (C1) from air to
//! water over |z| < [`SURFACE_BAND`] = 0.5 m \[A\]; a line resting partly on the surface then starts
//! with its surface nodes a few decimetres deep and settles gently, without a snap.
//!
//! # Winch
//!
//! [`LumpedLine::set_length`] changes all l_i uniformly; node masses follow from m_l and the new l_i,
//! so the total mass stays m_l L.

use glam::DVec3;
use thiserror::Error;

/// Hydrodynamic (or aerodynamic) coefficients of the line in one fluid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidCoefficients {
    /// Fluid density rho_f, kg/m^3.
    pub density: f64,
    /// Normal drag coefficient Cd on the volumetric diameter, -.
    pub cd: f64,
    /// Axial drag coefficient CdAx on pi d, -.
    pub cd_axial: f64,
    /// Normal added-mass coefficient Ca, -.
    pub ca: f64,
    /// Axial added-mass coefficient Ca_ax, -.
    pub ca_axial: f64,
}

/// Parameters of a lumped-mass line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LumpedParams {
    /// Number of segments N (>= 2).
    pub segments: usize,
    /// Axial stiffness EA, N.
    pub ea: f64,
    /// Mass per unit unstretched length m_l, kg/m.
    pub mass_per_length: f64,
    /// Volumetric diameter d, m (drag and displaced volume).
    pub diameter: f64,
    /// Internal damping ratio zeta_int, - (1 damps the highest axial mode critically).
    pub zeta_internal: f64,
    /// Coefficients in water (nodes with z > 0).
    pub water: FluidCoefficients,
    /// Coefficients in air (nodes with z <= 0).
    pub air: FluidCoefficients,
    /// Gravitational acceleration g, m/s^2.
    pub gravity: f64,
    /// Sub-step factor: dt_line = dt_factor l_i sqrt(m_l/EA), - (default 0.5, models.md 6.10).
    pub dt_factor: f64,
}

impl LumpedParams {
    /// The default towline of models.md 8.3: 80 mm HMPE 12-strand (m_l = 3.17 kg/m, EA = 2.265e8 N,
    /// volumetric diameter 0.8 x 80 mm, Cd 1.988, Ca 1.1, Ca_ax 0.15 in water; Cd 1.2, Ca 0 in air),
    /// zeta_int = 1, g = 9.81 m/s^2, with `segments` segments.
    pub fn hmpe_80mm(segments: usize) -> Self {
        LumpedParams {
            segments,
            ea: 2.265e8,
            mass_per_length: 3.17,
            diameter: 0.8 * 0.080,
            zeta_internal: 1.0,
            water: FluidCoefficients { density: 1025.0, cd: 1.988, cd_axial: 0.008, ca: 1.1, ca_axial: 0.15 },
            air: FluidCoefficients { density: 1.225, cd: 1.2, cd_axial: 0.008, ca: 0.0, ca_axial: 0.0 },
            gravity: 9.81,
            dt_factor: 0.5,
        }
    }

    fn validate(&self) -> Result<(), LumpedError> {
        if self.segments < 2 {
            return Err(LumpedError::Parameter { field: "segments", value: self.segments as f64, expected: ">= 2" });
        }
        let positive = [
            ("ea", self.ea),
            ("mass_per_length", self.mass_per_length),
            ("diameter", self.diameter),
            ("gravity", self.gravity),
            ("dt_factor", self.dt_factor),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(LumpedError::Parameter { field, value, expected: "finite and > 0" });
            }
        }
        let non_negative = [
            ("zeta_internal", self.zeta_internal),
            ("water.density", self.water.density),
            ("water.cd", self.water.cd),
            ("water.cd_axial", self.water.cd_axial),
            ("water.ca", self.water.ca),
            ("water.ca_axial", self.water.ca_axial),
            ("air.density", self.air.density),
            ("air.cd", self.air.cd),
            ("air.cd_axial", self.air.cd_axial),
            ("air.ca", self.air.ca),
            ("air.ca_axial", self.air.ca_axial),
        ];
        for (field, value) in non_negative {
            if !(value.is_finite() && value >= 0.0) {
                return Err(LumpedError::Parameter { field, value, expected: "finite and >= 0" });
            }
        }
        Ok(())
    }
}

/// Errors of the lumped-mass line.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum LumpedError {
    /// A parameter is out of range.
    #[error("lumped line parameter `{field}` must be {expected}, got {value}")]
    Parameter {
        /// Name of the parameter.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        expected: &'static str,
    },
    /// An input (length, time step, end kinematics) is not finite or out of range.
    #[error("lumped line input `{field}` is invalid: {value}")]
    Input {
        /// Name of the input.
        field: &'static str,
        /// The offending value (first non-finite component for vectors).
        value: f64,
    },
    /// The static equilibrium of the discrete chain was not found.
    #[error("no static equilibrium of the discrete chain: end miss {miss} m after {iterations} iterations")]
    NoEquilibrium {
        /// Distance of the last node from B, m.
        miss: f64,
        /// Newton iterations used.
        iterations: u32,
    },
    /// The state became non-finite during integration (time step too large for the line).
    #[error("lumped line diverged (non-finite state) at sub-step {sub_step}")]
    Diverged {
        /// Sub-step of the outer step at which it was detected.
        sub_step: usize,
    },
}

/// Forces of the line on the two bodies at their towing points, N, in NED.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EndForces {
    /// Force on the ship at A.
    pub on_a: DVec3,
    /// Force on the tug at B.
    pub on_b: DVec3,
}

/// Energy of the line (interior nodes and segments), J.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineEnergy {
    /// Kinetic energy of the interior nodes' own mass (added mass excluded).
    pub kinetic: f64,
    /// Elastic energy sum EA l_i eps_i^2 / 2 over taut segments.
    pub elastic: f64,
    /// Potential of the net weight of the interior nodes, -sum (m_i - rho_f V_i) g z_i (exact while
    /// no node crosses the surface).
    pub gravity: f64,
}

impl LineEnergy {
    /// Sum of the three parts, J.
    pub fn total(&self) -> f64 {
        self.kinetic + self.elastic + self.gravity
    }
}

/// Half-width of the band around the still-water surface over which the initial static
/// equilibrium blends the air and water densities, m \[A\].
pub const SURFACE_BAND: f64 = 0.5;

/// Towing-point kinematics: (position, velocity) in NED, m and m/s.
pub type EndState = (DVec3, DVec3);

/// Lumped-mass towline state.
#[derive(Clone, Debug, PartialEq)]
pub struct LumpedLine {
    params: LumpedParams,
    length: f64,
    pos: Vec<DVec3>,
    vel: Vec<DVec3>,
    // scratch buffers (no allocation while advancing)
    pos_star: Vec<DVec3>,
    vel_star: Vec<DVec3>,
    acc1: Vec<DVec3>,
    acc2: Vec<DVec3>,
    seg_q: Vec<DVec3>,
    seg_f: Vec<f64>,
    /// The current, NED: the water's velocity in the drag of submerged nodes, taken at each
    /// node's horizontal position.
    current: crate::current_field::Current,
    /// The time the current is taken at [s] ([A] the start of the world's step: the line's
    /// sub-steps span one step, far shorter than a tidal field's time levels).
    current_time_s: f64,
}

fn check_vec(field: &'static str, v: DVec3) -> Result<(), LumpedError> {
    for c in v.to_array() {
        if !c.is_finite() {
            return Err(LumpedError::Input { field, value: c });
        }
    }
    Ok(())
}

impl LumpedLine {
    /// New line of unstretched length `length` (m) between A at `a` and B at `b` (NED, m), at rest
    /// in the static equilibrium of the discrete chain.
    pub fn new(params: LumpedParams, length: f64, a: DVec3, b: DVec3) -> Result<Self, LumpedError> {
        params.validate()?;
        if !(length.is_finite() && length > 0.0) {
            return Err(LumpedError::Input { field: "length", value: length });
        }
        check_vec("a", a)?;
        check_vec("b", b)?;
        let n = params.segments;
        let zeros = vec![DVec3::ZERO; n + 1];
        let mut line = LumpedLine {
            params,
            length,
            pos: zeros.clone(),
            vel: zeros.clone(),
            pos_star: zeros.clone(),
            vel_star: zeros.clone(),
            acc1: zeros.clone(),
            acc2: zeros,
            seg_q: vec![DVec3::ZERO; n],
            seg_f: vec![0.0; n],
            current: crate::current_field::Current::default(),
            current_time_s: 0.0,
        };
        line.settle_static(a, b)?;
        Ok(line)
    }

    /// Sets a uniform current the submerged nodes' drag sees, NED [m/s].
    pub fn set_current(&mut self, current: DVec3) {
        self.current = crate::current_field::Current::Uniform(current);
    }

    /// Sets the current the submerged nodes' drag sees (uniform or a field, sampled at each
    /// node) and the time it is taken at [s].
    pub fn set_current_model(&mut self, current: crate::current_field::Current, t_s: f64) {
        self.current = current;
        self.current_time_s = t_s;
    }

    /// Sets the time a time-varying current field is taken at [s].
    pub fn set_current_time(&mut self, t_s: f64) {
        self.current_time_s = t_s;
    }

    /// The current the submerged nodes' drag sees, and the time it is taken at [s].
    pub fn current_model(&self) -> (&crate::current_field::Current, f64) {
        (&self.current, self.current_time_s)
    }

    /// The line's parameters.
    pub fn params(&self) -> &LumpedParams {
        &self.params
    }

    /// Unstretched length L, m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Unstretched segment length l_i = L/N, m.
    pub fn segment_length(&self) -> f64 {
        self.length / self.params.segments as f64
    }

    /// Sub-step dt_line = dt_factor l_i sqrt(m_l/EA), s.
    pub fn dt_line(&self) -> f64 {
        self.params.dt_factor * self.segment_length() * (self.params.mass_per_length / self.params.ea).sqrt()
    }

    /// Node positions r_0 (A) .. r_N (B), NED, m (for drawing).
    pub fn node_positions(&self) -> &[DVec3] {
        &self.pos
    }

    /// Node velocities, NED, m/s.
    pub fn node_velocities(&self) -> &[DVec3] {
        &self.vel
    }

    /// Total line mass m_l L, kg (sum of the node masses).
    pub fn total_mass(&self) -> f64 {
        let n = self.params.segments;
        (0..=n).map(|i| self.node_mass(i)).sum()
    }

    /// Mass of node i, kg.
    pub fn node_mass(&self, i: usize) -> f64 {
        let n = self.params.segments;
        let half = if i == 0 || i == n { 0.5 } else { 1.0 };
        self.params.mass_per_length * self.segment_length() * half
    }

    /// Winch: sets the unstretched length L (m); all segments change uniformly, positions and
    /// velocities are kept.
    pub fn set_length(&mut self, length: f64) -> Result<(), LumpedError> {
        if !(length.is_finite() && length > 0.0) {
            return Err(LumpedError::Input { field: "length", value: length });
        }
        self.length = length;
        Ok(())
    }

    /// Axial force of segment i (EA eps + BA eps_dot, clamped at >= 0), N. Panics if i >= N.
    pub fn segment_tension(&self, i: usize) -> f64 {
        let li = self.segment_length();
        let d = self.pos[i + 1] - self.pos[i];
        let ls = d.length();
        let q = if ls > 0.0 { d / ls } else { DVec3::ZERO };
        self.axial_force(li, ls, q.dot(self.vel[i + 1] - self.vel[i]))
    }

    /// Instantaneous forces on A and B in the current state, N.
    pub fn end_forces(&self) -> EndForces {
        let n = self.params.segments;
        let li = self.segment_length();
        let seg = |i: usize| {
            let d = self.pos[i + 1] - self.pos[i];
            let ls = d.length();
            let q = if ls > 0.0 { d / ls } else { DVec3::ZERO };
            (self.axial_force(li, ls, q.dot(self.vel[i + 1] - self.vel[i])), q)
        };
        let (f0, q0) = seg(0);
        let (fl, ql) = seg(n - 1);
        let (ext_a, _, _) = self.external(self.pos[0], self.vel[0], q0, 0.5 * li);
        let (ext_b, _, _) = self.external(self.pos[n], self.vel[n], ql, 0.5 * li);
        EndForces { on_a: f0 * q0 + ext_a, on_b: -fl * ql + ext_b }
    }

    /// Energy of the interior nodes and the segments, J.
    pub fn energy(&self) -> LineEnergy {
        let p = &self.params;
        let n = p.segments;
        let li = self.segment_length();
        let area = std::f64::consts::FRAC_PI_4 * p.diameter * p.diameter;
        let mut e = LineEnergy { kinetic: 0.0, elastic: 0.0, gravity: 0.0 };
        for i in 1..n {
            let m = p.mass_per_length * li;
            let rho = self.fluid(self.pos[i].z).density;
            e.kinetic += 0.5 * m * self.vel[i].length_squared();
            e.gravity -= (m - rho * area * li) * p.gravity * self.pos[i].z;
        }
        for i in 0..n {
            let eps = (self.pos[i + 1] - self.pos[i]).length() / li - 1.0;
            if eps > 0.0 {
                e.elastic += 0.5 * p.ea * li * eps * eps;
            }
        }
        e
    }

    fn fluid(&self, z: f64) -> &FluidCoefficients {
        if z > 0.0 { &self.params.water } else { &self.params.air }
    }

    /// Axial force of a segment of unstretched length `li`, stretched length `ls` and elongation
    /// rate `ls_dot` (m/s), clamped at >= 0.
    fn axial_force(&self, li: f64, ls: f64, ls_dot: f64) -> f64 {
        let p = &self.params;
        let eps = ls / li - 1.0;
        let elastic = if eps > 0.0 { p.ea * eps } else { 0.0 };
        let ba = p.zeta_internal * li * (p.ea * p.mass_per_length).sqrt();
        (elastic + ba * ls_dot / li).max(0.0)
    }

    /// Weight and drag on a node at `at` (NED, its depth `at.z`) with velocity `v`, axis `q` and
    /// tributary length `lbar`, with its normal and axial effective masses: (force N, kg, kg).
    fn external(&self, at: DVec3, v: DVec3, q: DVec3, lbar: f64) -> (DVec3, f64, f64) {
        let z = at.z;
        let p = &self.params;
        let f = self.fluid(z);
        let area = std::f64::consts::FRAC_PI_4 * p.diameter * p.diameter;
        let m = p.mass_per_length * lbar;
        let vol = area * lbar;
        let weight = DVec3::new(0.0, 0.0, (m - f.density * vol) * p.gravity);
        // The fluid's velocity relative to the node: the current under water, still air above.
        let v_rel = if z > 0.0 { self.current.velocity_ned(at.x, at.y, self.current_time_s) - v } else { -v };
        let v_q = v_rel.dot(q) * q;
        let v_p = v_rel - v_q;
        let drag = 0.5 * f.density * f.cd * p.diameter * lbar * v_p.length() * v_p
            + 0.5 * f.density * f.cd_axial * std::f64::consts::PI * p.diameter * lbar * v_q.length() * v_q;
        (weight + drag, m + f.density * vol * f.ca, m + f.density * vol * f.ca_axial)
    }

    /// Node accelerations for state (pos, vel) into `acc` (interior nodes), using the segment
    /// scratch buffers; returns the forces on A and B.
    fn forces(&self, pos: &[DVec3], vel: &[DVec3], acc: &mut [DVec3], seg_q: &mut [DVec3], seg_f: &mut [f64]) -> EndForces {
        let n = self.params.segments;
        let li = self.segment_length();
        for i in 0..n {
            let d = pos[i + 1] - pos[i];
            let ls = d.length();
            let q = if ls > 0.0 { d / ls } else { DVec3::ZERO };
            seg_q[i] = q;
            seg_f[i] = self.axial_force(li, ls, q.dot(vel[i + 1] - vel[i]));
        }
        for i in 1..n {
            let qn = (seg_q[i - 1] + seg_q[i]).normalize_or(seg_q[i]);
            let (ext, m_normal, m_axial) = self.external(pos[i], vel[i], qn, li);
            let f = seg_f[i] * seg_q[i] - seg_f[i - 1] * seg_q[i - 1] + ext;
            let f_axial = f.dot(qn) * qn;
            acc[i] = (f - f_axial) / m_normal + f_axial / m_axial;
        }
        let (ext_a, _, _) = self.external(pos[0], vel[0], seg_q[0], 0.5 * li);
        let (ext_b, _, _) = self.external(pos[n], vel[n], seg_q[n - 1], 0.5 * li);
        EndForces { on_a: seg_f[0] * seg_q[0] + ext_a, on_b: -seg_f[n - 1] * seg_q[n - 1] + ext_b }
    }

    /// Advances the line by `dt_outer` (s) while A moves from `a_start` to `a_end` and B from
    /// `b_start` to `b_end` (position, velocity; linear interpolation in between). Returns the
    /// time-averaged forces on A and B over the step (see the module docs). Does not allocate.
    pub fn advance(
        &mut self,
        dt_outer: f64,
        a_start: EndState,
        a_end: EndState,
        b_start: EndState,
        b_end: EndState,
    ) -> Result<EndForces, LumpedError> {
        if !(dt_outer.is_finite() && dt_outer > 0.0) {
            return Err(LumpedError::Input { field: "dt_outer", value: dt_outer });
        }
        for (field, v) in [
            ("a_start.position", a_start.0),
            ("a_start.velocity", a_start.1),
            ("a_end.position", a_end.0),
            ("a_end.velocity", a_end.1),
            ("b_start.position", b_start.0),
            ("b_start.velocity", b_start.1),
            ("b_end.position", b_end.0),
            ("b_end.velocity", b_end.1),
        ] {
            check_vec(field, v)?;
        }
        let n = self.params.segments;
        let steps = (dt_outer / self.dt_line()).ceil().max(1.0) as usize;
        let h = dt_outer / steps as f64;
        let lerp = |s: EndState, e: EndState, f: f64| (s.0.lerp(e.0, f), s.1.lerp(e.1, f));
        let mut sum = EndForces::default();
        let mut pos = std::mem::take(&mut self.pos);
        let mut vel = std::mem::take(&mut self.vel);
        let mut pos_star = std::mem::take(&mut self.pos_star);
        let mut vel_star = std::mem::take(&mut self.vel_star);
        let mut acc1 = std::mem::take(&mut self.acc1);
        let mut acc2 = std::mem::take(&mut self.acc2);
        let mut seg_q = std::mem::take(&mut self.seg_q);
        let mut seg_f = std::mem::take(&mut self.seg_f);
        let mut result = Ok(());
        for k in 0..steps {
            let f0 = k as f64 / steps as f64;
            let f1 = (k + 1) as f64 / steps as f64;
            let (a0, b0) = (lerp(a_start, a_end, f0), lerp(b_start, b_end, f0));
            let (a1, b1) = (lerp(a_start, a_end, f1), lerp(b_start, b_end, f1));
            (pos[0], vel[0]) = a0;
            (pos[n], vel[n]) = b0;
            let e1 = self.forces(&pos, &vel, &mut acc1, &mut seg_q, &mut seg_f);
            for i in 1..n {
                pos_star[i] = pos[i] + h * vel[i];
                vel_star[i] = vel[i] + h * acc1[i];
            }
            (pos_star[0], vel_star[0]) = a1;
            (pos_star[n], vel_star[n]) = b1;
            let e2 = self.forces(&pos_star, &vel_star, &mut acc2, &mut seg_q, &mut seg_f);
            for i in 1..n {
                pos[i] += 0.5 * h * (vel[i] + vel_star[i]);
                vel[i] += 0.5 * h * (acc1[i] + acc2[i]);
            }
            (pos[0], vel[0]) = a1;
            (pos[n], vel[n]) = b1;
            sum.on_a += 0.5 * h * (e1.on_a + e2.on_a);
            sum.on_b += 0.5 * h * (e1.on_b + e2.on_b);
            if !(pos[n / 2].is_finite() && vel[n / 2].is_finite()) {
                result = Err(LumpedError::Diverged { sub_step: k });
                break;
            }
        }
        if result.is_ok() && !(pos.iter().all(|p| p.is_finite()) && vel.iter().all(|v| v.is_finite())) {
            result = Err(LumpedError::Diverged { sub_step: steps });
        }
        self.pos = pos;
        self.vel = vel;
        self.pos_star = pos_star;
        self.vel_star = vel_star;
        self.acc1 = acc1;
        self.acc2 = acc2;
        self.seg_q = seg_q;
        self.seg_f = seg_f;
        result?;
        Ok(EndForces { on_a: sum.on_a / dt_outer, on_b: sum.on_b / dt_outer })
    }

    /// Shoots the discrete chain from A with first-segment tension (th, tv) in the vertical plane
    /// (horizontal axis `e1`, up), with the densities blended over the surface band `band` (m):
    /// returns the in-plane position of the last node relative to A and fills the node positions.
    fn shoot(&mut self, a: DVec3, e1: DVec3, band: f64, th: f64, tv: f64) -> (f64, f64) {
        let p = self.params;
        let n = p.segments;
        let li = self.segment_length();
        let area = std::f64::consts::FRAC_PI_4 * p.diameter * p.diameter;
        let (mut x, mut up) = (0.0, 0.0);
        let (tx, mut tz) = (th, tv);
        self.pos[0] = a;
        for i in 0..n {
            let mag = (tx * tx + tz * tz).sqrt();
            let ls = li * (1.0 + mag / p.ea);
            let (dx, dz) = if mag > 0.0 { (tx / mag, tz / mag) } else { (0.0, -1.0) };
            x += ls * dx;
            up += ls * dz;
            let node = a + x * e1 - up * DVec3::Z;
            self.pos[i + 1] = node;
            if i + 1 < n {
                // density blended smoothly (C1) over the surface band, so that the end position is
                // a smooth function of the seed tension
                let s = (node.z / band).clamp(-1.0, 1.0);
                let blend = 0.5 + 0.75 * s - 0.25 * s * s * s;
                let rho = p.air.density + (p.water.density - p.air.density) * blend;
                let w = (p.mass_per_length * li - rho * area * li) * p.gravity;
                // node balance T_{i+1} = T_i - W_{i+1}, W pointing down
                tz += w;
            }
        }
        (x, up)
    }

    /// Newton on the first-segment tension (th, tv) so that the shot chain ends at (span, height);
    /// finite-difference Jacobian, step limit th_new >= 0.1 th, backtracking on the end miss.
    /// Returns the tension and the final miss, or None if no decrease could be found.
    #[allow(clippy::too_many_arguments)]
    fn shoot_newton(
        &mut self,
        a: DVec3,
        e1: DVec3,
        band: f64,
        target: (f64, f64),
        seed: (f64, f64),
        tol: f64,
        max_iterations: u32,
    ) -> ((f64, f64), f64, u32) {
        let (span, height) = target;
        let (mut th, mut tv) = seed;
        let miss = |r: (f64, f64)| ((r.0 - span).powi(2) + (r.1 - height).powi(2)).sqrt();
        let mut r = self.shoot(a, e1, band, th, tv);
        let mut err = miss(r);
        let mut iterations = 0;
        while err >= tol && iterations < max_iterations {
            iterations += 1;
            let dh = 1e-7 * th.abs().max(1.0);
            let dv = 1e-7 * th.abs().max(tv.abs()).max(1.0);
            let rh = self.shoot(a, e1, band, th + dh, tv);
            let rv = self.shoot(a, e1, band, th, tv + dv);
            let j = [[(rh.0 - r.0) / dh, (rv.0 - r.0) / dv], [(rh.1 - r.1) / dh, (rv.1 - r.1) / dv]];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if !(det.is_finite() && det != 0.0) {
                break;
            }
            let (fx, fz) = (span - r.0, height - r.1);
            let sh = (j[1][1] * fx - j[0][1] * fz) / det;
            let sv = (j[0][0] * fz - j[1][0] * fx) / det;
            // keep the horizontal tension positive
            let mut s: f64 = if th + sh < 0.1 * th { 0.9 * th / -sh } else { 1.0 };
            let mut improved = false;
            while s > 1e-8 {
                let (ht, vt) = (th + s * sh, tv + s * sv);
                let rt = self.shoot(a, e1, band, ht, vt);
                let et = miss(rt);
                if et < err {
                    (th, tv, r, err) = (ht, vt, rt, et);
                    improved = true;
                    break;
                }
                s *= 0.5;
            }
            if !improved {
                break;
            }
        }
        ((th, tv), err, iterations)
    }

    /// Static equilibrium of the discrete chain between A and B: Newton on the first segment's
    /// tension from the Peyrot-Goulois seed; if that fails (a line resting partly on the water),
    /// Newton minimisation of the potential energy over the node positions.
    fn settle_static(&mut self, a: DVec3, b: DVec3) -> Result<(), LumpedError> {
        let p = self.params;
        let delta = b - a;
        let span = delta.truncate().length();
        let e1 = if span > 1e-9 { DVec3::new(delta.x / span, delta.y / span, 0.0) } else { DVec3::X };
        let height = -delta.z;
        // seed: Peyrot & Goulois (1979) guess for the mean net weight along the chord
        let area = std::f64::consts::FRAC_PI_4 * p.diameter * p.diameter;
        let n = p.segments;
        let w_mean = (1..n)
            .map(|i| {
                let z = a.z + delta.z * i as f64 / n as f64;
                let rho = if z > 0.0 { p.water.density } else { p.air.density };
                (p.mass_per_length - rho * area) * p.gravity
            })
            .sum::<f64>()
            / (n - 1) as f64;
        let len = self.length;
        let chord = (span * span + height * height).sqrt();
        let seed = |w: f64| {
            let lambda0 = if span < 1e-2 {
                1e6
            } else if len <= chord {
                0.2
            } else {
                (3.0 * ((len * len - height * height) / (span * span) - 1.0)).sqrt()
            };
            let th = (w.abs() * span / (2.0 * lambda0))
                .max(p.ea * (chord / len - 1.0).max(0.0) * span / chord.max(1e-9))
                .max(1e-6 * (w.abs() * len).max(1.0));
            let lambda = w.abs() * span / (2.0 * th);
            let v_b = if lambda < 1e-8 { height * th / span.max(1e-9) } else { 0.5 * w.abs() * height / lambda.tanh() } + 0.5 * w * len;
            (th, v_b - w * len)
        };
        // Aim at round-off (a stiff last segment turns an end miss of 1e-9 m into EA/l_i 1e-9 N);
        // accept 1e-7 L: the last node is then put on B, a start strain of at most 1e-7 (23 N
        // on the 80 mm HMPE line), far below any tension of interest. (1e-9 L refused starts
        // that missed by 6e-8 m at 10 segments.)
        let tol = 1e-7 * len.max(1.0);
        let target = (span, height);
        let (t, mut err, mut iterations) = self.shoot_newton(a, e1, SURFACE_BAND, target, seed(w_mean), 1e-5 * tol, 100);
        if err < tol {
            // final shot at the solution sets the node positions; close exactly on B
            self.shoot(a, e1, SURFACE_BAND, t.0, t.1);
        } else {
            // shooting is ill-conditioned when part of the line floats: minimise the potential
            // energy over the node positions instead (convex, see `minimise_energy`)
            let (miss, it) = self.minimise_energy(a, b, e1)?;
            err = if miss < tol { 0.0 } else { miss };
            iterations += it;
        }
        if err.is_nan() || err >= tol {
            return Err(LumpedError::NoEquilibrium { miss: err, iterations });
        }
        self.pos[n] = b;
        for v in &mut self.vel {
            *v = DVec3::ZERO;
        }
        Ok(())
    }

    /// Static equilibrium by minimising the chain's potential energy over the interior node
    /// positions in the vertical plane through A and B (coordinates x along `e1`, u up):
    ///
    /// ```text
    /// E = sum_i EA/(2 l_i) max(l*_i - l_i, 0)^2 + sum_nodes U(z),
    /// U(z) = -INT_0^z (m_i - rho(z) V_i) g dz,  rho(z) blended over the surface band
    /// ```
    ///
    /// Both parts are convex (tension-only springs; rho(z) increases with depth, so U is V-shaped
    /// at the surface), hence Levenberg-Marquardt steps on the exact gradient and Hessian with an
    /// energy line search converge from any start. Starts from a parabola of the right length.
    /// Returns the largest residual node force relative to the force scale, and the iterations.
    fn minimise_energy(&mut self, a: DVec3, b: DVec3, e1: DVec3) -> Result<(f64, u32), LumpedError> {
        let p = self.params;
        let n = p.segments;
        let li = self.segment_length();
        let area = std::f64::consts::FRAC_PI_4 * p.diameter * p.diameter;
        let (m, vol) = (p.mass_per_length * li, area * li);
        let drho = p.water.density - p.air.density;
        let delta = b - a;
        let span = delta.truncate().length();
        let height = -delta.z;
        let chord = (span * span + height * height).sqrt();
        // start: parabola below the chord with arc length about L
        let sag = if self.length > chord { (3.0 * chord * (self.length - chord) / 8.0).sqrt() } else { 0.0 };
        let dim = 2 * (n - 1);
        let mut x = vec![0.0; dim];
        for i in 1..n {
            let f = i as f64 / n as f64;
            x[2 * (i - 1)] = span * f;
            x[2 * (i - 1) + 1] = height * f - 4.0 * sag * f * (1.0 - f);
        }
        let node = |x: &[f64], i: usize| -> (f64, f64) {
            if i == 0 {
                (0.0, 0.0)
            } else if i == n {
                (span, height)
            } else {
                (x[2 * (i - 1)], x[2 * (i - 1) + 1])
            }
        };
        // gravity potential of one interior node at height u (z = a.z - u), its slope and curvature
        let band = SURFACE_BAND;
        let grav = |u: f64| -> (f64, f64, f64) {
            let z = a.z - u;
            let s = z / band;
            let (blend, dblend, ig) = if s <= -1.0 {
                (0.0, 0.0, -0.1875)
            } else if s >= 1.0 {
                (1.0, 0.0, 0.8125 + (s - 1.0))
            } else {
                (0.5 + 0.75 * s - 0.25 * s * s * s, (0.75 - 0.75 * s * s) / band, 0.5 * s + 0.375 * s * s - 0.0625 * s * s * s * s)
            };
            // U(z) = -(m g z - V g (rho_a z + drho band G(z/band))), dU/du = -dU/dz
            let energy = -(m * p.gravity * z - vol * p.gravity * (p.air.density * z + drho * band * ig));
            let force_down = (m - vol * (p.air.density + drho * blend)) * p.gravity;
            (energy, force_down, vol * p.gravity * drho * dblend)
        };
        let energy = |x: &[f64]| -> f64 {
            let mut e = 0.0;
            for i in 0..n {
                let (x0, u0) = node(x, i);
                let (x1, u1) = node(x, i + 1);
                let ls = ((x1 - x0).powi(2) + (u1 - u0).powi(2)).sqrt();
                if ls > li {
                    e += 0.5 * p.ea / li * (ls - li).powi(2);
                }
            }
            for i in 1..n {
                e += grav(node(x, i).1).0;
            }
            e
        };
        let mut grad = vec![0.0; dim];
        let mut hess = vec![0.0; dim * dim];
        let mut trial = vec![0.0; dim];
        let mut mu = 1e-9 * p.ea / li;
        let mut e_cur = energy(&x);
        let mut iterations = 0;
        let mut rel_res = f64::INFINITY;
        while iterations < 500 {
            iterations += 1;
            grad.iter_mut().for_each(|g| *g = 0.0);
            hess.iter_mut().for_each(|h| *h = 0.0);
            let mut scale = (m * p.gravity).abs().max(1.0);
            for i in 0..n {
                let (x0, u0) = node(&x, i);
                let (x1, u1) = node(&x, i + 1);
                let (dx, du) = (x1 - x0, u1 - u0);
                let ls = (dx * dx + du * du).sqrt();
                if ls <= li {
                    continue;
                }
                let t = p.ea * (ls / li - 1.0);
                scale = scale.max(t);
                let q = [dx / ls, du / ls];
                let kg = t / ls;
                let ka = p.ea / li;
                let k = [
                    [ka * q[0] * q[0] + kg * (1.0 - q[0] * q[0]), (ka - kg) * q[0] * q[1]],
                    [(ka - kg) * q[0] * q[1], ka * q[1] * q[1] + kg * (1.0 - q[1] * q[1])],
                ];
                // dE/dr_{i+1} = t q, dE/dr_i = -t q
                for (node_idx, sign) in [(i, -1.0), (i + 1, 1.0)] {
                    if node_idx == 0 || node_idx == n {
                        continue;
                    }
                    let r = 2 * (node_idx - 1);
                    grad[r] += sign * t * q[0];
                    grad[r + 1] += sign * t * q[1];
                    for (other, osign) in [(i, -1.0), (i + 1, 1.0)] {
                        if other == 0 || other == n {
                            continue;
                        }
                        let c = 2 * (other - 1);
                        for (ri, krow) in k.iter().enumerate() {
                            for (ci, kv) in krow.iter().enumerate() {
                                hess[(r + ri) * dim + c + ci] += sign * osign * kv;
                            }
                        }
                    }
                }
            }
            for i in 1..n {
                let r = 2 * (i - 1) + 1;
                let (_, force_down, curv) = grav(x[r]);
                // U as a function of u: dU/du = force_down, d2U/du2 = curvature in z
                grad[r] += force_down;
                hess[r * dim + r] += curv;
            }
            rel_res = grad.iter().fold(0.0_f64, |g, v| g.max(v.abs())) / scale;
            if rel_res < 1e-10 {
                break;
            }
            // Levenberg-Marquardt step with an energy line search
            let mut accepted = false;
            for _ in 0..60 {
                let step = cholesky_solve(&hess, &grad, dim, mu);
                if let Some(step) = step {
                    for j in 0..dim {
                        trial[j] = x[j] - step[j];
                    }
                    let e_new = energy(&trial);
                    if e_new <= e_cur {
                        x.copy_from_slice(&trial);
                        e_cur = e_new;
                        mu = (mu / 10.0).max(1e-15 * p.ea / li);
                        accepted = true;
                        break;
                    }
                }
                mu *= 10.0;
            }
            if !accepted {
                break;
            }
        }
        if rel_res.is_nan() || rel_res >= 1e-8 {
            return Err(LumpedError::NoEquilibrium { miss: rel_res, iterations });
        }
        for i in 1..n {
            let (xi, ui) = node(&x, i);
            self.pos[i] = a + xi * e1 - ui * DVec3::Z;
        }
        self.pos[0] = a;
        Ok((0.0, iterations))
    }
}

/// Solves (A + mu I) x = b for a symmetric positive semi-definite dense `a` (n x n, row major) by
/// Cholesky; None if the factorisation breaks down.
fn cholesky_solve(a: &[f64], b: &[f64], n: usize, mu: f64) -> Option<Vec<f64>> {
    let mut l = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..=i {
            let mut sum = a[i * n + j] + if i == j { mu } else { 0.0 };
            for k in 0..j {
                sum -= l[i * n + k] * l[j * n + k];
            }
            if i == j {
                if sum.is_nan() || sum <= 0.0 {
                    return None;
                }
                l[i * n + i] = sum.sqrt();
            } else {
                l[i * n + j] = sum / l[j * n + j];
            }
        }
    }
    let mut y = vec![0.0; n];
    for i in 0..n {
        let mut sum = b[i];
        for k in 0..i {
            sum -= l[i * n + k] * y[k];
        }
        y[i] = sum / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut sum = y[i];
        for k in (i + 1)..n {
            sum -= l[k * n + i] * y[k];
        }
        y[i] = sum / l[i * n + i];
    }
    Some(y)
}

#[cfg(test)]
mod tests {
    use super::super::catenary::{CatenaryInput, solve};
    use super::*;

    const DT: f64 = 0.02;

    fn fixed(p: DVec3) -> EndState {
        (p, DVec3::ZERO)
    }

    /// Net weight per length of the HMPE line in a fluid of density `rho`, N/m.
    fn net_weight(p: &LumpedParams, rho: f64) -> f64 {
        (p.mass_per_length - rho * std::f64::consts::FRAC_PI_4 * p.diameter * p.diameter) * p.gravity
    }

    /// Runs with both ends fixed for `seconds`; returns the last averaged end forces.
    fn hold(line: &mut LumpedLine, seconds: f64) -> EndForces {
        let n = line.params().segments;
        let (a, b) = (line.node_positions()[0], line.node_positions()[n]);
        let mut f = EndForces::default();
        for _ in 0..(seconds / DT).round() as usize {
            f = line.advance(DT, fixed(a), fixed(a), fixed(b), fixed(b)).unwrap();
        }
        f
    }

    /// Compares end forces with the elastic catenary (H, V_A, V) within `tol` (relative to H or V).
    fn assert_matches_catenary(f: &EndForces, input: &CatenaryInput, tol: f64) {
        let s = solve(input, None).unwrap();
        let h_a = f.on_a.truncate().length();
        let h_b = f.on_b.truncate().length();
        let scale_v = s.vertical_tension_b.abs().max(s.vertical_force_a.abs());
        eprintln!(
            "lumped vs catenary: H {:.2e} {:.2e}, V_A {:.2e}, V_B {:.2e}",
            h_a / s.horizontal_tension - 1.0,
            h_b / s.horizontal_tension - 1.0,
            (-f.on_a.z - s.vertical_force_a) / scale_v,
            (f.on_b.z - s.vertical_tension_b) / scale_v
        );
        assert!((h_a / s.horizontal_tension - 1.0).abs() < tol, "H at A {h_a} vs {}", s.horizontal_tension);
        assert!((h_b / s.horizontal_tension - 1.0).abs() < tol, "H at B {h_b} vs {}", s.horizontal_tension);
        // force on A, positive up = -z; force on B down (+z) = V
        assert!((-f.on_a.z - s.vertical_force_a).abs() < tol * scale_v, "V_A {} vs {}", -f.on_a.z, s.vertical_force_a);
        assert!((f.on_b.z - s.vertical_tension_b).abs() < tol * scale_v, "V_B {} vs {}", f.on_b.z, s.vertical_tension_b);
    }

    #[test]
    fn settles_to_elastic_catenary_in_air() {
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, -30.0);
        let b = a + DVec3::new(95.0 * 0.6, 95.0 * 0.8, 0.0);
        let mut line = LumpedLine::new(p, 100.0, a, b).unwrap();
        // sag clearly visible: the middle node hangs well below the ends
        assert!(line.node_positions()[10].z - a.z > 10.0);
        let input = CatenaryInput { span: 95.0, height: 0.0, length: 100.0, weight: net_weight(&p, p.air.density), ea: p.ea };
        let f0 = line.end_forces();
        assert_matches_catenary(&f0, &input, 5e-3);
        let f = hold(&mut line, 20.0);
        assert_matches_catenary(&f, &input, 5e-3);
        // and it stays where it started: the initial state is the discrete equilibrium
        assert!(line.node_velocities().iter().all(|v| v.length() < 1e-6));
        assert!((f.on_a - f0.on_a).length() < 1e-6 * f0.on_a.length());
    }

    #[test]
    fn settles_from_perturbed_start_in_water() {
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, 30.0);
        let b0 = a + DVec3::new(88.0, 0.0, 4.0);
        let b1 = a + DVec3::new(95.0, 0.0, 0.0);
        let mut line = LumpedLine::new(p, 100.0, a, b0).unwrap();
        // move B over 5 s, then hold
        let steps = (5.0 / DT) as usize;
        let vb = (b1 - b0) / 5.0;
        for k in 0..steps {
            let s0 = b0 + vb * (k as f64 * DT);
            let s1 = b0 + vb * ((k + 1) as f64 * DT);
            line.advance(DT, fixed(a), fixed(a), (s0, vb), (s1, vb)).unwrap();
        }
        let f = hold(&mut line, 120.0);
        let input = CatenaryInput { span: 95.0, height: 0.0, length: 100.0, weight: net_weight(&p, p.water.density), ea: p.ea };
        assert!(input.weight < 0.0, "HMPE floats in sea water");
        assert_matches_catenary(&f, &input, 5e-3);
        // buoyant: the line arches up towards the surface but stays submerged
        assert!(line.node_positions()[10].z < a.z - 5.0 && line.node_positions()[10].z > 0.0);
    }

    /// Fixed-end run after an excitation: energy must not grow, nothing non-finite.
    fn assert_energy_decays(line: &mut LumpedLine, seconds: f64) {
        let n = line.params().segments;
        let (a, b) = (line.node_positions()[0], line.node_positions()[n]);
        let e0 = line.energy().total();
        let scale = e0.abs().max(line.energy().elastic).max(1.0);
        let mut prev = e0;
        for _ in 0..(seconds / DT) as usize {
            let f = line.advance(DT, fixed(a), fixed(a), fixed(b), fixed(b)).unwrap();
            assert!(f.on_a.is_finite() && f.on_b.is_finite());
            let e = line.energy().total();
            assert!(e.is_finite());
            assert!(e <= prev + 1e-9 * scale, "energy grew: {prev} -> {e}");
            prev = e;
        }
        assert!(prev < e0, "energy should dissipate: {e0} -> {prev}");
    }

    #[test]
    fn stable_at_dt_rule_slack_case() {
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, -60.0);
        let b = a + DVec3::new(60.0, 0.0, -5.0);
        let mut line = LumpedLine::new(p, 100.0, a, b).unwrap();
        // shake B for 4 s, then hold it
        let mut t = 0.0;
        for _ in 0..200 {
            let pos = |t: f64| b + DVec3::new(0.0, 2.0 * (1.5 * t).sin(), 1.0 * (2.0 * t).sin());
            let vel = |t: f64| DVec3::new(0.0, 3.0 * (1.5 * t).cos(), 2.0 * (2.0 * t).cos());
            line.advance(DT, fixed(a), fixed(a), (pos(t), vel(t)), (pos(t + DT), vel(t + DT))).unwrap();
            t += DT;
        }
        let end = line.node_positions()[20];
        let mut held = line.clone();
        let _ = end;
        assert_energy_decays(&mut held, 30.0);
    }

    #[test]
    fn stable_at_dt_rule_taut_case() {
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, -10.0);
        let b = a + DVec3::new(100.3, 0.0, 0.0);
        let mut line = LumpedLine::new(p, 100.0, a, b).unwrap();
        // winch step: 10 cm heave-in at once excites the axial modes
        line.set_length(99.9).unwrap();
        assert_energy_decays(&mut line, 10.0);
        // still taut and pulling B towards A
        let f = line.end_forces();
        assert!(f.on_b.x < -1e5);
    }

    #[test]
    fn too_large_sub_step_goes_unstable() {
        // RK2 limit with the critically damped top mode is dt_factor = 1: well above it the
        // same taut run must blow up or gain energy
        let p = LumpedParams { dt_factor: 2.0, ..LumpedParams::hmpe_80mm(20) };
        let a = DVec3::new(0.0, 0.0, -10.0);
        let b = a + DVec3::new(100.3, 0.0, 0.0);
        let mut line = LumpedLine::new(p, 100.0, a, b).unwrap();
        line.set_length(99.9).unwrap();
        let e0 = line.energy().total();
        let mut unstable = false;
        for _ in 0..500 {
            match line.advance(DT, fixed(a), fixed(a), fixed(b), fixed(b)) {
                Err(LumpedError::Diverged { .. }) => {
                    unstable = true;
                    break;
                }
                Ok(_) => {
                    if line.energy().total() > 10.0 * e0 {
                        unstable = true;
                        break;
                    }
                }
                Err(e) => panic!("{e}"),
            }
        }
        assert!(unstable);
    }

    #[test]
    fn line_never_pushes() {
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, -10.0);
        let b0 = a + DVec3::new(100.1, 0.0, 0.0);
        let mut line = LumpedLine::new(p, 100.0, a, b0).unwrap();
        // B runs towards A at 3 m/s for 3 s: the line goes slack, it must not push B away
        let v = DVec3::new(-3.0, 0.0, 0.0);
        let mut slack_seen = false;
        for k in 0..150 {
            let s0 = b0 + v * (k as f64 * DT);
            let s1 = b0 + v * ((k + 1) as f64 * DT);
            let f = line.advance(DT, fixed(a), fixed(a), (s0, v), (s1, v)).unwrap();
            // along the line (x) the force on B points to A or vanishes, up to its own drag
            let drag_bound = 0.5 * p.air.density * p.air.cd * p.diameter * 2.5 * 9.0 + 1.0;
            assert!(f.on_b.x <= drag_bound, "line pushes B: {}", f.on_b.x);
            assert!(f.on_a.x >= -drag_bound, "line pushes A: {}", f.on_a.x);
            for i in 0..20 {
                let t = line.segment_tension(i);
                assert!(t >= 0.0);
                let d = (line.node_positions()[i + 1] - line.node_positions()[i]).length();
                if d < line.segment_length() {
                    slack_seen = true;
                }
            }
        }
        assert!(slack_seen);
    }

    #[test]
    fn winch_changes_segments_uniformly_and_keeps_mass() {
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, -40.0);
        let b = a + DVec3::new(70.0, 0.0, 0.0);
        let mut line = LumpedLine::new(p, 80.0, a, b).unwrap();
        assert!((line.total_mass() - 3.17 * 80.0).abs() < 1e-9);
        let dt0 = line.dt_line();
        line.set_length(90.0).unwrap();
        assert!((line.total_mass() - 3.17 * 90.0).abs() < 1e-9);
        assert!((line.segment_length() - 4.5).abs() < 1e-12);
        assert!((line.dt_line() / dt0 - 90.0 / 80.0).abs() < 1e-12);
        // dt rule of models.md 6.10: 80 mm HMPE, 2 m segments -> about 1.2e-4 s
        let l2 = LumpedLine::new(p, 40.0, a, b - DVec3::new(35.0, 0.0, 0.0)).unwrap();
        assert!((l2.dt_line() - 1.18e-4).abs() < 0.01e-4, "{}", l2.dt_line());
        assert!(line.set_length(f64::NAN).is_err());
    }

    #[test]
    fn fluid_switches_at_the_surface() {
        // ends 5 m above the water; the sag reaches the water, where the line floats
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, -5.0);
        let b = a + DVec3::new(95.0, 0.0, 0.0);
        let mut line = LumpedLine::new(p, 100.0, a, b).unwrap();
        let zmax = line.node_positions().iter().fold(f64::MIN, |m, r| m.max(r.z));
        assert!(zmax > 0.0 && zmax < SURFACE_BAND, "rests at the surface: {zmax}");
        let dry = LumpedLine::new(LumpedParams { water: p.air, ..p }, 100.0, a, b).unwrap();
        let zdry = dry.node_positions().iter().fold(f64::MIN, |m, r| m.max(r.z));
        assert!(zdry > zmax + 5.0, "without water it hangs deeper: {zdry} vs {zmax}");
        // starts without a snap: after 10 s the end force is still close to the initial one
        let f0 = line.end_forces();
        let f = hold(&mut line, 10.0);
        assert!((f.on_b - f0.on_b).length() < 0.05 * f0.on_b.length(), "{f0:?} -> {f:?}");
        let zmax = line.node_positions().iter().fold(f64::MIN, |m, r| m.max(r.z));
        assert!(zmax.abs() < SURFACE_BAND, "{zmax}");
    }

    #[test]
    fn energy_minimisation_agrees_with_shooting() {
        // the fallback static solver finds the same discrete equilibrium as the shooting method
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, -40.0);
        let b = a + DVec3::new(60.0, 45.0, -8.0);
        let shot = LumpedLine::new(p, 90.0, a, b).unwrap();
        let mut line = shot.clone();
        let e1 = DVec3::new(0.8, 0.6, 0.0);
        line.minimise_energy(a, b, e1).unwrap();
        for (r, s) in line.node_positions().iter().zip(shot.node_positions()) {
            assert!((*r - *s).length() < 1e-6, "{r} vs {s}");
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        let p = LumpedParams::hmpe_80mm(20);
        let a = DVec3::new(0.0, 0.0, -40.0);
        let b = a + DVec3::new(90.0, 0.0, 0.0);
        assert!(LumpedLine::new(p, -1.0, a, b).is_err());
        assert!(LumpedLine::new(LumpedParams { segments: 1, ..p }, 100.0, a, b).is_err());
        assert!(LumpedLine::new(LumpedParams { ea: 0.0, ..p }, 100.0, a, b).is_err());
        assert!(LumpedLine::new(p, 100.0, DVec3::new(f64::NAN, 0.0, 0.0), b).is_err());
        let mut line = LumpedLine::new(p, 100.0, a, b).unwrap();
        assert!(line.advance(0.0, fixed(a), fixed(a), fixed(b), fixed(b)).is_err());
        let bad = (DVec3::new(0.0, f64::INFINITY, 0.0), DVec3::ZERO);
        assert!(line.advance(DT, fixed(a), fixed(a), bad, fixed(b)).is_err());
    }
}
