//! Stop-gap four-quadrant curves of the Ka 4-70 screw in nozzle 19A (models.md §5.5 with
//! correction §0.1.1). **Project stop-gap — not Oosterveld data.**
//!
//! The Ka 4-70/19A four-quadrant Fourier tables of Oosterveld (1970, NSMB Publication 345) are
//! not available to the project (`assets/propellers/ka470_19a_4q.toml` records that). Until
//! they are, CT* and CQ* are built separately, at the chosen P/D, as the composite of
//! [`super::composite`]:
//!
//! 1. Quadrant 1, `0 ≤ beta ≤ beta_0`: the Ka 4-70/19A polynomial of [`super::ka470`]
//!    (Oosterveld 1970; Kuiper 1992), `X_K(beta) = K_X(J)/((π/8)(J² + (0.7π)²))`,
//!    `J = 0.7π·tan(beta)`. `beta_0` is where K_T (for CT*) or K_Q (for CQ*) reaches zero.
//!    The first quadrant is exact by construction up to there.
//! 2. Shape: the open Wageningen B4-70 four-quadrant series of Roddy, Hess & Faller (2006) at
//!    the same P/D (linear interpolation of the Fourier coefficients, [`super::fourier`]).
//! 3. Scale at beta = 0: `s_T = CT*_K(0)/CT*_B(0)`, `s_Q = CQ*_K(0)/CQ*_B(0)` (P/D 1.0:
//!    s_T = 1.168, s_Q = 0.670). `s·X_B` is used from the bridge end to 360°, so the curve is
//!    continuous at 0 = 360° (with a slope jump there).
//! 4. Bridge: cubic Hermite in beta on (beta_0, 45°) matching value and slope (central
//!    differences) at both ends.
//! 5. No Fourier refit: the composite is evaluated directly (correction §0.1.1; a K = 20 refit
//!    rings at the 0/360° kink and misses the 2 % first-quadrant check).
//!
//! **Open uncertainty.** A ducted screw behaves differently from an open one astern (Q2, Q3)
//! and with inflow from behind (Q4, which governs escort thrust at ASD angles beyond 90°),
//! including nozzle thrust and drag; the ducted-to-open ratio is unknown. The quadrant 2–4
//! scale factors of [`CompositeOptions`] (default 1.0) are the sensitivity parameters for it.
//! Replace the whole construction by the NSMB table when it is obtained.

use super::composite::{CompositeCurves, CompositeOptions, CurveSpec};
use super::error::Result;
use super::fourier::RoddyTable;
use super::ka470::{Ka470Poly, Ka470Screw};
use super::open_water::FourQuadrantCurves;

/// Label that must accompany these curves in docs and outputs.
pub const STOPGAP_LABEL: &str = "project stop-gap — not Oosterveld data";

/// Stop-gap four-quadrant CT*(beta), CQ*(beta) of the Ka 4-70/19A at one P/D.
#[derive(Debug, Clone, PartialEq)]
pub struct Ka470StopGap {
    screw: Ka470Screw,
    curves: CompositeCurves,
}

impl Ka470StopGap {
    /// Builds the curves at pitch ratio `pd` from the Ka polynomial and the Roddy table.
    ///
    /// Errors if `pd` is outside the Ka validity range (0.6…1.4) or the B4-70 table range,
    /// or if the construction fails (see [`CompositeCurves::new`]).
    pub fn new(poly: &Ka470Poly, roddy: &RoddyTable, pd: f64, options: CompositeOptions) -> Result<Self> {
        let screw = poly.at_pd(pd)?;
        let shape = roddy.b4_70_at_pd(pd)?;
        let curves = CompositeCurves::new(
            shape,
            CurveSpec::PolynomialQ1 { k_of_j: screw.kt_polynomial().clone() },
            CurveSpec::PolynomialQ1 { k_of_j: screw.kq_polynomial().clone() },
            options,
        )?;
        Ok(Self { screw, curves })
    }

