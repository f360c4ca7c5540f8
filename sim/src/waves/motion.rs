//! First-order wave-frequency (WF) motions of the vessels, superposed on the manoeuvring
//! (low-frequency, LF) motion: the two-time-scale model of the project's environment reference
//! §3.2 (after MSS `waveMotionRAO.m`): `η = η_LF + η_WF`, `η_WF = Σ aᵢ |Hⱼ(ωᵢ, μᵢ)| cos(ψᵢ − εⱼᵢ)`
//! with the phase ψᵢ = ωᵢt − kᵢ·x_LF + φᵢ of the one wave field at the vessel's LF position, so
//! that its rate is the encounter frequency ω_e = ω − k·V and every vessel, and both ends of a
//! towline, see the same coherent sea. The manoeuvring equations see no first-order wave force;
//! the WF motion moves the towline's end points (so the tension carries the wave-frequency
//! load), the hulls drawn in the scene and the WF output channels.
//!
//! Response amplitude operators, per metre of wave amplitude (μ: the direction the component
//! travels in relative to the heading, 0 following, π head seas; α = ω_e/ω):
//! * **heave and pitch**: the closed-form expressions of Jensen, Mansour & Olsen (2004), "Estimation
//!   of ship motions using closed-form expressions", Ocean Engineering 31:61–85 (as in MSS
//!   `waveresponse345.m`): k_e = |k cos μ|, σ = k_e L/2, κ = exp(−k_e T),
//!   A = 2 sin(kBα²/2) exp(−kTα²), f = √((1 − kT)² + (A²/(kBα³))²), F = κ f sin σ/σ,
//!   G = κ f (6/L)(1/σ)(sin σ/σ − cos σ), ω_n = √(g/(2T)), ζ = A²/(Bα³ √(8k³T)); heave
//!   |H₃| = F ω_n² / √((ω_n² − ω_e²)² + (2ζω_nω_e)²), pitch |H₅| the same with G, the lag
//!   ε = atan2(2ζω_nω_e, ω_n² − ω_e²). Long waves: heave → 1, pitch → the wave slope k|cos μ|;
//!   short waves: both → 0.
//! * **roll** [A]: a one-degree-of-freedom oscillator at the vessel's own natural period
//!   T₄ = 2π √((I₄₄ + A₄₄)/(ρg∇GM)) (its mass and restoring) and a damping ratio ζ₄ = 0.10 [A]
//!   (bilge-keeled hulls, Himeno 1981 range 0.05–0.15), forced by the effective wave slope across
//!   the beam, k |sin μ| · sinc(kB|sin μ|/2) · exp(−kT/2) (Froude–Krylov over the beam with a
//!   Smith depth correction at half draught) [A]: in long waves the deck follows the surface.
//! * **surge and sway** [A]: in long waves a floating body moves with the water particles; the
//!   horizontal orbit amplitude a, averaged over the draught ((1 − e^(−kT))/(kT)) and over the
//!   length (surge, sinc(kL|cos μ|/2)) or beam (sway, sinc(kB|sin μ|/2)), along the direction of
//!   travel, with no dynamic amplification (no horizontal restoring). Yaw is left out [A].
//!
//! How it enters the world ([`WaveCoupling`]): the ship's WF motion is superposed on her
//! manoeuvring state (the towline moves with it; nothing a tug does moves her at wave frequency).
//! The tug's is not: a taut HMPE line is some 300 t/m stiff, and a tug moved kinematically by a
//! metre of surge against it would see tensions no line survives. Its RAO motion is turned into
//! the force that drives its own linearised equations through that motion when it is free,
//! τ = (M_RB + M_A) ẍ + B ẋ + G x, applied to its 6-DOF equations, so that the line restrains the
//! motion and line and tug are solved together [A] (the force-RAO variant of the reference §3.2,
//! with the motion RAOs above).
//!
//! Cost: the RAOs depend on the heading and speed, which change slowly: every [`REFRESH_S`] of
//! simulated time the phases are anchored afresh at the vessel's position, and the responses are
//! recomputed when the heading or the speed has moved beyond [`RESPONSE_HEADING_TOLERANCE_RAD`] /
//! [`RESPONSE_SPEED_TOLERANCE_M_S`] since they were [A]. Between refreshes the phases are carried
//! by rotation at the step's encounter frequency, a step starts from the motion the last one
//! ended with, and the sums over the components run in vector lanes
//! ([`super::superposition`]): two instants a step (the half step and the end), not three.

