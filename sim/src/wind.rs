//! Wind loads on a vessel from its windage: Blendermann (1994), the coefficients per ship type
//! as the MSS toolbox codes them (`LIBRARY/environment/blendermann94.m`; the project's
//! environment reference §1.1 and §1.3).
//!
//! For a relative wind of speed V_rw coming from γ off the bow (0 head wind, +90° from
//! starboard, ±180° from astern) and q = ½ρ_a V_rw², with g = |γ|:
//!
//! * CD_l,AF = CD_l,AF(0) for g ≤ 90°, CD_l,AF(π) beyond; CD_l = CD_l,AF·A_F/A_L;
//! * D = 1 − ½δ(1 − CD_l/CD_t)·sin²2g;
//! * C_X = −CD_l,AF·cos g / D (on A_F), C_Y = −sign(γ)·CD_t·sin g / D (on A_L);
//! * C_N = C_Y·(s_L/L_oa − 0.18(g − π/2)) (on A_L·L_oa), the centre of pressure moving forward
//!   of the lateral centroid s_L as the wind comes from further ahead;
//! * C_K = κ·(s_H/H_m)·C_Y with H_m = A_L/L_oa (on A_L·H_m), s_H the height of the lateral
//!   centroid above the waterline;
//! * X = q·C_X·A_F, Y = q·C_Y·A_L, N = q·C_N·A_L·L_oa, K = q·C_K·A_L·H_m.
//!
//! Signs are the body frame's (x forward, y starboard, z down): a head wind pushes astern
//! (X < 0), a wind from starboard pushes to port (Y < 0), heels the vessel to port (K < 0) and,
//! coming from forward of the beam, turns her bow to port (N < 0). The MSS docstring swaps s_H
//! and s_L; here, as in its code and in Blendermann's meaning, s_H is the vertical arm and s_L
//! the horizontal one (reference §1.3). ρ_a = 1.224 kg/m³ as in MSS [C].
//!
//! The wind of the world, [`Wind`], is a mean speed at 10 m and the direction it comes from, with
//! optional gusts ([`gusts`]: NPD or Harris spectra, seeded) that make its speed a function of
//! time.

pub mod gusts;

pub use gusts::{GustConditions, GustSpectrum, Gusts};

use crate::config::{Check, Table};

/// The wind of the world: a mean speed and the direction it comes from, with its gusts.
#[derive(Clone, Debug, PartialEq)]
pub struct Wind {
    /// Mean speed at 10 m (with gusts, the 1-hour mean) [m/s].
    pub mean_m_s: f64,
    /// The direction it comes from, NED [rad] (steady, gusts or not [A]).
    pub from_rad: f64,
    /// The gusts about the mean (`None`: a steady wind).
    pub gusts: Option<Gusts>,
}

impl Wind {
    /// A wind of mean `mean_m_s` from `from_rad`, with the gusts of `gusts` about that mean.
    pub fn new(mean_m_s: f64, from_rad: f64, gusts: Option<GustConditions>) -> Self {
        Self { mean_m_s, from_rad, gusts: gusts.map(|c| Gusts::new(c, mean_m_s)) }
    }

    /// The speed at time `t_s` [m/s]: the mean, or with gusts U(t) = max(U_mean + u(t), 0).
    pub fn speed_m_s(&self, t_s: f64) -> f64 {
        self.gusts.as_ref().map_or(self.mean_m_s, |g| g.speed_m_s(t_s))
    }

    /// The speed at a Runge–Kutta step's stage times t0, t0 + dt/2, t0 + dt [m/s] (the gusts'
    /// phases carried from step to step).
    pub fn stage_speeds_m_s(&mut self, t0: f64, dt: f64) -> [f64; 3] {
        self.gusts.as_mut().map_or([self.mean_m_s; 3], |g| g.stage_speeds_m_s(t0, dt))
    }
}

/// Air density [kg/m³] (MSS `isherwood72.m` [C]).
pub const RHO_AIR_KG_M3: f64 = 1.224;