    /// Convenience: parses the texts of `ka470_19a_poly.toml` and `bseries_4q_roddy.toml`
    /// and calls [`Self::new`].
    pub fn from_toml_strs(ka_poly_toml: &str, roddy_toml: &str, pd: f64, options: CompositeOptions) -> Result<Self> {
        let poly = Ka470Poly::from_toml_str(ka_poly_toml)?;
        let roddy = RoddyTable::from_toml_str(roddy_toml)?;
        Self::new(&poly, &roddy, pd, options)
    }

    /// [`STOPGAP_LABEL`].
    pub fn label(&self) -> &'static str {
        STOPGAP_LABEL
    }

    /// Pitch ratio P/D [-].
    pub fn pd(&self) -> f64 {
        self.screw.pd()
    }

    /// The first-quadrant Ka 4-70/19A polynomials at this P/D.
    pub fn screw(&self) -> &Ka470Screw {
        &self.screw
    }

    /// The composite curves (shape, scales, bridge data).
    pub fn curves(&self) -> &CompositeCurves {
        &self.curves
    }

    /// Thrust shape scale s_T = CT*_K(0)/CT*_B(0) [-].
    pub fn s_t(&self) -> f64 {
        self.curves.s_t()
    }

    /// Torque shape scale s_Q = CQ*_K(0)/CQ*_B(0) [-].
    pub fn s_q(&self) -> f64 {
        self.curves.s_q()
    }

    /// J_0 where K_T = 0 [-].
    pub fn j0_t(&self) -> f64 {
        self.curves.j0_t().unwrap_or(f64::NAN)
    }

    /// J where K_Q = 0 [-].
    pub fn j0_q(&self) -> f64 {
        self.curves.j0_q().unwrap_or(f64::NAN)
    }

    /// beta_0 of CT* \[rad\] (end of the exact polynomial part).
    pub fn beta0_t(&self) -> f64 {
        self.curves.beta0_t().unwrap_or(f64::NAN)
    }

    /// beta_0 of CQ* \[rad\].
    pub fn beta0_q(&self) -> f64 {
        self.curves.beta0_q().unwrap_or(f64::NAN)
    }
}

impl FourQuadrantCurves for Ka470StopGap {
    fn ct_star(&self, beta_4q: f64) -> f64 {
        self.curves.ct_star(beta_4q)
    }

    fn cq_star(&self, beta_4q: f64) -> f64 {
        self.curves.cq_star(beta_4q)
    }

    #[inline]
    fn coefficients(&self, beta_4q: f64) -> (f64, f64) {
        self.curves.coefficients(beta_4q)
    }

    #[inline]
    fn coefficients_with_j(&self, beta_4q: f64, j: f64) -> (f64, f64) {
        self.curves.coefficients_with_j(beta_4q, j)
    }
}

#[cfg(test)]
mod tests {
    use super::super::composite::QuadrantScales;
    use super::super::composite::tests::max_difference;
    use super::super::error::PropellerError;
    use super::super::numerics::test_util::{jump_scan, one_sided_slopes};
    use super::super::open_water::{beta_from_j, kt_per_ct_star, open_water};
    use super::*;
    use std::f64::consts::TAU;

    const KA: &str = include_str!("../../../assets/propellers/ka470_19a_poly.toml");
    const RODDY: &str = include_str!("../../../assets/propellers/bseries_4q_roddy.toml");

    fn stopgap(pd: f64) -> Ka470StopGap {
        Ka470StopGap::from_toml_strs(KA, RODDY, pd, CompositeOptions::default()).unwrap()
    }

