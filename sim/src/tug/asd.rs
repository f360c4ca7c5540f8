//! One azimuthing stern drive (Z-drive) with its whole propulsion chain (models.md §5):
//!
//! * **Local inflow** (§5.2; seed paper §2.2.1 for the concept and the 30–60° thresholds, blend
//!   shape [A]): v_loc = ν1 + ν2 × r_p, β_loc = atan2(v_loc,y, v_loc,x); every interaction
//!   coefficient c ∈ {(1−w), (1−t), η_R, γ_v, γ_r, γ_p} becomes c_eff = c0 + (1 − c0)·s(β_loc),
//!   s = half-cosine from 30° to 60° of |β_loc| (1 beyond, including astern flow), faded to 0
//!   below 0.05 m/s (bollard) by a smoothstep on |v_loc| [A: C¹ form of the bollard threshold].
//!   u_s = (1−w)_eff·(u + q z_p − r y_p), v_s = γ_v v + γ_r r x_p − γ_p p z_p,
//!   V_a = u_s cos δ + v_s sin δ, V_t = −u_s sin δ + v_s cos δ.
//! * **Four-quadrant ducted propeller** (§5.3–5.5): T, Q from CT*(β_4q), CQ*(β_4q) of a
//!   [`FourQuadrantCurves`] (the Ka 4-70/19A stop-gap by default; the Oosterveld table can drop in).
//! * **Forces on the hull** (§5.6): F = (1 − t)_eff·T·e_T (deduction only for T ≥ 0),
//!   e_T = [cos δ, sin δ, 0]; moment r_p × F − s_rot·Q·e_T; torque demanded Q_D = Q/η_R,eff.
//!   Optional nozzle normal force (§4.7, correction 0.1.4): F_n = −k_n ρ A_d V_d V_t along
//!   e_n = [−sin δ, cos δ, 0], V_d = (V_a + √(V_a² + 4T/(ρA_d)))/2, capped at ½ρ C_D,duct D L_duct V_t².
//! * **Azimuth actuator** (§5.7): δ̇ = sat(wrap(δ_cmd − δ)/T_az, ±r_az), the shortest way round.
//! * **Shaft line** (§5.8, paper §2.2.2): clutched, (I_p + i²I_e)·ω̇ = i·η_G·η_s·Q_B − Q_D − c_v·ω,
//!   non-reversing (ω ≥ 0); declutched, the propeller windmills (I_p ω̇ = −Q_D − c_v ω) and the
//!   engine runs free (I_e ω̇_e = Q_B − c_v ω_e/i²). Clutching in conserves angular momentum.
//! * **Diesel engine, mean-value, PI governor on fuel** (§5.9, paper §2.2.3 after Altosole, Figari &
//!   Martelli 2012; numbers [A]): n_ref = n_idle + λ(n_rated − n_idle), e = (n_ref − n_e)/n_rated,
//!   y = sat(K_p e + x_I, 0, 1), ẋ_I = K_i e with anti-windup, τ_c ẏ_eff = y − y_eff,
//!   Q_B = Q_rated·φ_Q(n_e)·y_eff with φ_Q 0.60 at idle → 1.00 at 0.75 n_rated … n_rated → 0 at
//!   1.08 n_rated (high-idle cut); q_f = bsfc·Q_B·2π n_e. The engine stalls below 0.5 n_idle clutched.
//!
//! Unit state (5 values): azimuth δ [rad], propeller shaft speed ω_p [rad/s], engine speed ω_e
//! [rad/s], governor integrator x_I, effective fuel index y_eff.

use std::f64::consts::{PI, TAU};
use std::sync::Arc;

use glam::DVec3;

use crate::blend::smoothstep;
use crate::propeller::{FourQuadrantCurves, OpenWaterLoads, open_water};
use crate::units::wrap_to_pi;

/// Number of integrated states of one unit.
pub const UNIT_STATES: usize = 5;
/// Offsets within a unit's state.
pub const AZIMUTH: usize = 0;
/// Propeller shaft angular speed ω_p [rad/s].
pub const SHAFT: usize = 1;
/// Engine angular speed ω_e [rad/s].
pub const ENGINE: usize = 2;
/// Governor integrator.
pub const GOVERNOR: usize = 3;
/// Effective fuel index.
pub const FUEL: usize = 4;

