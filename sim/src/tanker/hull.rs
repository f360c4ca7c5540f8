//! KVLCC2 hull forces by the MMG standard method (Yasukawa & Yoshimura 2015, J Mar Sci Technol
//! 20:37-52; models.md §3.3), blended at low speed and large drift with a cross-flow model
//! (models.md §3.7, a project construction [A]).
//!
//! ```text
//! X'_H = −R'_0 + X'_vv v'² + X'_vr v'r' + X'_rr r'² + X'_vvvv v'⁴
//! Y'_H = Y'_v v' + Y'_r r' + Y'_vvv v'³ + Y'_vvr v'²r' + Y'_vrr v'r'² + Y'_rrr r'³
//! N'_H = N'_v v' + N'_r r' + N'_vvv v'³ + N'_vvr v'²r' + N'_vrr v'r'² + N'_rrr r'³
//! forces = ½ρLdU²·( )',  moments = ½ρL²dU²·( )',  v' = v/U, r' = rL/U
//!
//! w_hull = s_U(U)·(1 − s_β(|β|)),  s_U = smoothstep((U − U1)/(U2 − U1)),  s_β = cosine blend 30°→60°
//! F = w_hull·F_MMG(U_e) + (1 − w_hull)·F_LS,   U_e = max(U, U1)
//! X_LS = −½ρLd R'_0 |u|u
//! Y_LS = ½ρLdU(Y'_v v + Y'_r L r) − ½ρ d C_D ∫ |v + xr|(v + xr) dx
//! N_LS = ½ρL²dU(N'_v v + N'_r L r) − ½ρ d C_D ∫ x|v + xr|(v + xr) dx
//! ```
//! The derivatives include the potential (Munk) yaw moment, so the tanker keeps no yaw C_A term.

use crate::blend::{cosine_blend, smoothstep};

/// Non-dimensional MMG hull derivatives (primes), models.md §3.3, `data/kvlcc2_mmg.toml [hull]`.
#[derive(Clone, Debug, PartialEq)]
#[allow(missing_docs)]
pub struct MmgHullDerivatives {
    pub r0: f64,
    pub x_vv: f64,
    pub x_vr: f64,
    pub x_rr: f64,
    pub x_vvvv: f64,
    pub y_v: f64,
    pub y_r: f64,
    pub y_vvv: f64,
    pub y_vvr: f64,
    pub y_vrr: f64,
    pub y_rrr: f64,
    pub n_v: f64,
    pub n_r: f64,
    pub n_vvv: f64,
    pub n_vvr: f64,
    pub n_vrr: f64,
    pub n_rrr: f64,
}

/// Parameters of the low-speed / large-drift blend (models.md §3.7, all [A]).
#[derive(Clone, Debug, PartialEq)]
pub struct LowSpeedBlend {
    /// Below this speed only the cross-flow model acts [m/s].
    pub u1_m_s: f64,
    /// Above this speed (and at small drift) only the MMG model acts [m/s].
    pub u2_m_s: f64,
    /// Drift angle where the blend towards the cross-flow model starts [rad].
    pub drift_start_rad: f64,
    /// Drift angle where only the cross-flow model remains [rad].
    pub drift_end_rad: f64,
    /// 2-D cross-flow drag coefficient C_D (Hoerner at B/(2d)).
    pub cross_flow_cd: f64,
}

/// The tanker's hull-force model.
#[derive(Clone, Debug, PartialEq)]
pub struct MmgHull {
    /// MMG derivatives.
    pub derivatives: MmgHullDerivatives,
    /// Length between perpendiculars L [m].
    pub lpp_m: f64,
    /// Draught d [m].
    pub draught_m: f64,
    /// Water density [kg/m³].
    pub rho: f64,
    /// Low-speed blend.
    pub low_speed: LowSpeedBlend,
}

/// Planar hull forces about CO (midship).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlanarForces {
    /// Surge force [N].
    pub x_n: f64,
    /// Sway force [N].
    pub y_n: f64,
    /// Yaw moment [N·m].
    pub n_nm: f64,
}

/// Number of strips of the cross-flow integrals.
const CROSS_FLOW_STRIPS: usize = 20;

