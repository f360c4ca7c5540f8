//! The tanker's propeller, wake and shaft (models.md §3.4 and §3.6).
//!
//! Wake in manoeuvring (MMG standard form, with the correct operator precedence):
//! ```text
//! β_P = β − x'_P·r'
//! (1 − w_P) = (1 − w_P0)·(1 + (1 − exp(−C1|β_P|))·(C2 − 1)),  C2 = C2⁺ if β_P > 0 else C2⁻
//! u_P = u·(1 − w_P)
//! ```
//! Thrust and torque come from a four-quadrant open-water model (exactly the MMG K_T
//! polynomial in the ahead range 0 ≤ J_P ≤ J_0, a scaled B-series shape elsewhere), so the
//! propeller stays valid at zero and negative rpm and at any advance ratio.
//! `X_P = (1 − t_P)·T` for T ≥ 0 and `X_P = T` for T < 0 ([A], §3.6).
//!
//! Shaft: while driven, the propeller rps follows its command with a first-order lag and a rate
//! limit (engine and governor lumped, [A]). After a propulsion failure the shaft is either
//! *locked* (n decays linearly to 0 over `spin_down_s`, then stays at 0; default) or
//! *windmilling* (`2π·I_s·ṅ = −Q − c_v·2πn`, settling where the four-quadrant torque vanishes).

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::propeller::{FourQuadrantCurves, OpenWaterLoads, open_water};

/// What the shaft does after a propulsion failure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ShaftFailureMode {
    /// The shaft is braked: n decays linearly to zero over the spin-down time, then stays at 0.
    #[default]
    Locked,
    /// The shaft turns freely under the hydrodynamic torque.
    Windmilling,
}

/// State of the propulsion plant (discrete part; n itself is an integrated state).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShaftState {
    /// Engine running, rps follows the command.
    Driven,
    /// Propulsion lost, shaft locked; `from_rps` is the rps at the moment of failure.
    SpinningDown {
        /// Propeller speed when the failure occurred [rev/s].
        from_rps: f64,
    },
    /// Propulsion lost, shaft free.
    Windmilling,
}

/// Propeller, wake and shaft parameters.
#[derive(Clone, Debug)]
pub struct TankerPropulsion {
    /// Propeller diameter D_P [m].
    pub diameter_m: f64,
    /// Thrust deduction t_P.
    pub thrust_deduction: f64,
    /// Straight-run wake fraction w_P0.
    pub wake_fraction: f64,
    /// Effective longitudinal propeller position x'_P (non-dimensional).
    pub x_p_prime: f64,
    /// Wake constant C1.
    pub wake_c1: f64,
    /// Wake constant C2 for β_P > 0.
    pub wake_c2_plus: f64,
    /// Wake constant C2 for β_P ≤ 0.
    pub wake_c2_minus: f64,
    /// Rotation sign: +1 for a right-handed screw (clockwise seen from aft).
    pub rotation_sign: f64,
    /// Four-quadrant open-water curves.
    pub curves: Arc<dyn FourQuadrantCurves>,
    /// Time constant of the rps response while driven [s] ([A]).
    pub rps_time_constant_s: f64,
    /// Rate limit of the rps while driven [rev/s²] ([A]).
    pub rps_rate_limit: f64,
    /// Linear spin-down time of a locked shaft [s] (30 s [A], §3.6).
    pub spin_down_s: f64,
    /// Polar inertia of the shaft line for windmilling [kg·m²] ([A]).
    pub shaft_inertia_kg_m2: f64,
    /// Viscous friction of the free shaft [N·m·s/rad] ([A]).
    pub shaft_viscous_nm_s: f64,
    /// Length between perpendiculars (for r') [m].
    pub lpp_m: f64,
    /// Water density [kg/m³].
    pub rho: f64,
    /// Speed floor for non-dimensional yaw rate in the wake formula [m/s].
    pub min_speed_m_s: f64,
}

/// Propeller loads and inflow for one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TankerPropellerLoads {
    /// Open-water thrust and torque.
    pub open_water: OpenWaterLoads,
    /// Surge force on the hull X_P [N].
    pub x_n: f64,
    /// Roll moment from the torque reaction [N·m].
    pub k_nm: f64,
    /// Propeller inflow u_P [m/s].
    pub u_p_m_s: f64,
    /// Effective wake factor (1 − w_P).
    pub one_minus_wake: f64,
}

impl TankerPropulsion {
    /// Wake factor (1 − w_P) for drift β and yaw rate r at speed U.
    pub fn one_minus_wake(&self, u: f64, v: f64, r: f64) -> f64 {
        self.one_minus_wake_at((u * u + v * v).sqrt(), (-v).atan2(u), r)
    }

    /// Wake factor with the speed U and drift β already known.
    pub fn one_minus_wake_at(&self, speed: f64, beta: f64, r: f64) -> f64 {
        let speed = speed.max(self.min_speed_m_s);
        let beta_p = beta - self.x_p_prime * r * self.lpp_m / speed;
        let c2 = if beta_p > 0.0 { self.wake_c2_plus } else { self.wake_c2_minus };
        (1.0 - self.wake_fraction) * (1.0 + (1.0 - (-self.wake_c1 * beta_p.abs()).exp()) * (c2 - 1.0))
    }

    /// Loads at body velocities (u, v, r) and propeller speed n [rev/s].
    pub fn loads(&self, u: f64, v: f64, r: f64, n_rps: f64) -> TankerPropellerLoads {
        self.loads_at(u, (u * u + v * v).sqrt(), (-v).atan2(u), r, n_rps)
    }

    /// Loads with the speed U and drift β already known.
    pub fn loads_at(&self, u: f64, speed: f64, drift: f64, r: f64, n_rps: f64) -> TankerPropellerLoads {
        let one_minus_wake = self.one_minus_wake_at(speed, drift, r);
        let u_p = u * one_minus_wake;
        let ow = open_water(self.curves.as_ref(), n_rps, u_p, self.diameter_m, self.rho);
        let x = if ow.thrust_n >= 0.0 { (1.0 - self.thrust_deduction) * ow.thrust_n } else { ow.thrust_n };
        TankerPropellerLoads { open_water: ow, x_n: x, k_nm: -self.rotation_sign * ow.torque_nm, u_p_m_s: u_p, one_minus_wake }
    }

    /// ṅ [rev/s²] for the shaft state, command and hydrodynamic torque.
    pub fn rps_rate(&self, state: ShaftState, n_rps: f64, n_cmd_rps: f64, torque_nm: f64) -> f64 {
        match state {
            ShaftState::Driven => crate::actuator::rate_limited_lag(n_cmd_rps - n_rps, self.rps_time_constant_s, self.rps_rate_limit),
            ShaftState::SpinningDown { from_rps } => {
                if n_rps * from_rps > 0.0 {
                    -from_rps / self.spin_down_s
                } else {
                    0.0
                }
            }
            ShaftState::Windmilling => {
                let omega = std::f64::consts::TAU * n_rps;
                (-torque_nm - self.shaft_viscous_nm_s * omega) / (std::f64::consts::TAU * self.shaft_inertia_kg_m2)
            }
        }
    }
}