/// Hull–propulsor interaction in straight flow and the blend thresholds (§5.2).
#[derive(Clone, Debug, PartialEq)]
pub struct Interaction {
    /// Straight-run wake fraction w_0.
    pub wake: f64,
    /// Straight-run thrust deduction t_0.
    pub thrust_deduction: f64,
    /// Relative rotative efficiency η_R0.
    pub eta_r: f64,
    /// Flow-straightening coefficients γ_v, γ_r, γ_p.
    pub gamma: [f64; 3],
    /// Blend of |β_loc| from its start to its end angle.
    pub blend: crate::blend::AngleBand,
    /// Local speed below which the straight values hold (bollard) [m/s].
    pub bollard_speed_m_s: f64,
}

/// Optional straightening normal force on the nozzle (§4.7).
#[derive(Clone, Debug, PartialEq)]
pub struct NozzleForce {
    /// Momentum factor k_n ∈ [0, 1].
    pub k_n: f64,
    /// Cross-flow drag coefficient of the duct for the cap.
    pub duct_cd: f64,
    /// Duct length L_duct [m].
    pub duct_length_m: f64,
}

/// Azimuth drive (§5.7).
#[derive(Clone, Debug, PartialEq)]
pub struct AzimuthDrive {
    /// First-order time constant T_az [s].
    pub time_constant_s: f64,
    /// Slew-rate limit r_az [rad/s].
    pub max_rate_rad_s: f64,
}

/// Shaft line and gearbox (§5.8).
#[derive(Clone, Debug, PartialEq)]
pub struct ShaftLine {
    /// Gear ratio i = n_engine/n_propeller.
    pub gear_ratio: f64,
    /// Gear efficiency η_G.
    pub eta_gear: f64,
    /// Shaft-line efficiency η_s.
    pub eta_shaft: f64,
    /// Inertia on the propeller side (propeller with entrained water, shafting) [kg·m²].
    pub inertia_propeller_kg_m2: f64,
    /// Inertia of the engine and fast-side gear, on the engine shaft [kg·m²].
    pub inertia_engine_kg_m2: f64,
    /// Viscous loss c_v on the propeller shaft [N·m·s/rad].
    pub viscous_nm_s: f64,
}

/// Diesel engine and governor (§5.9).
#[derive(Clone, Debug, PartialEq)]
pub struct Engine {
    /// Rated brake power [W].
    pub rated_power_w: f64,
    /// Rated engine speed [rad/s].
    pub rated_rad_s: f64,
    /// Idle speed [rad/s].
    pub idle_rad_s: f64,
    /// Governor proportional gain (per-unit speed error to fuel index).
    pub kp: f64,
    /// Governor integral gain [1/s].
    pub ki: f64,
    /// Combustion and turbocharger lag τ_c [s].
    pub combustion_lag_s: f64,
    /// Brake specific fuel consumption [kg/J].
    pub bsfc_kg_j: f64,
    /// High-idle cut as a fraction of rated speed.
    pub high_idle_fraction: f64,
}

impl Engine {
    /// Rated brake torque Q_rated = P/ω [N·m].
    pub fn rated_torque_nm(&self) -> f64 {
        self.rated_power_w / self.rated_rad_s
    }

    /// Torque envelope φ_Q(n_e) as a fraction of rated torque.
    pub fn torque_envelope(&self, omega_e: f64) -> f64 {
        let (idle, rated) = (self.idle_rad_s, self.rated_rad_s);
        let knee = 0.75 * rated;
        let cut = self.high_idle_fraction * rated;
        if omega_e <= idle {
            0.6
        } else if omega_e < knee {
            0.6 + 0.4 * (omega_e - idle) / (knee - idle)
        } else if omega_e <= rated {
            1.0
        } else if omega_e < cut {
            (cut - omega_e) / (cut - rated)
        } else {
            0.0
        }
    }