    /// Largest relative Q1 error of K_T and K_Q against the polynomial for 0 <= J <= J_0.
    fn q1_errors(c: &Ka470StopGap) -> (f64, f64) {
        let s = c.screw();
        let j0 = c.j0_t();
        let (mut et, mut eq): (f64, f64) = (0.0, 0.0);
        for i in 0..=1000 {
            let j = j0 * f64::from(i) / 1000.0;
            let b = beta_from_j(j);
            let (ct, cq) = c.coefficients(b);
            let kt = ct * kt_per_ct_star(j);
            let kq = cq * kt_per_ct_star(j);
            // Relative to the local value, with a floor of 1 % of the J = 0 value near zero.
            et = et.max((kt - s.kt(j)).abs() / s.kt(j).abs().max(0.01 * s.kt(0.0)));
            eq = eq.max((kq - s.kq(j)).abs() / s.kq(j).abs().max(0.01 * s.kq(0.0)));
        }
        (et, eq)
    }

    #[test]
    fn scales_and_zero_crossings_at_pd_1() {
        let c = stopgap(1.0);
        // models.md 5.5 step 3: s_T = 1.168, s_Q = 0.670 at P/D 1.0.
        assert!((c.s_t() - 1.168).abs() < 5e-4, "s_T {}", c.s_t());
        assert!((c.s_q() - 0.670).abs() < 5e-4, "s_Q {}", c.s_q());
        // ka470_19a_4q.toml [stopgap]: beta_0 = 20.7 deg (T), 25.0 deg (Q).
        assert!((c.beta0_t().to_degrees() - 20.7).abs() < 0.05);
        assert!((c.beta0_q().to_degrees() - 25.0).abs() < 0.05);
        assert!((c.j0_t() - 0.832).abs() < 5e-4);
        assert_eq!(c.label(), "project stop-gap — not Oosterveld data");
        assert_eq!(c.pd(), 1.0);
    }

    /// Given the advance ratio of the same inflow, the curves give what they give from the
    /// pitch angle alone (to the tangent's rounding), in the polynomial region and beyond.
    #[test]
    fn the_advance_ratio_given_changes_nothing_but_the_rounding() {
        let c = stopgap(1.0);
        for i in 0..=400 {
            let beta = f64::from(i) / 400.0 * 80f64.to_radians();
            let j = super::super::open_water::SEVEN_TENTHS_PI * beta.tan();
            let (ct, cq) = c.coefficients(beta);
            let (ct_j, cq_j) = c.coefficients_with_j(beta, j);
            assert!((ct - ct_j).abs() <= 1e-13 * ct.abs().max(1e-3), "β {beta}: CT* {ct} against {ct_j}");
            assert!((cq - cq_j).abs() <= 1e-13 * cq.abs().max(1e-3), "β {beta}: CQ* {cq} against {cq_j}");
        }
        // And open water, which passes J = V_a/(nD), gives K_T of the polynomial at that J.
        let s = c.screw();
        for j in [0.0, 0.2, 0.5, 0.8] {
            let l = open_water(&c, 5.0, j * 5.0 * 2.0, 2.0, 1025.0);
            let kt = l.thrust_n / (1025.0 * 25.0 * 16.0);
            assert!((kt - s.kt(j)).abs() < 1e-12, "J {j}: K_T {kt} against {}", s.kt(j));
        }
    }

    #[test]
    fn first_quadrant_reproduces_the_polynomial() {
        for pd in [0.6, 0.8, 1.0, 1.2, 1.4] {
            let c = stopgap(pd);
            let (et, eq) = q1_errors(&c);
            // Exact by construction (the composite *is* the polynomial up to beta_0).
            assert!(et < 1e-12 && eq < 1e-12, "P/D {pd}: {et:e} {eq:e}");
            assert!(et < 0.02 && eq < 0.02);
            // K_Q stays the polynomial beyond J_0 up to its own zero.
            let jq = c.j0_q();
            for j in [c.j0_t(), 0.5 * (c.j0_t() + jq), jq] {
                let kq = c.cq_star(beta_from_j(j)) * kt_per_ct_star(j);
                assert!((kq - c.screw().kq(j)).abs() < 1e-14, "P/D {pd}, J {j}");
            }
        }
    }

