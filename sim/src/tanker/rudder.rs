//! MMG rudder forces with the momentum-theory inflow that stays finite at J_P → 0 and accepts
//! the four-quadrant thrust (Yasukawa & Yoshimura 2015; models.md §3.5).
//!
//! ```text
//! v_R = γ_R·(U·β − l'_R·L·r)             (= U γ_R β_R without dividing by U; γ_R by sign of β_R)
//! u_R = ε·sqrt( η·(u_P + κ(u_∞ − u_P))² + (1 − η)·u_P² ),   u_∞ = sqrt(max(u_P² + 8T/(ρπD²), 0))
//! α_R = δ − atan2(v_R, u_R),   F_N = ½ρ A_R U_R² C_N(α_R)
//! X_R = −(1 − t_R) F_N sin δ,  Y_R = −(1 + a_H) F_N cos δ,  N_R = −(x_R + a_H x_H) F_N cos δ
//! K_R = (z_R + a_H z_H)·F_N cos δ                                               (§3.8)
//! ```
//! `C_N(α) = f_α·sin α` (MMG). Beyond an effective angle of attack of `stall_rad` (35° by
//! default) the coefficient is held at `f_α·sin(stall)` [A: post-stall cap]: the MMG lift slope
//! is fitted for |α_R| ≤ 35°, and at the large drift of the escort manoeuvre its unbounded
//! extrapolation would exceed the normal-force coefficient of a low-aspect flat plate. The cap
//! never binds inside the standard manoeuvres' domain (|α_R| ≤ 35°).

/// MMG rudder parameters (dimensional where stated).
#[derive(Clone, Debug, PartialEq)]
pub struct MmgRudder {
    /// Movable rudder area A_R [m²].
    pub area_m2: f64,
    /// Steering-resistance deduction t_R.
    pub t_r: f64,
    /// Rudder–hull interaction a_H.
    pub a_h: f64,
    /// Longitudinal position of the additional hull lateral force x_H = x'_H·L [m].
    pub x_h_m: f64,
    /// Rudder position x_R = x'_R·L [m].
    pub x_r_m: f64,
    /// Wake ratio ε = (1 − w_R)/(1 − w_P).
    pub epsilon: f64,
    /// Propeller-race factor κ.
    pub kappa: f64,
    /// η = D_P/H_R.
    pub eta: f64,
    /// Effective rudder position for the flow straightening, l'_R.
    pub l_r_prime: f64,
    /// Flow-straightening coefficient for β_R ≤ 0.
    pub gamma_minus: f64,
    /// Flow-straightening coefficient for β_R > 0.
    pub gamma_plus: f64,
    /// Normal-force lift slope f_α.
    pub f_alpha: f64,
    /// Vertical position of the hull lateral force z_H (below WL, + down) [m].
    pub z_h_m: f64,
    /// Vertical position of the rudder centre of pressure z_R [m].
    pub z_r_m: f64,
    /// Angle of attack beyond which C_N is held constant [rad] ([A]).
    pub stall_rad: f64,
    /// Length between perpendiculars [m].
    pub lpp_m: f64,
    /// Propeller diameter [m].
    pub propeller_diameter_m: f64,
    /// Water density [kg/m³].
    pub rho: f64,
}

/// Rudder forces about CO and the flow quantities behind them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RudderForces {
    /// Surge [N].
    pub x_n: f64,
    /// Sway [N].
    pub y_n: f64,
    /// Yaw [N·m].
    pub n_nm: f64,
    /// Roll [N·m].
    pub k_nm: f64,
    /// Rudder normal force F_N [N].
    pub normal_force_n: f64,
    /// sin α_R of the effective inflow angle of attack.
    pub sin_angle_of_attack: f64,
    /// Inflow speed U_R [m/s].
    pub inflow_m_s: f64,
}

impl MmgRudder {
    /// Forces for body velocities (u, v, r), rudder angle δ, propeller inflow u_P and thrust T.
    pub fn forces(&self, u: f64, v: f64, r: f64, delta: f64, u_p: f64, thrust_n: f64) -> RudderForces {
        self.forces_at((u * u + v * v).sqrt(), (-v).atan2(u), r, delta, u_p, thrust_n)
    }

    /// Forces with the speed U and drift β = atan2(−v, u) already known.
    pub fn forces_at(&self, speed: f64, drift: f64, r: f64, delta: f64, u_p: f64, thrust_n: f64) -> RudderForces {
        let drift_times_speed = speed * drift - self.l_r_prime * self.lpp_m * r;
        let gamma = if drift_times_speed > 0.0 { self.gamma_plus } else { self.gamma_minus };
        let v_r = gamma * drift_times_speed;
        let u_p = u_p.max(0.0);
        let d = self.propeller_diameter_m;
        let u_inf = (u_p * u_p + 8.0 * thrust_n / (self.rho * std::f64::consts::PI * d * d)).max(0.0).sqrt();
        let slip = u_p + self.kappa * (u_inf - u_p);
        let u_r = self.epsilon * (self.eta * slip * slip + (1.0 - self.eta) * u_p * u_p).sqrt();
        let inflow2 = u_r * u_r + v_r * v_r;
        let inflow = inflow2.sqrt();
        let (sd, cd) = crate::trig::sin_cos(delta);
        // sin α_R with α_R = δ − atan2(v_R, u_R), without the arctangent.
        let s = if inflow > 0.0 { sd * (u_r / inflow) - cd * (v_r / inflow) } else { 0.0 };
        let s_max = self.stall_rad.sin();
        let cn = self.f_alpha * if s.abs() <= s_max { s } else { s_max.copysign(s) };
        let f_n = 0.5 * self.rho * self.area_m2 * inflow2 * cn;
        RudderForces {
            x_n: -(1.0 - self.t_r) * f_n * sd,
            y_n: -(1.0 + self.a_h) * f_n * cd,
            n_nm: -(self.x_r_m + self.a_h * self.x_h_m) * f_n * cd,
            k_nm: (self.z_r_m + self.a_h * self.z_h_m) * f_n * cd,
            normal_force_n: f_n,
            sin_angle_of_attack: s,
            inflow_m_s: inflow,
        }
    }
}