use glam::DVec3;

use super::field::{WaveComponent, WaveField};
use super::superposition::{ActiveComponent, Columns, MotionSums};
use crate::units::GRAVITY;

/// Interval between recomputations of a vessel's RAOs [s] [A]: the heading and speed change
/// little in a second.
pub const REFRESH_S: f64 = 1.0;
/// A refresh recomputes the responses only when the heading has turned by more than this since
/// they were computed [rad] [A]: 0.5°, under which the RAOs change by less than 1 % of their
/// range (a steady escort holds its heading within it; a turning tug passes it every refresh).
pub const RESPONSE_HEADING_TOLERANCE_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// … or the speed along the heading by more than this [m/s] [A] (ω_e moves by k·0.05, under
/// 0.1 % of ω for the waves a vessel answers to).
pub const RESPONSE_SPEED_TOLERANCE_M_S: f64 = 0.05;
/// Roll damping ratio ζ₄ of the WF roll oscillator [A].
pub const ROLL_DAMPING_RATIO: f64 = 0.10;
/// Smallest |ω_e/ω| the closed forms are evaluated at [A] (a following sea overtaken by the
/// vessel; the response there is small).
const MIN_ALPHA: f64 = 0.1;

/// The hull as the WF model sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveHull {
    /// Waterline length [m].
    pub length_m: f64,
    /// Beam [m].
    pub beam_m: f64,
    /// Draught [m].
    pub draught_m: f64,
    /// Natural roll period [s].
    pub roll_period_s: f64,
}

impl WaveHull {
    /// The hull of a body: the natural roll period from its roll inertia with added mass and
    /// its upright roll stiffness ρg∇GM.
    pub fn of(body: &crate::body::Body6, length_m: f64, beam_m: f64, draught_m: f64) -> Self {
        let inertia = body.m_rb[3][3] + body.m_a[3][3];
        let g44 = body.restoring.g44_nm().max(1e-9);
        Self { length_m, beam_m, draught_m, roll_period_s: std::f64::consts::TAU * (inertia / g44).sqrt() }
    }
}

/// The WF degrees of freedom, in this order: surge and sway (body axes, m), heave (down, m),
/// roll and pitch (rad).
pub const DOF: usize = 5;

/// One component's response: per DOF the coefficients (P, Q) of X = P cos ψ + Q sin ψ [m or rad].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ComponentResponse {
    /// (P, Q) per DOF.
    pub pq: [(f64, f64); DOF],
}

fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-8 { 1.0 } else { x.sin() / x }
}

/// The 1-DOF dynamic amplification and lag at ω_e for a natural frequency ω_n and damping ζ.
fn oscillator(omega_n: f64, zeta: f64, omega_e: f64) -> (f64, f64) {
    let (re, im) = (omega_n * omega_n - omega_e * omega_e, 2.0 * zeta * omega_n * omega_e);
    (omega_n * omega_n / re.hypot(im).max(1e-12), im.atan2(re))
}