    #[test]
    fn continuous_with_continuous_slope_at_the_bridge_ends() {
        for pd in [0.6, 1.0, 1.4] {
            let c = stopgap(pd);
            for (name, f) in [("CT*", &(|b: f64| c.ct_star(b)) as &dyn Fn(f64) -> f64), ("CQ*", &|b: f64| c.cq_star(b))] {
                let (ratio, at) = jump_scan(f, 0.01);
                assert!(ratio < 1.05, "P/D {pd} {name}: jump ratio {ratio} at {at} deg");
                // No jump at 0 = 360 deg.
                assert!((f(TAU - 1e-10) - f(0.0)).abs() < 1e-8, "P/D {pd} {name}");
            }
            let ends = [(c.beta0_t(), c.curves().beta_bridge(), true), (c.beta0_q(), c.curves().beta_bridge(), false)];
            for (b0, bb, thrust) in ends {
                let f = |b: f64| if thrust { c.ct_star(b) } else { c.cq_star(b) };
                for b in [b0, bb] {
                    let (l, r) = (f(b - 1e-12), f(b + 1e-12));
                    assert!((l - r).abs() < 1e-10, "P/D {pd}: value jump at {b}");
                    let (sl, sr) = one_sided_slopes(f, b, 1e-4);
                    assert!(
                        (sl - sr).abs() < 1e-5 + 1e-4 * sl.abs(),
                        "P/D {pd} thrust {thrust}: slope {sl} vs {sr} at {} deg",
                        b.to_degrees()
                    );
                }
            }
        }
    }

    #[test]
    fn slope_jump_at_zero_is_only_a_kink() {
        // The polynomial and the B4-70 shape have different slopes at beta = 0 (the reason for
        // correction 0.1.1); the value is continuous.
        let c = stopgap(1.0);
        let (sl, sr) = one_sided_slopes(|b| c.ct_star(b), TAU, 1e-4);
        let (sl0, sr0) = one_sided_slopes(|b| c.ct_star(b), 0.0, 1e-4);
        assert!((sl - sl0).abs() < 1e-6 && (sr - sr0).abs() < 1e-6);
        // Right of 0: polynomial slope dCT*/dbeta = K_T'(0)/((pi/8) 0.7 pi).
        let kt1 = c.screw().kt_polynomial().coefficients()[1];
        let expected = kt1 / (std::f64::consts::PI / 8.0 * 0.7 * std::f64::consts::PI);
        assert!((sr - expected).abs() < 1e-5, "{sr} vs {expected}");
        assert!((sl - sr).abs() > 0.1, "kink expected: {sl} vs {sr}");
    }

    #[test]
    fn loads_have_the_expected_signs() {
        let c = stopgap(1.0);
        let (d, rho) = (2.8, 1025.0);
        let n = 3.5; // rev/s
        let v = 0.7 * std::f64::consts::PI * n * d; // inflow equal to the 0.7R speed
        let ow = |n: f64, va: f64| open_water(&c, n, va, d, rho);
        // Bollard ahead: thrust ahead, torque positive; K_T = 0.5257 of the polynomial.
        let l = ow(n, 0.0);
        assert!(l.thrust_n > 0.0 && l.torque_nm > 0.0);
        let kt = l.thrust_n / (rho * n * n * d.powi(4));
        assert!((kt - 0.5257).abs() < 5e-5, "{kt}");
        // Q1 at J beyond J_0: thrust reverses.
        assert!(ow(n, 1.2 * c.j0_t() * n * d).thrust_n < 0.0);
        // Shaft stopped, inflow from ahead: drag, and the flow turns the screw ahead.
        let l = ow(0.0, 3.0);
        assert!(l.thrust_n < 0.0 && l.torque_nm < 0.0 && l.quadrant == 1);
        // Q2 crash stop (n < 0, V_a > 0) and bollard astern: astern thrust.
        for va in [0.5 * v, 0.1 * v, 0.0] {
            let l = ow(-n, va);
            assert!(l.thrust_n < 0.0 && l.torque_nm < 0.0, "{va}: {l:?}");
            assert_eq!(l.quadrant, 2);
        }
        // Q3 with small astern inflow: still astern thrust.
        let l = ow(-n, -0.1 * v);
        assert!(l.thrust_n < 0.0 && l.quadrant == 3);
        // Shaft stopped, inflow from behind: pushed ahead.
        let l = ow(0.0, -3.0);
        assert!(l.thrust_n > 0.0 && l.quadrant == 4);
        // Q4 (n > 0, V_a < 0, the escort case): thrust ahead, positive torque.
        for va in [-0.05 * v, -0.5 * v, -2.0 * v] {
            let l = ow(n, va);
            assert!(l.thrust_n > 0.0 && l.torque_nm > 0.0 && l.quadrant == 4, "{va}");
        }
        // At rest: nothing.
        let l = ow(0.0, 0.0);
        assert_eq!((l.thrust_n, l.torque_nm), (0.0, 0.0));
    }