impl MmgHull {
    /// MMG hull forces at speed U_e (the polynomial part), dimensional.
    pub fn mmg_forces(&self, u: f64, v: f64, r: f64, speed_m_s: f64) -> PlanarForces {
        let h = &self.derivatives;
        let (l, d) = (self.lpp_m, self.draught_m);
        let vp = v / speed_m_s;
        let rp = r * l / speed_m_s;
        let q = 0.5 * self.rho * l * d * speed_m_s * speed_m_s;
        let x = -h.r0 * (u / speed_m_s).abs() * (u / speed_m_s)
            + h.x_vv * vp * vp
            + h.x_vr * vp * rp
            + h.x_rr * rp * rp
            + h.x_vvvv * vp.powi(4);
        let y = h.y_v * vp + h.y_r * rp + h.y_vvv * vp.powi(3) + h.y_vvr * vp * vp * rp + h.y_vrr * vp * rp * rp + h.y_rrr * rp.powi(3);
        let n = h.n_v * vp + h.n_r * rp + h.n_vvv * vp.powi(3) + h.n_vvr * vp * vp * rp + h.n_vrr * vp * rp * rp + h.n_rrr * rp.powi(3);
        PlanarForces { x_n: q * x, y_n: q * y, n_nm: q * l * n }
    }

    /// Low-speed cross-flow model F_LS, dimensional.
    pub fn low_speed_forces(&self, u: f64, v: f64, r: f64, speed_m_s: f64) -> PlanarForces {
        let h = &self.derivatives;
        let (l, d, rho) = (self.lpp_m, self.draught_m, self.rho);
        let dx = l / CROSS_FLOW_STRIPS as f64;
        let (mut iy, mut in_) = (0.0, 0.0);
        for i in 0..CROSS_FLOW_STRIPS {
            let x = -0.5 * l + (i as f64 + 0.5) * dx;
            let vl = v + x * r;
            let f = vl.abs() * vl * dx;
            iy += f;
            in_ += x * f;
        }
        let cd = 0.5 * rho * d * self.low_speed.cross_flow_cd;
        PlanarForces {
            x_n: -0.5 * rho * l * d * h.r0 * u.abs() * u,
            y_n: 0.5 * rho * l * d * speed_m_s * (h.y_v * v + h.y_r * l * r) - cd * iy,
            n_nm: 0.5 * rho * l * l * d * speed_m_s * (h.n_v * v + h.n_r * l * r) - cd * in_,
        }
    }

    /// Weight of the MMG model in the blend, w_hull = s_U(U)·(1 − s_β(|β|)), for speed U and
    /// drift β = atan2(−v, u).
    pub fn mmg_weight(&self, speed_m_s: f64, drift_rad: f64) -> f64 {
        let ls = &self.low_speed;
        smoothstep((speed_m_s - ls.u1_m_s) / (ls.u2_m_s - ls.u1_m_s))
            * (1.0 - cosine_blend(drift_rad.abs(), ls.drift_start_rad, ls.drift_end_rad))
    }

    /// Blended hull forces.
    pub fn forces(&self, u: f64, v: f64, r: f64) -> PlanarForces {
        let speed = (u * u + v * v).sqrt();
        self.forces_at(u, v, r, speed, (-v).atan2(u))
    }

    /// Blended hull forces with the speed U and drift β already known.
    pub fn forces_at(&self, u: f64, v: f64, r: f64, speed: f64, drift: f64) -> PlanarForces {
        let w = self.mmg_weight(speed, drift);
        let ls = if w < 1.0 { self.low_speed_forces(u, v, r, speed) } else { PlanarForces::default() };
        let mmg = if w > 0.0 { self.mmg_forces(u, v, r, speed.max(self.low_speed.u1_m_s)) } else { PlanarForces::default() };
        PlanarForces {
            x_n: w * mmg.x_n + (1.0 - w) * ls.x_n,
            y_n: w * mmg.y_n + (1.0 - w) * ls.y_n,
            n_nm: w * mmg.n_nm + (1.0 - w) * ls.n_nm,
        }
    }
}