/// A ship type of Blendermann's table, with its coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendermannType {
    /// Name in the vessel file.
    pub name: &'static str,
    /// Transverse resistance coefficient CD_t.
    pub cd_t: f64,
    /// Longitudinal resistance coefficient on A_F, wind from ahead, CD_l,AF(0).
    pub cd_l_af_bow: f64,
    /// The same, wind from astern, CD_l,AF(π).
    pub cd_l_af_stern: f64,
    /// Cross-force parameter δ.
    pub delta: f64,
    /// Rolling-moment factor κ.
    pub kappa: f64,
}

/// The types the project uses (MSS `blendermann94.m` [C], reference §1.3); the other types of
/// the table are not transcribed.
pub const BLENDERMANN_TYPES: &[BlendermannType] = &[
    BlendermannType { name: "tanker_loaded", cd_t: 0.70, cd_l_af_bow: 0.90, cd_l_af_stern: 0.55, delta: 0.40, kappa: 3.1 },
    BlendermannType { name: "tanker_ballast", cd_t: 0.70, cd_l_af_bow: 0.75, cd_l_af_stern: 0.55, delta: 0.40, kappa: 2.2 },
    BlendermannType { name: "offshore_supply", cd_t: 0.90, cd_l_af_bow: 0.55, cd_l_af_stern: 0.80, delta: 0.55, kappa: 1.2 },
    BlendermannType { name: "tender", cd_t: 0.85, cd_l_af_bow: 0.55, cd_l_af_stern: 0.55, delta: 0.65, kappa: 1.1 },
    BlendermannType { name: "fishing_vessel", cd_t: 0.95, cd_l_af_bow: 0.70, cd_l_af_stern: 0.70, delta: 0.40, kappa: 1.1 },
];

/// A vessel's windage (`[windage]` in its file).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Windage {
    /// The coefficient set.
    pub kind: BlendermannType,
    /// Frontal projected area above the waterline A_F [m²].
    pub frontal_area_m2: f64,
    /// Lateral projected area above the waterline A_L [m²].
    pub lateral_area_m2: f64,
    /// Length overall L_oa [m].
    pub length_overall_m: f64,
    /// Horizontal distance of the lateral area's centroid from midships, + forward, s_L [m].
    pub lateral_centroid_x_m: f64,
    /// Height of the lateral area's centroid above the waterline, s_H [m].
    pub lateral_centroid_height_m: f64,
}

/// Wind loads and their coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindLoads {
    /// Surge force [N].
    pub x_n: f64,
    /// Sway force [N].
    pub y_n: f64,
    /// Yaw moment [N m].
    pub n_nm: f64,
    /// Roll moment [N m].
    pub k_nm: f64,
    /// C_X (on A_F).
    pub cx: f64,
    /// C_Y (on A_L).
    pub cy: f64,
    /// C_N (on A_L·L_oa).
    pub cn: f64,
    /// C_K (on A_L·H_m).
    pub ck: f64,
}

impl Windage {
    /// The loads of a relative wind of `speed_m_s` coming from `angle_rad` off the bow.
    pub fn loads(&self, speed_m_s: f64, angle_rad: f64) -> WindLoads {
        let gamma = crate::units::wrap_to_pi(angle_rad);
        let (sin, cos) = gamma.sin_cos();
        self.loads_at(speed_m_s, gamma, cos, sin)
    }

    /// [`Self::loads`] at the angle γ ∈ [−π, π] whose cosine and sine are known.
    fn loads_at(&self, speed_m_s: f64, gamma: f64, cos_gamma: f64, sin_gamma: f64) -> WindLoads {
        use std::f64::consts::FRAC_PI_2;
        let g = gamma.abs();
        let side = if gamma < 0.0 { -1.0 } else { 1.0 };
        let (cos_g, sin_g) = (cos_gamma, sin_gamma.abs());
        let b = &self.kind;
        let cd_l_af = if g <= FRAC_PI_2 { b.cd_l_af_bow } else { b.cd_l_af_stern };
        let cd_l = cd_l_af * self.frontal_area_m2 / self.lateral_area_m2;
        let sin_2g = 2.0 * sin_g * cos_g;
        let d = 1.0 - 0.5 * b.delta * (1.0 - cd_l / b.cd_t) * sin_2g * sin_2g;
        let cx = -cd_l_af * cos_g / d;
        let cy = -side * b.cd_t * sin_g / d;
        let l = self.length_overall_m;
        let cn = cy * (self.lateral_centroid_x_m / l - 0.18 * (g - FRAC_PI_2));
        let h_m = self.lateral_area_m2 / l;
        let ck = b.kappa * self.lateral_centroid_height_m / h_m * cy;
        let q = 0.5 * RHO_AIR_KG_M3 * speed_m_s * speed_m_s;
        WindLoads {
            x_n: q * cx * self.frontal_area_m2,
            y_n: q * cy * self.lateral_area_m2,
            n_nm: q * cn * self.lateral_area_m2 * l,
            k_nm: q * ck * self.lateral_area_m2 * h_m,
            cx,
            cy,
            cn,
            ck,
        }
    }
}