    #[test]
    fn sensitivity_factors_act_outside_quadrant_1_only() {
        let base = stopgap(1.0);
        let opts = CompositeOptions {
            thrust_scales: QuadrantScales { q4: 0.8, ..QuadrantScales::default() },
            torque_scales: QuadrantScales { q2: 1.3, ..QuadrantScales::default() },
            ..CompositeOptions::default()
        };
        let c = Ka470StopGap::from_toml_strs(KA, RODDY, 1.0, opts).unwrap();
        for deg in [0.0, 10.0, 21.0, 40.0, 80.0] {
            let b = f64::to_radians(deg);
            assert_eq!(c.coefficients(b), base.coefficients(b), "{deg}");
        }
        let b = 315f64.to_radians();
        assert!((c.ct_star(b) / base.ct_star(b) - 0.8).abs() < 1e-12);
        assert_eq!(c.cq_star(b), base.cq_star(b));
        let b = 135f64.to_radians();
        assert!((c.cq_star(b) / base.cq_star(b) - 1.3).abs() < 1e-12);
        let (ratio, at) = jump_scan(|b| c.ct_star(b), 0.01);
        assert!(ratio < 1.05, "{ratio} at {at}");
    }

    #[test]
    fn tabulated_shape_matches_the_direct_composite() {
        for pd in [0.6, 1.0, 1.4] {
            let fast = stopgap(pd);
            let opts = CompositeOptions { shape_table_intervals: 0, ..CompositeOptions::default() };
            let direct = Ka470StopGap::from_toml_strs(KA, RODDY, pd, opts).unwrap();
            assert!(fast.curves().is_tabulated() && !direct.curves().is_tabulated());
            let (e, peak) = max_difference(&fast, &direct);
            assert!(e[0] < 1e-6 * peak[0], "P/D {pd}: CT* {:e}", e[0] / peak[0]);
            assert!(e[1] < 1e-6 * peak[1], "P/D {pd}: CQ* {:e}", e[1] / peak[1]);
            assert!((fast.s_t() - direct.s_t()).abs() < 1e-9 * direct.s_t());
        }
    }

    #[test]
    fn invalid_inputs_are_errors() {
        // P/D 0.5 exists in the Roddy table but not in the Ka regression.
        let e = Ka470StopGap::from_toml_strs(KA, RODDY, 0.5, CompositeOptions::default()).unwrap_err();
        assert!(matches!(e, PropellerError::OutOfRange { .. }), "{e}");
        let e = Ka470StopGap::from_toml_strs(KA, RODDY, 1.5, CompositeOptions::default()).unwrap_err();
        assert!(e.to_string().contains("P/D"), "{e}");
        let e = Ka470StopGap::from_toml_strs(KA, "[meta]", 1.0, CompositeOptions::default()).unwrap_err();
        assert!(e.to_string().contains("meta.scaling_thrust"), "{e}");
        let opts = CompositeOptions {
            beta_bridge_rad: 22f64.to_radians(), // before beta_0 of K_Q (25 deg)
            ..CompositeOptions::default()
        };
        assert!(Ka470StopGap::from_toml_strs(KA, RODDY, 1.0, opts).is_err());
    }
}
