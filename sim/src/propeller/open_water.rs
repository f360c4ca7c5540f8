//! Four-quadrant open-water representation of a propeller (models.md §5.3).
//!
//! Convention of van Lammeren, van Manen & Oosterveld (1969), as used by Roddy, Hess & Faller
//! (2006), NSWCCD-50-TR-2006/004:
//!
//! ```text
//! beta_4q = atan2(V_a, 0.7·π·n·D)                 mapped to [0, 2π)
//! V_r²    = V_a² + (0.7·π·n·D)²
//! T       = CT*(beta_4q) · ½ρV_r² · (π/4)·D²       total thrust (propeller + nozzle for a ducted screw)
//! Q       = CQ*(beta_4q) · ½ρV_r² · (π/4)·D³
//! T = Q = 0 if V_r < 1e-6 m/s
//! ```
//!
//! Quadrants (by the signs of n and V_a):
//!
//! | quadrant | n     | V_a   | beta_4q      | situation                               |
//! |----------|-------|-------|--------------|-----------------------------------------|
//! | 1        | n ≥ 0 | ≥ 0   | 0 … 90°      | ahead rotation, ahead inflow (normal)   |
//! | 2        | n < 0 | ≥ 0   | 90° … 180°   | astern rotation, ahead inflow (crash stop) |
//! | 3        | n < 0 | < 0   | 180° … 270°  | astern rotation, astern inflow          |
//! | 4        | n ≥ 0 | < 0   | 270° … 360°  | ahead rotation, inflow from behind (escort, ASD angle > 90°) |
//!
//! First-quadrant link with the usual coefficients, `J = V_a/(nD) = 0.7π·tan(beta_4q)`:
//! `K_T = CT*·(π/8)(J² + (0.7π)²)`, `K_Q = CQ*·(π/8)(J² + (0.7π)²)`; at J = 0,
//! `K_T = 1.8991·CT*` ([`KT_PER_CT_STAR_AT_J0`]).
//!
//! Sign convention: T > 0 pushes the ship ahead (along the propeller's ahead axis);
//! Q > 0 is the torque the water exerts *against* ahead rotation, i.e. the torque the shaft has
//! to deliver to keep an ahead-turning screw turning.

use std::f64::consts::{PI, TAU};

/// `0.7·π`: the ratio of the 0.7R blade-section circumferential speed to `n·D`.
pub const SEVEN_TENTHS_PI: f64 = 0.7 * PI;

/// `(π/8)·(0.7π)² ≈ 1.8991`: K_T/CT* (and K_Q/CQ*) at J = 0.
pub const KT_PER_CT_STAR_AT_J0: f64 = PI / 8.0 * SEVEN_TENTHS_PI * SEVEN_TENTHS_PI;

/// Below this resultant inflow speed [m/s] thrust and torque are set to zero.
pub const V_R_MIN_M_S: f64 = 1e-6;

/// Four-quadrant open-water characteristic: CT*(beta_4q) and CQ*(beta_4q).
///
/// Implementations must accept any real `beta_4q` \[rad\] (they are 2π-periodic); callers
/// normally pass values in `[0, 2π)`. Both coefficients are dimensionless.
pub trait FourQuadrantCurves: Send + Sync + std::fmt::Debug {
    /// Thrust coefficient `CT* = T / (½ρV_r²(π/4)D²)` at the hydrodynamic pitch angle
    /// `beta_4q` \[rad\].
    fn ct_star(&self, beta_4q: f64) -> f64;

    /// Torque coefficient `CQ* = Q / (½ρV_r²(π/4)D³)` at `beta_4q` \[rad\].
    fn cq_star(&self, beta_4q: f64) -> f64;

    /// `(CT*, CQ*)` at `beta_4q` \[rad\]. Implementations may override it to share work between
    /// the two coefficients.
    fn coefficients(&self, beta_4q: f64) -> (f64, f64) {
        (self.ct_star(beta_4q), self.cq_star(beta_4q))
    }

    /// `(CT*, CQ*)` at `beta_4q`, given also the advance ratio `j = V_a/(nD)` of the same inflow
    /// (n ≠ 0). Curves defined in the first quadrant by K_T(J), K_Q(J) use it instead of
    /// recovering J = 0.7π tan β (a tangent, and its rounding); the others ignore it.
    fn coefficients_with_j(&self, beta_4q: f64, j: f64) -> (f64, f64) {
        let _ = j;
        self.coefficients(beta_4q)
    }
}

/// Result of one open-water evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OpenWaterLoads {
    /// Total thrust T \[N\] (positive ahead).
    pub thrust_n: f64,
    /// Torque Q [N·m] (positive against ahead rotation).
    pub torque_nm: f64,
    /// Hydrodynamic pitch angle beta_4q \[rad\], in `[0, 2π)`.
    pub beta_4q_rad: f64,
    /// Quadrant 1…4 by the signs of n and V_a (see the module table).
    pub quadrant: u8,
    /// Advance ratio `J = V_a/(n·D)` [-], `None` when n = 0. It is signed: negative in
    /// quadrants 2 and 4.
    pub j: Option<f64>,
}