    /// Speed set-point for lever λ ∈ [0, 1] [rad/s].
    pub fn set_point_rad_s(&self, lever: f64) -> f64 {
        self.idle_rad_s + lever.clamp(0.0, 1.0) * (self.rated_rad_s - self.idle_rad_s)
    }
}

/// Fixed parameters of one unit.
#[derive(Clone, Debug)]
pub struct AsdUnit {
    /// Name ("port", "starboard").
    pub name: String,
    /// Position r_p in the body frame [m].
    pub position_m: DVec3,
    /// +1 if the screw turns clockwise seen from behind (looking along e_T), −1 otherwise.
    pub rotation_sign: f64,
    /// Propeller diameter [m].
    pub diameter_m: f64,
    /// Open-water curves.
    pub curves: Arc<dyn FourQuadrantCurves>,
    /// Interaction coefficients.
    pub interaction: Interaction,
    /// Nozzle normal force, if modelled.
    pub nozzle: Option<NozzleForce>,
    /// Azimuth drive.
    pub azimuth: AzimuthDrive,
    /// Shaft line.
    pub shaft: ShaftLine,
    /// Engine and governor.
    pub engine: Engine,
    /// Water density [kg/m³].
    pub rho: f64,
}

/// Commands and discrete state of one unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitControl {
    /// Ordered azimuth [rad].
    pub azimuth_cmd_rad: f64,
    /// Throttle lever λ ∈ [0, 1].
    pub throttle: f64,
    /// Clutch engaged.
    pub clutched: bool,
    /// Engine running (false after a stall or an engine-loss fault).
    pub engine_running: bool,
}

impl Default for UnitControl {
    fn default() -> Self {
        Self { azimuth_cmd_rad: 0.0, throttle: 0.0, clutched: true, engine_running: true }
    }
}

/// Everything one unit produces at a state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitLoads {
    /// Open-water thrust and torque.
    pub open_water: OpenWaterLoads,
    /// Force on the hull in the body frame [N].
    pub force_n: DVec3,
    /// Moment on the hull about CO [N·m].
    pub moment_nm: DVec3,
    /// Axial inflow V_a [m/s].
    pub va_m_s: f64,
    /// Transverse inflow V_t [m/s].
    pub vt_m_s: f64,
    /// Interaction blend s ∈ [0, 1].
    pub blend: f64,
    /// Torque demanded from the shaft Q_D [N·m].
    pub demanded_torque_nm: f64,
    /// Nozzle normal force [N] (along e_n).
    pub nozzle_force_n: f64,
    /// True when the nozzle-force cap binds.
    pub nozzle_capped: bool,
    /// Engine brake torque Q_B [N·m].
    pub engine_torque_nm: f64,
    /// Fuel index y before the lag (governor output).
    pub fuel_index: f64,
}

impl UnitLoads {
    /// All zero (an idle unit in still water).
    pub fn zero() -> Self {
        Self {
            open_water: OpenWaterLoads { thrust_n: 0.0, torque_nm: 0.0, beta_4q_rad: 0.0, quadrant: 1, j: None },
            force_n: DVec3::ZERO,
            moment_nm: DVec3::ZERO,
            va_m_s: 0.0,
            vt_m_s: 0.0,
            blend: 0.0,
            demanded_torque_nm: 0.0,
            nozzle_force_n: 0.0,
            nozzle_capped: false,
            engine_torque_nm: 0.0,
            fuel_index: 0.0,
        }
    }
}

impl AsdUnit {
    fn blended(c0: f64, s: f64) -> f64 {
        c0 + (1.0 - c0) * s
    }