/// The response of `hull` to component `c` (amplitude included) when heading `heading_rad` at
/// `speed_m_s` over the ground along its heading.
pub fn component_response(hull: &WaveHull, c: &WaveComponent, heading_rad: f64, speed_m_s: f64) -> ComponentResponse {
    let (l, b, t) = (hull.length_m, hull.beam_m, hull.draught_m);
    let (k, omega, a) = (c.k, c.omega, c.amplitude_m);
    let mu = c.direction - heading_rad;
    let (s_mu, c_mu) = mu.sin_cos();
    let omega_e = omega - k * speed_m_s * c_mu;
    let alpha = {
        let r = omega_e / omega;
        if r.abs() < MIN_ALPHA { MIN_ALPHA.copysign(if r == 0.0 { 1.0 } else { r }) } else { r }
    };
    let we = (alpha * omega).abs();
    // Heave and pitch (Jensen, Mansour & Olsen 2004).
    let ke = (k * c_mu).abs();
    let sigma = ke * l / 2.0;
    let kappa = (-ke * t).exp();
    let big_a = 2.0 * (k * b * alpha * alpha / 2.0).sin() * (-k * t * alpha * alpha).exp();
    let a3 = alpha.abs().powi(3);
    let f = ((1.0 - k * t).powi(2) + (big_a * big_a / (k * b * a3)).powi(2)).sqrt();
    let heave_f = kappa * f * sinc(sigma);
    let pitch_g = if sigma < 1e-6 { kappa * f * ke } else { kappa * f * (6.0 / l) / sigma * (sinc(sigma) - sigma.cos()) };
    let omega_n = (GRAVITY / (2.0 * t)).sqrt();
    // Floored at 0.02 [A]: A vanishes where kBα²/2 is a multiple of π (short waves, far from
    // the heave resonance), and an undamped oscillator there would be singular.
    let zeta = (big_a * big_a / (b * a3 * (8.0 * k.powi(3) * t).sqrt())).max(0.02);
    let (amp, lag) = oscillator(omega_n, zeta, we);
    let (h3, h5) = (heave_f * amp, pitch_g * amp);
    // Roll [A].
    let omega_4 = std::f64::consts::TAU / hull.roll_period_s.max(1e-3);
    let slope = k * s_mu * sinc(k * b * s_mu.abs() / 2.0) * (-k * t / 2.0).exp();
    let (amp4, lag4) = oscillator(omega_4, ROLL_DAMPING_RATIO, we);
    let s4 = slope * amp4;
    // Surge and sway [A].
    let depth = if k * t < 1e-9 { 1.0 } else { (1.0 - (-k * t).exp()) / (k * t) };
    let surge = depth * sinc(k * l * c_mu.abs() / 2.0) * c_mu;
    let sway = depth * sinc(k * b * s_mu.abs() / 2.0) * s_mu;
    let sign5 = if c_mu < 0.0 { -1.0 } else { 1.0 };
    let (sl3, cl3) = lag.sin_cos();
    let (sl4, cl4) = lag4.sin_cos();
    ComponentResponse {
        pq: [
            (0.0, a * surge),
            (0.0, a * sway),
            // heave down: −a H₃ cos(ψ − ε)
            (-a * h3 * cl3, -a * h3 * sl3),
            // roll (starboard down): −a S₄ sin(ψ − ε₄)
            (a * s4 * sl4, -a * s4 * cl4),
            // pitch (bow up): a H₅ sgn(cos μ) sin(ψ − ε)
            (-a * h5 * sign5 * sl3, a * h5 * sign5 * cl3),
        ],
    }
}

/// A vessel's WF motion at one instant: displacement, velocity and acceleration per DOF (surge
/// and sway in body axes, heave down, roll, pitch), and, for a vessel whose equations the waves force ([`WaveCoupling::Forced`]), the force.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WfMotion {
    /// Displacement [m, m, m, rad, rad].
    pub disp: [f64; DOF],
    /// Velocity [m/s, …, rad/s].
    pub vel: [f64; DOF],
    /// Acceleration [m/s², …, rad/s²] (of a vessel the waves force; zero for one moved
    /// kinematically, whose equations do not use it).
    pub acc: [f64; DOF],
    /// Superposed on the LF state (the towline's ends move with it), or carried by the
    /// vessel's own equations under [`Self::force`].
    pub kinematic: bool,
    /// The wave force on the vessel, body axes [N, N·m]: the mean drift ([`Self::drift`]) and,
    /// for a forced vessel, the first-order force.
    pub force: [f64; 6],
    /// The mean second-order drift force, body axes: X, Y [N] and N [N·m] (`drift.rs`).
    pub drift: [f64; 3],
}