/// Hydrodynamic pitch angle `beta_4q = atan2(V_a, 0.7π·n·D)` \[rad\], in `[0, 2π)`.
///
/// `n_rps` [rev/s], `va_m_s` [m/s], `diameter_m` \[m\] (> 0). Signed zeros are treated as +0, so
/// `n = −0` behaves like `n = 0`.
#[inline]
pub fn beta_4q(n_rps: f64, va_m_s: f64, diameter_m: f64) -> f64 {
    let x = positive_zero(SEVEN_TENTHS_PI * n_rps * diameter_m);
    let y = positive_zero(va_m_s);
    wrap_beta(crate::trig::atan2(y, x))
}

/// Maps an angle \[rad\] to `[0, 2π)`.
#[inline]
pub fn wrap_beta(beta: f64) -> f64 {
    let b = if (0.0..TAU).contains(&beta) { beta } else { beta.rem_euclid(TAU) };
    // rem_euclid of a tiny negative number can round up to exactly 2π.
    if b >= TAU { 0.0 } else { b }
}

/// Quadrant 1…4 from the signs of `n_rps` and `va_m_s` (module table; zeros count as ≥ 0).
#[inline]
pub fn quadrant(n_rps: f64, va_m_s: f64) -> u8 {
    match (n_rps >= 0.0, va_m_s >= 0.0) {
        (true, true) => 1,
        (false, true) => 2,
        (false, false) => 3,
        (true, false) => 4,
    }
}

/// `(π/8)·(J² + (0.7π)²)`: the factor from CT* (CQ*) to K_T (K_Q) in quadrant 1.
#[inline]
pub fn kt_per_ct_star(j: f64) -> f64 {
    PI / 8.0 * (j * j + SEVEN_TENTHS_PI * SEVEN_TENTHS_PI)
}

/// Advance ratio in quadrant 1 from the pitch angle: `J = 0.7π·tan(beta_4q)`.
#[inline]
pub fn j_from_beta(beta_4q: f64) -> f64 {
    SEVEN_TENTHS_PI * crate::trig::tan(beta_4q)
}

/// Pitch angle in quadrant 1 from the advance ratio: `beta_4q = atan(J/(0.7π))`.
#[inline]
pub fn beta_from_j(j: f64) -> f64 {
    (j / SEVEN_TENTHS_PI).atan()
}

/// Open-water thrust and torque of a propeller in any quadrant.
///
/// * `curves`: the four-quadrant characteristic.
/// * `n_rps`: shaft speed n [rev/s], positive for ahead rotation.
/// * `va_m_s`: advance speed V_a [m/s] along the propeller's ahead axis (positive for inflow
///   from ahead).
/// * `diameter_m`: propeller diameter D \[m\] (> 0).
/// * `rho`: water density ρ [kg/m³] (> 0).
///
/// Returns T \[N\], Q [N·m], beta_4q, the quadrant and J (`None` at n = 0). Non-finite inputs
/// give non-finite loads; the function never panics.
#[inline]
pub fn open_water<C: FourQuadrantCurves + ?Sized>(curves: &C, n_rps: f64, va_m_s: f64, diameter_m: f64, rho: f64) -> OpenWaterLoads {
    let tip = positive_zero(SEVEN_TENTHS_PI * n_rps * diameter_m);
    let va = positive_zero(va_m_s);
    let beta = wrap_beta(crate::trig::atan2(va, tip));
    let vr2 = va * va + tip * tip;
    let quadrant = quadrant(n_rps, va_m_s);
    let j = if n_rps == 0.0 { None } else { Some(va_m_s / (n_rps * diameter_m)) };
    if vr2 < V_R_MIN_M_S * V_R_MIN_M_S {
        return OpenWaterLoads { thrust_n: 0.0, torque_nm: 0.0, beta_4q_rad: beta, quadrant, j };
    }
    let (ct, cq) = match j {
        Some(j) => curves.coefficients_with_j(beta, j),
        None => curves.coefficients(beta),
    };
    // ½ρV_r²(π/4)D²
    let force_scale = 0.5 * rho * vr2 * (PI / 4.0) * diameter_m * diameter_m;
    OpenWaterLoads { thrust_n: ct * force_scale, torque_nm: cq * force_scale * diameter_m, beta_4q_rad: beta, quadrant, j }
}