    /// Loads at body velocity ν = [u, v, w, p, q, r] and unit state `x` (5 values).
    pub fn loads(&self, nu: &[f64], x: &[f64], ctl: &UnitControl) -> UnitLoads {
        let (u, v, w, p, q, r) = (nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]);
        let rp = self.position_m;
        let _ = w;
        let vx = u + q * rp.z - r * rp.y;
        let vy = v + r * rp.x - p * rp.z;
        let ia = &self.interaction;
        let speed = (vx * vx + vy * vy).sqrt();
        let s = ia.blend.weight(vx, vy, speed) * smoothstep(speed / ia.bollard_speed_m_s);
        let one_minus_w = Self::blended(1.0 - ia.wake, s);
        let one_minus_t = Self::blended(1.0 - ia.thrust_deduction, s);
        let eta_r = Self::blended(ia.eta_r, s);
        let gv = Self::blended(ia.gamma[0], s);
        let gr = Self::blended(ia.gamma[1], s);
        let gp = Self::blended(ia.gamma[2], s);
        let u_s = one_minus_w * vx;
        let v_s = gv * v + gr * r * rp.x - gp * p * rp.z;
        let delta = x[AZIMUTH];
        let (sd, cd) = crate::trig::sin_cos(delta);
        let va = u_s * cd + v_s * sd;
        let vt = -u_s * sd + v_s * cd;
        let n_rps = x[SHAFT] / TAU;
        let ow = open_water(self.curves.as_ref(), n_rps, va, self.diameter_m, self.rho);
        let t_eff = if ow.thrust_n >= 0.0 { one_minus_t * ow.thrust_n } else { ow.thrust_n };
        let (mut f_n, mut capped) = (0.0, false);
        if let Some(nz) = &self.nozzle {
            let a_d = 0.25 * PI * self.diameter_m * self.diameter_m;
            let vd = 0.5 * (va + (va * va + 4.0 * ow.thrust_n.max(0.0) / (self.rho * a_d)).sqrt());
            let momentum = -nz.k_n * self.rho * a_d * vd * vt;
            let cap = 0.5 * self.rho * nz.duct_cd * self.diameter_m * nz.duct_length_m * vt * vt;
            capped = momentum.abs() > cap;
            f_n = crate::units::clamp(momentum, -cap, cap);
        }
        let force = DVec3::new(t_eff * cd - f_n * sd, t_eff * sd + f_n * cd, 0.0);
        let e_t = DVec3::new(cd, sd, 0.0);
        let moment = rp.cross(force) - self.rotation_sign * ow.torque_nm * e_t;
        let (engine_torque, fuel_index) = self.engine_torque(x, ctl);
        UnitLoads {
            open_water: ow,
            force_n: force,
            moment_nm: moment,
            va_m_s: va,
            vt_m_s: vt,
            blend: s,
            demanded_torque_nm: ow.torque_nm / eta_r,
            nozzle_force_n: f_n,
            nozzle_capped: capped,
            engine_torque_nm: engine_torque,
            fuel_index,
        }
    }

    /// Governor output y and brake torque Q_B at the unit state.
    fn engine_torque(&self, x: &[f64], ctl: &UnitControl) -> (f64, f64) {
        let e = &self.engine;
        if !ctl.engine_running {
            return (0.0, 0.0);
        }
        let err = (e.set_point_rad_s(ctl.throttle) - x[ENGINE]) / e.rated_rad_s;
        let y = (e.kp * err + x[GOVERNOR]).clamp(0.0, 1.0);
        (e.rated_torque_nm() * e.torque_envelope(x[ENGINE]) * x[FUEL], y)
    }

    /// Writes the derivative of the unit state.
    pub fn derivative(&self, x: &[f64], ctl: &UnitControl, loads: &UnitLoads, dx: &mut [f64]) {
        let az = &self.azimuth;
        dx[AZIMUTH] =
            crate::actuator::rate_limited_lag(wrap_to_pi(ctl.azimuth_cmd_rad - x[AZIMUTH]), az.time_constant_s, az.max_rate_rad_s);
        let e = &self.engine;
        let sh = &self.shaft;
        let i = sh.gear_ratio;
        let q_b = loads.engine_torque_nm;
        if ctl.clutched {
            let inertia = sh.inertia_propeller_kg_m2 + i * i * sh.inertia_engine_kg_m2;
            let mut wdot = (i * sh.eta_gear * sh.eta_shaft * q_b - loads.demanded_torque_nm - sh.viscous_nm_s * x[SHAFT]) / inertia;
            if x[SHAFT] <= 0.0 && wdot < 0.0 {
                wdot = 0.0;
            }
            dx[SHAFT] = wdot;
            dx[ENGINE] = i * wdot;
        } else {
            dx[SHAFT] = (-loads.demanded_torque_nm - sh.viscous_nm_s * x[SHAFT]) / sh.inertia_propeller_kg_m2;
            dx[ENGINE] = (q_b - sh.viscous_nm_s / (i * i) * x[ENGINE]) / sh.inertia_engine_kg_m2;
        }
        if ctl.engine_running {
            let err = (e.set_point_rad_s(ctl.throttle) - x[ENGINE]) / e.rated_rad_s;
            let y_c = e.kp * err + x[GOVERNOR];
            let winding_up = (y_c >= 1.0 && err > 0.0) || (y_c <= 0.0 && err < 0.0);
            dx[GOVERNOR] = if winding_up { 0.0 } else { e.ki * err };
            dx[FUEL] = (loads.fuel_index - x[FUEL]) / e.combustion_lag_s;
        } else {
            dx[GOVERNOR] = 0.0;
            dx[FUEL] = -x[FUEL] / e.combustion_lag_s;
        }
    }

    /// Discrete updates after a step: no reversing while clutched, stall detection, engine at
    /// rest when stopped. Returns a message if the engine stalled.
    pub fn after_step(&self, x: &mut [f64], ctl: &mut UnitControl) -> Option<String> {
        if ctl.clutched && x[SHAFT] < 0.0 {
            x[SHAFT] = 0.0;
            x[ENGINE] = 0.0;
        }
        if !ctl.engine_running && x[ENGINE] < 0.0 {
            x[ENGINE] = 0.0;
        }
        if ctl.engine_running && ctl.clutched && x[ENGINE] < 0.5 * self.engine.idle_rad_s {
            ctl.engine_running = false;
            return Some(format!("{} engine stalled ({:.0} rpm)", self.name, x[ENGINE] * 60.0 / TAU));
        }
        None
    }

    /// Engages or releases the clutch, conserving angular momentum on engagement.
    pub fn set_clutch(&self, x: &mut [f64], ctl: &mut UnitControl, engaged: bool) {
        if engaged && !ctl.clutched {
            let sh = &self.shaft;
            let i = sh.gear_ratio;
            let momentum = sh.inertia_propeller_kg_m2 * x[SHAFT] + i * sh.inertia_engine_kg_m2 * x[ENGINE];
            let w = (momentum / (sh.inertia_propeller_kg_m2 + i * i * sh.inertia_engine_kg_m2)).max(0.0);
            x[SHAFT] = w;
            x[ENGINE] = i * w;
        }
        ctl.clutched = engaged;
    }

    /// Steady initial state for a given propeller speed [rad/s] and azimuth, with the governor
    /// integrator and fuel index at the values that hold that speed against the open-water torque
    /// at advance `va_m_s` (used to start a scenario in equilibrium).
    pub fn steady_state(&self, omega_p: f64, azimuth_rad: f64, va_m_s: f64, eta_r: f64) -> ([f64; UNIT_STATES], f64) {
        let i = self.shaft.gear_ratio;
        let e = &self.engine;
        let ow = open_water(self.curves.as_ref(), omega_p / TAU, va_m_s, self.diameter_m, self.rho);
        let q_needed = (ow.torque_nm / eta_r + self.shaft.viscous_nm_s * omega_p) / (i * self.shaft.eta_gear * self.shaft.eta_shaft);
        let omega_e = i * omega_p;
        let y = (q_needed / (e.rated_torque_nm() * e.torque_envelope(omega_e))).clamp(0.0, 1.0);
        let lever = ((omega_e - e.idle_rad_s) / (e.rated_rad_s - e.idle_rad_s)).clamp(0.0, 1.0);
        let err = (e.set_point_rad_s(lever) - omega_e) / e.rated_rad_s;
        ([azimuth_rad, omega_p, omega_e, y - e.kp * err, y], lever)
    }
}