/// How a vessel's WF motion enters the world.
#[derive(Clone, Debug, PartialEq)]
pub enum WaveCoupling {
    /// Superposed on the manoeuvring motion (the ship: a towline cannot move her).
    Kinematic,
    /// As the force that drives the vessel's own linearised equations through the RAO motion
    /// when free, τ = M ẍ + B ẋ + G x (the tug: its line restrains that motion, so the
    /// line's wave-frequency load and the tug's motion are solved together) [A].
    Forced(Box<ForcingModel>),
}

/// The linear terms of a vessel's equations that turn its RAO motion into the wave force: the
/// total mass matrix (rigid body and added mass), the linear heave, roll and pitch damping, and
/// the hydrostatic restoring (heave, heave–pitch, roll, pitch).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForcingModel {
    /// M_RB + M_A about CO.
    pub mass: [[f64; 6]; 6],
    /// B₃₃, B₄₄, B₅₅ [N·s/m, N·m·s/rad, N·m·s/rad].
    pub damping: [f64; 3],
    /// G₃₃, G₃₅, G₄₄, G₅₅.
    pub restoring: [f64; 4],
}

impl ForcingModel {
    /// The model of a body; the roll damping is that of the WF roll oscillator,
    /// B₄₄ = 2ζ₄√((I₄₄ + A₄₄)G₄₄).
    pub fn of(body: &crate::body::Body6) -> Self {
        let mut mass = [[0.0; 6]; 6];
        for (i, row) in mass.iter_mut().enumerate() {
            for (j, m) in row.iter_mut().enumerate() {
                *m = body.m_rb[i][j] + body.m_a[i][j];
            }
        }
        let r = &body.restoring;
        let g44 = r.g44_nm();
        Self {
            mass,
            damping: [body.heave_damping, 2.0 * ROLL_DAMPING_RATIO * (mass[3][3] * g44).max(0.0).sqrt(), body.pitch_damping],
            restoring: [r.g33_n_m, r.g35_n, g44, r.g55_nm],
        }
    }

    /// τ = M ẍ + B ẋ + G x for the WF motion `m` (surge, sway, heave, roll, pitch; yaw 0).
    pub fn force(&self, m: &WfMotion) -> [f64; 6] {
        let acc = [m.acc[0], m.acc[1], m.acc[2], m.acc[3], m.acc[4], 0.0];
        let mut tau = [0.0; 6];
        for (i, t) in tau.iter_mut().enumerate() {
            *t = (0..6).map(|j| self.mass[i][j] * acc[j]).sum();
        }
        let ([b33, b44, b55], [g33, g35, g44, g55]) = (self.damping, self.restoring);
        let (z, phi, theta) = (m.disp[2], m.disp[3], m.disp[4]);
        tau[2] += b33 * m.vel[2] + g33 * z + g35 * theta;
        tau[3] += b44 * m.vel[3] + g44 * phi;
        tau[4] += b55 * m.vel[4] + g35 * z + g55 * theta;
        tau
    }
}

impl WfMotion {
    /// The WF displacement and velocity, NED, of the body point `r_body` of a vessel whose LF
    /// state is `x` (η, ν): the translation plus the small rotation (roll, pitch) about CO.
    pub fn of_point(&self, x: &[f64], r_body: DVec3) -> (DVec3, DVec3) {
        let rot = crate::kinematics::world_from_body(x[3], x[4], x[5]);
        let (d, v) = (&self.disp, &self.vel);
        let theta = DVec3::new(d[3], d[4], 0.0);
        let omega = DVec3::new(v[3], v[4], 0.0);
        let dp = rot * (DVec3::new(d[0], d[1], 0.0) + theta.cross(r_body)) + DVec3::new(0.0, 0.0, d[2]);
        let dv = rot * (DVec3::new(v[0], v[1], 0.0) + omega.cross(r_body)) + DVec3::new(0.0, 0.0, v[2]);
        (dp, dv)
    }
}