/// Turns −0.0 into +0.0 so that `atan2` puts n = 0 / V_a = 0 on the documented side.
#[inline]
fn positive_zero(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Analytic test curves: CT* = cos(beta) (+ offset), CQ* = 0.1·cos(beta).
    #[derive(Debug)]
    struct Cosine;

    impl FourQuadrantCurves for Cosine {
        fn ct_star(&self, beta_4q: f64) -> f64 {
            beta_4q.cos()
        }
        fn cq_star(&self, beta_4q: f64) -> f64 {
            0.1 * beta_4q.cos() + 0.01
        }
    }

    #[test]
    fn constant_1_8991() {
        assert!((KT_PER_CT_STAR_AT_J0 - 1.8991).abs() < 5e-5);
        assert!((kt_per_ct_star(0.0) - KT_PER_CT_STAR_AT_J0).abs() < 1e-15);
    }

    #[test]
    fn beta_and_quadrants() {
        let d = 2.0;
        let deg = |b: f64| b.to_degrees();
        // Quadrant centres.
        let x = SEVEN_TENTHS_PI * d; // V_a equal to the 0.7R circumferential speed at n = 1
        let cases = [
            (1.0, x, 45.0, 1u8),
            (-1.0, x, 135.0, 2),
            (-1.0, -x, 225.0, 3),
            (1.0, -x, 315.0, 4),
            (1.0, 0.0, 0.0, 1),
            (0.0, 1.0, 90.0, 1),
            (-1.0, 0.0, 180.0, 2),
            (0.0, -1.0, 270.0, 4),
        ];
        for (n, va, expect_deg, q) in cases {
            let b = beta_4q(n, va, d);
            assert!((deg(b) - expect_deg).abs() < 1e-10, "n {n} va {va}: {}", deg(b));
            assert_eq!(quadrant(n, va), q, "n {n} va {va}");
            let l = open_water(&Cosine, n, va, d, 1025.0);
            assert_eq!(l.quadrant, q);
            assert!((l.beta_4q_rad - b).abs() < 1e-15);
            assert!((0.0..TAU).contains(&l.beta_4q_rad));
        }
        // Signed zeros: n = -0 counts as n = 0 (beta = 90 deg, quadrant 1 for V_a > 0).
        assert!((deg(beta_4q(-0.0, 1.0, d)) - 90.0).abs() < 1e-12);
        assert_eq!(beta_4q(1.0, -0.0, d), 0.0);
        assert_eq!(quadrant(-0.0, -0.0), 1);
        // Just below 2π stays below 2π; the wrap is in [0, 2π).
        let b = beta_4q(1.0, -1e-300, d);
        assert!((0.0..TAU).contains(&b));
        assert_eq!(wrap_beta(-1e-300), 0.0);
        assert!((wrap_beta(-FRAC_PI_2_TEST) - 1.5 * PI).abs() < 1e-15);
        assert!((wrap_beta(7.0) - (7.0 - TAU)).abs() < 1e-15);
    }

    const FRAC_PI_2_TEST: f64 = std::f64::consts::FRAC_PI_2;

    #[test]
    fn loads_scale_with_resultant_speed() {
        let (n, va, d, rho) = (3.0, 4.0, 2.8, 1025.0);
        let l = open_water(&Cosine, n, va, d, rho);
        let b = beta_4q(n, va, d);
        let vr2 = va * va + (SEVEN_TENTHS_PI * n * d).powi(2);
        let t = b.cos() * 0.5 * rho * vr2 * PI / 4.0 * d * d;
        let q = (0.1 * b.cos() + 0.01) * 0.5 * rho * vr2 * PI / 4.0 * d.powi(3);
        assert!((l.thrust_n - t).abs() < 1e-9 * t.abs());
        assert!((l.torque_nm - q).abs() < 1e-9 * q.abs());
        assert!((l.j.unwrap() - va / (n * d)).abs() < 1e-15);
        // Quadrant-1 link: T = K_T rho n^2 D^4 with K_T = CT* (pi/8)(J^2 + (0.7 pi)^2).
        let j = j_from_beta(b);
        assert!((j - va / (n * d)).abs() < 1e-12);
        assert!((beta_from_j(j) - b).abs() < 1e-15);
        let kt = b.cos() * kt_per_ct_star(j);
        assert!((kt * rho * n * n * d.powi(4) - l.thrust_n).abs() < 1e-9 * t.abs());
    }

    #[test]
    fn zero_at_rest() {
        let l = open_water(&Cosine, 0.0, 0.0, 2.8, 1025.0);
        assert_eq!(l.thrust_n, 0.0);
        assert_eq!(l.torque_nm, 0.0);
        assert_eq!(l.j, None);
        // Below the V_r threshold as well.
        let l = open_water(&Cosine, 1e-9, -1e-8, 2.8, 1025.0);
        assert_eq!((l.thrust_n, l.torque_nm), (0.0, 0.0));
        // But not above it.
        let l = open_water(&Cosine, 0.0, 1e-3, 2.8, 1025.0);
        assert!(l.thrust_n != 0.0);
        assert_eq!(l.j, None);
    }

    #[test]
    fn non_finite_inputs_do_not_panic() {
        let l = open_water(&Cosine, f64::NAN, 1.0, 2.8, 1025.0);
        assert!(!l.thrust_n.is_finite() || l.thrust_n == 0.0);
        let l = open_water(&Cosine, 1.0, f64::INFINITY, 2.8, 1025.0);
        assert!(!l.thrust_n.is_finite());
    }
}