/// Reads the optional `[windage]` table of a vessel file (problems reported to the table's
/// diagnostics; `None` when absent or invalid).
pub fn read_windage(root: &Table<'_>) -> Option<Windage> {
    let w = root.opt_table("windage")?;
    w.allow(&["source"]);
    let _ = w.opt_string("source");
    let _ = w.choice("model", &["blendermann"], Some("blendermann"));
    let names: Vec<&'static str> = BLENDERMANN_TYPES.iter().map(|t| t.name).collect();
    let kind = w.choice("ship_type", &names, None).and_then(|n| BLENDERMANN_TYPES.iter().find(|t| t.name == n).copied());
    let a_f = w.number("frontal_area_m2", Check::Range(1e-4, 1e5));
    let a_l = w.number("lateral_area_m2", Check::Range(1e-4, 1e6));
    let l = w.number("length_overall_m", Check::Range(0.1, 2000.0));
    let s_l = w.number("lateral_centroid_x_m", Check::Range(-1000.0, 1000.0));
    let s_h = w.number("lateral_centroid_height_m", Check::Range(0.0, 200.0));
    let beyond_ends = matches!((s_l, l), (Some(s_l), Some(l)) if s_l.abs() > 0.5 * l);
    if let (true, Some(s_l), Some(l)) = (beyond_ends, s_l, l) {
        w.report("lateral_centroid_x_m", format!("{s_l} m from midships is beyond the vessel's ends (length overall {l} m)"));
    }
    w.finish();
    if beyond_ends {
        return None;
    }
    Some(Windage {
        kind: kind?,
        frontal_area_m2: a_f?,
        lateral_area_m2: a_l?,
        length_overall_m: l?,
        lateral_centroid_x_m: s_l?,
        lateral_centroid_height_m: s_h?,
    })
}

/// The wind's wrench on a vessel of `windage` at state `x` (η, ν over the ground), in body axes
/// [X, Y, Z, K, M, N], with the loads: the relative wind is the true wind (`speed_m_s` from
/// `from_rad`, NED) less the vessel's velocity over the ground, taken in the body's horizontal
/// plane; its angle off the bow is where it comes from (0 = head wind, + from starboard).
pub fn wind_wrench(windage: &Windage, speed_m_s: f64, from_rad: f64, x: &[f64]) -> ([f64; 6], WindLoads) {
    let rel = relative_wind_body(speed_m_s, from_rad, x);
    let (apparent, angle) = (rel.x.hypot(rel.y), (-rel.y).atan2(-rel.x));
    // The angle's cosine and sine from the components (the same angle, without its trigonometry).
    let (cos, sin) = if apparent > 0.0 { (-rel.x / apparent, -rel.y / apparent) } else { (angle.cos(), angle.sin()) };
    let l = windage.loads_at(apparent, angle, cos, sin);
    ([l.x_n, l.y_n, 0.0, l.k_nm, 0.0, l.n_nm], l)
}

/// The relative (apparent) wind over a vessel at state `x` (η, ν over the ground) in a true wind
/// of `speed_m_s` from `from_rad` (NED): its speed [m/s] and the angle it comes from off the bow
/// [rad] (0 = head wind, + from starboard), in the body's horizontal plane.
pub fn relative_wind(speed_m_s: f64, from_rad: f64, x: &[f64]) -> (f64, f64) {
    let rel = relative_wind_body(speed_m_s, from_rad, x);
    (rel.x.hypot(rel.y), (-rel.y).atan2(-rel.x))
}