/// One vessel's WF state between refreshes: its hull, the components' responses, and when they
/// were computed.
#[derive(Clone, Debug, PartialEq)]
pub struct VesselWaves {
    hull: WaveHull,
    coupling: WaveCoupling,
    /// Every component's response, at the last refresh.
    responses: Vec<ComponentResponse>,
    refreshed_at_s: Option<f64>,
    /// The heading [rad] and speed over the ground along it [m/s] the responses are for.
    responded_at: Option<(f64, f64)>,
    /// The components the vessel answers to (those whose response is above [`NEGLIGIBLE`]):
    /// their waves, responses and phases (sin ψ, cos ψ at `phasor_t`, the end of the last step,
    /// carried to the next step's start; computed exactly at every refresh).
    columns: Columns,
    phasor_t: f64,
    /// The motion at `phasor_t`, the next step's start when the phases are carried.
    at_end: Option<WfMotion>,
    /// The mean drift force at the last refresh, body axes [N, N, N·m].
    drift: [f64; 3],
}

/// A component's response below this (m, or rad) in every DOF is left out of the sums [A]: a
/// 320 m ship hardly answers to the short waves of an escort sea, and 100 such components add
/// less than 0.1 mm to her motion.
pub const NEGLIGIBLE: f64 = 1e-6;

impl VesselWaves {
    /// A vessel of `hull`, its motion entering as `coupling` (its responses computed at the
    /// first step).
    pub fn new(hull: WaveHull, coupling: WaveCoupling) -> Self {
        Self {
            hull,
            coupling,
            responses: Vec::new(),
            refreshed_at_s: None,
            responded_at: None,
            columns: Columns::default(),
            phasor_t: f64::NAN,
            at_end: None,
            drift: [0.0; 3],
        }
    }

    /// The hull.
    pub fn hull(&self) -> &WaveHull {
        &self.hull
    }

    /// Forgets the responses (a new sea): they are recomputed at the next step.
    pub fn reset(&mut self) {
        self.columns = Columns::default();
        self.responses.clear();
        self.responded_at = None;
        self.at_end = None;
        self.refreshed_at_s = None;
    }

    /// The WF motion at a Runge–Kutta step's stage times t0, t0 + dt/2 and t0 + dt of a vessel
    /// at LF state `x` (η, ν over the ground) at `t0`, its LF position advanced at its present
    /// velocity. The phases are computed exactly at every refresh ([`REFRESH_S`]) and carried
    /// from one step's end to the next step's start in between, advanced at the encounter
    /// frequency of the step's start [A] (the phase error is k·a·dt²/2 a step, some 10⁻⁵ rad, and
    /// is reset at each refresh). A step that starts where the last one ended with its phases
    /// carried starts from the motion that step ended with (the encounter frequency of one step
    /// earlier in its velocity and acceleration: the motion is one function of time between
    /// refreshes).
    pub fn stage_motions(&mut self, field: &WaveField, x: &[f64], t0: f64, dt: f64) -> [WfMotion; 3] {
        let over = crate::kinematics::world_from_body(x[3], x[4], x[5]) * DVec3::new(x[6], x[7], x[8]);
        let n = field.components().len();
        let due = self.refreshed_at_s.is_none_or(|t| t0 - t >= REFRESH_S - 1e-9) || self.responses.len() != n;
        let carried = !due && (self.phasor_t - t0).abs() < 1e-9;
        if due {
            self.refresh(field, x, t0, over);
        } else if !carried {
            self.columns.anchor(field.components(), x[0], x[1], t0);
        }
        let start = match (carried, self.at_end) {
            (true, Some(m)) => m,
            _ => {
                let sums = self.columns.sums_now(over.x, over.y);
                self.motion(&sums)
            }
        };
        let [half, end] = self.columns.advance(over.x, over.y, dt);
        let out = [start, self.motion(&half), self.motion(&end)];
        self.phasor_t = t0 + dt;
        self.at_end = Some(out[2]);
        out
    }

    /// The refresh at `t0`: the responses and the drift recomputed when the heading or the speed
    /// has moved by more than [`RESPONSE_HEADING_TOLERANCE_RAD`] or
    /// [`RESPONSE_SPEED_TOLERANCE_M_S`] since they were (or for a new sea), and the phases
    /// anchored afresh at the position now.
    fn refresh(&mut self, field: &WaveField, x: &[f64], t0: f64, over: DVec3) {
        let components = field.components();
        let heading = x[5];
        let speed = over.x * heading.cos() + over.y * heading.sin();
        self.refreshed_at_s = Some(t0);
        let moved = self.responded_at.is_none_or(|(h, u)| {
            crate::units::wrap_to_pi(heading - h).abs() > RESPONSE_HEADING_TOLERANCE_RAD || (speed - u).abs() > RESPONSE_SPEED_TOLERANCE_M_S
        });
        if moved || self.responses.len() != components.len() {
            self.responses = components.iter().map(|c| component_response(&self.hull, c, heading, speed)).collect();
            self.responded_at = Some((heading, speed));
            let (dx, dy) = super::drift::mean_drift_n(components, self.hull.length_m, heading);
            self.drift = [dx, dy, 0.0];
            let answers = |r: &ComponentResponse| r.pq.iter().any(|(p, q)| p.abs().max(q.abs()) > NEGLIGIBLE);
            let active = components.iter().enumerate().zip(&self.responses).filter(|(_, r)| answers(r));
            self.columns = Columns::new(
                active.map(|((index, c), r)| ActiveComponent {
                    index,
                    omega: c.omega,
                    kx: c.kx,
                    ky: c.ky,
                    response: r,
                    phase: c.phase_at(x[0], x[1], t0),
                }),
                matches!(self.coupling, WaveCoupling::Forced(_)),
            );
        } else {
            self.columns.anchor(components, x[0], x[1], t0);
        }
        self.at_end = None;
    }