/// The air's velocity relative to the vessel in body axes, R(Θ)ᵀ·v_air − ν [m/s].
fn relative_wind_body(speed_m_s: f64, from_rad: f64, x: &[f64]) -> glam::DVec3 {
    let (s, c) = from_rad.sin_cos();
    let air = glam::DVec3::new(-speed_m_s * c, -speed_m_s * s, 0.0);
    let r = crate::kinematics::world_from_body(x[3], x[4], x[5]);
    r.transpose() * air - glam::DVec3::new(x[6], x[7], x[8])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tanker() -> Windage {
        Windage {
            kind: BLENDERMANN_TYPES[0],
            frontal_area_m2: 1660.0,
            lateral_area_m2: 3820.0,
            length_overall_m: 325.5,
            lateral_centroid_x_m: -31.0,
            lateral_centroid_height_m: 8.5,
        }
    }

    #[test]
    fn head_beam_and_stern_winds_give_the_table_coefficients() {
        let w = tanker();
        let head = w.loads(10.0, 0.0);
        assert!((head.cx + 0.90).abs() < 1e-12 && head.cy.abs() < 1e-12, "head wind pushes astern: {head:?}");
        let stern = w.loads(10.0, std::f64::consts::PI);
        assert!((stern.cx - 0.55).abs() < 1e-12, "stern wind pushes ahead: {stern:?}");
        // Beam wind from starboard: D = 1, the full transverse coefficient, towards port, the
        // centre of pressure at the lateral centroid, heeling to port.
        let beam = w.loads(10.0, 90f64.to_radians());
        assert!((beam.cy + 0.70).abs() < 1e-12 && beam.cx.abs() < 1e-12, "{beam:?}");
        assert!((beam.n_nm / beam.y_n - w.lateral_centroid_x_m).abs() < 1e-9);
        assert!((beam.k_nm / beam.y_n - w.kind.kappa * w.lateral_centroid_height_m).abs() < 1e-9);
        assert!(beam.y_n < 0.0 && beam.k_nm < 0.0);
        // Closed form of the force: q·C_Y·A_L.
        let q = 0.5 * RHO_AIR_KG_M3 * 100.0;
        assert!((beam.y_n - q * beam.cy * w.lateral_area_m2).abs() < 1e-9 * beam.y_n.abs());
    }

    #[test]
    fn port_and_starboard_winds_mirror_and_loads_go_as_the_square_of_the_speed() {
        let w = tanker();
        for deg in [10.0, 30.0, 60.0, 89.0, 120.0, 150.0, 179.0] {
            let s = w.loads(12.0, f64::to_radians(deg));
            let p = w.loads(12.0, -f64::to_radians(deg));
            assert_eq!(s.x_n, p.x_n);
            assert_eq!(s.y_n, -p.y_n);
            assert_eq!(s.n_nm, -p.n_nm);
            assert_eq!(s.k_nm, -p.k_nm);
            let double = w.loads(24.0, f64::to_radians(deg));
            assert!((double.y_n - 4.0 * s.y_n).abs() <= 1e-12 * s.y_n.abs().max(1.0));
            assert!((double.x_n - 4.0 * s.x_n).abs() <= 1e-12 * s.x_n.abs().max(1.0));
        }
        // Wind from forward of the beam turns the bow away from it (to leeward).
        assert!(w.loads(12.0, f64::to_radians(30.0)).n_nm < 0.0);
        // No jump where the longitudinal coefficient changes at the beam.
        let beam = std::f64::consts::FRAC_PI_2;
        let (a, b) = (w.loads(12.0, beam - 1e-7), w.loads(12.0, beam + 1e-7));
        let q_af = 0.5 * RHO_AIR_KG_M3 * 144.0 * w.frontal_area_m2;
        assert!((a.x_n - b.x_n).abs() < 1e-5 * q_af && (a.y_n - b.y_n).abs() < 1e-6 * a.y_n.abs(), "{a:?} {b:?}");
    }
}