    /// The motion of `sums`, with the drift and, for a forced vessel, its force.
    fn motion(&self, sums: &MotionSums) -> WfMotion {
        let mut m = WfMotion::default();
        m.disp.copy_from_slice(&sums[..DOF]);
        m.vel.copy_from_slice(&sums[DOF..2 * DOF]);
        m.acc.copy_from_slice(&sums[2 * DOF..]);
        match &self.coupling {
            WaveCoupling::Kinematic => m.kinematic = true,
            WaveCoupling::Forced(f) => m.force = f.force(&m),
        }
        m.drift = self.drift;
        m.force[0] += self.drift[0];
        m.force[1] += self.drift[1];
        m.force[5] += self.drift[2];
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::waves::{SpectrumKind, WaveConditions};

    fn tug() -> WaveHull {
        WaveHull { length_m: 30.0, beam_m: 12.8, draught_m: 5.5, roll_period_s: 6.0 }
    }

    fn component(omega: f64, direction: f64) -> WaveComponent {
        let k = omega * omega / GRAVITY;
        WaveComponent {
            omega,
            k,
            amplitude_m: 1.0,
            phase: 0.0,
            direction,
            kx: k * direction.cos(),
            ky: k * direction.sin(),
            a_omega: omega,
        }
    }

    fn amplitude(r: &ComponentResponse, j: usize) -> f64 {
        r.pq[j].0.hypot(r.pq[j].1)
    }

    #[test]
    fn heave_follows_long_waves_and_ignores_short_ones() {
        let h = tug();
        // Head seas (travelling towards −x, the tug heading north), at rest.
        let long = component_response(&h, &component(0.15, std::f64::consts::PI), 0.0, 0.0);
        let short = component_response(&h, &component(3.0, std::f64::consts::PI), 0.0, 0.0);
        assert!((amplitude(&long, 2) - 1.0).abs() < 0.02, "long waves: heave RAO {}", amplitude(&long, 2));
        assert!(amplitude(&short, 2) < 0.02, "short waves: heave RAO {}", amplitude(&short, 2));
        // Long waves: pitch is the wave slope, roll nothing head on; beam on, roll is the slope.
        let k = 0.15f64.powi(2) / GRAVITY;
        assert!((amplitude(&long, 4) / k - 1.0).abs() < 0.05, "pitch {} against slope {k}", amplitude(&long, 4));
        assert!(amplitude(&long, 3) < 1e-9);
        let beam = component_response(&h, &component(0.15, std::f64::consts::FRAC_PI_2), 0.0, 0.0);
        assert!((amplitude(&beam, 3) / k - 1.0).abs() < 0.05, "roll {} against slope {k}", amplitude(&beam, 3));
        // Long waves: the tug moves with the water, surge a head on, sway a beam on.
        assert!((amplitude(&long, 0) - 1.0).abs() < 0.02 && amplitude(&long, 1) < 1e-9);
        assert!((amplitude(&beam, 1) - 1.0).abs() < 0.02);
    }

    #[test]
    fn roll_resonates_at_its_natural_period() {
        let h = tug();
        let w4 = std::f64::consts::TAU / h.roll_period_s;
        let at = |w: f64| {
            let k = w * w / GRAVITY;
            amplitude(&component_response(&h, &component(w, std::f64::consts::FRAC_PI_2), 0.0, 0.0), 3) / k
        };
        assert!(at(w4) > 2.0 * at(0.6 * w4) && at(w4) > 2.0 * at(1.6 * w4), "{} {} {}", at(0.6 * w4), at(w4), at(1.6 * w4));
    }

    #[test]
    fn the_motion_rate_is_the_encounter_frequency() {
        let field = WaveField::new(&WaveConditions { components: 1, ..WaveConditions::new(SpectrumKind::Jonswap, 2.0, 8.0) }).expect("sea");
        let mut v = VesselWaves::new(tug(), WaveCoupling::Kinematic);
        // Heading north at 5 m/s into a sea from the north.
        let x = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let [m0, _, m1] = v.stage_motions(&field, &x, 0.0, 2e-4);
        let numeric = (m1.disp[2] - m0.disp[2]) / 2e-4;
        assert!((numeric - m0.vel[2]).abs() < 1e-3 * m0.vel[2].abs().max(1e-3), "{numeric} against {}", m0.vel[2]);
        // The phase advanced over a step equals the exact phase at the moved position.
        let fresh = || VesselWaves::new(tug(), WaveCoupling::Kinematic);
        let [_, _, late] = fresh().stage_motions(&field, &x, 0.0, 0.3);
        let moved = [1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let [exact, _, _] = fresh().stage_motions(&field, &moved, 0.3, 0.02);
        assert!((late.disp[2] - exact.disp[2]).abs() < 1e-9, "{} against {}", late.disp[2], exact.disp[2]);
        // Carried from step to step (no refresh within the second), the phases stay the exact ones.
        let mut carried = fresh();
        let dt = 0.02;
        let mut last = WfMotion::default();
        for k in 0..49 {
            let t = f64::from(k) * dt;
            let xk = [5.0 * t, 0.0, 0.0, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0];
            [_, _, last] = carried.stage_motions(&field, &xk, t, dt);
        }
        let end = [5.0 * 0.98, 0.0, 0.0, 0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let [exact, _, _] = fresh().stage_motions(&field, &end, 0.98, dt);
        assert!((last.disp[2] - exact.disp[2]).abs() < 1e-9, "carried {} against {}", last.disp[2], exact.disp[2]);
    }
}
