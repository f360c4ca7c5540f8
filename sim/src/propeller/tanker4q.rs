//! Four-quadrant open-water model of the tanker propeller (KVLCC2: FP, Z = 4, D = 9.86 m,
//! P/D = 0.721, Ae/A0 = 0.431; models.md §3.6). Project construction \[A\].
//!
//! The MMG polynomial `K_T = k0 + k1·J + k2·J²` (Yasukawa & Yoshimura 2015; KVLCC2 values
//! k0 = 0.2931, k1 = −0.2753, k2 = −0.1385) holds only for n > 0 and 0 ≤ J ≤ J_0 (J_0 ≈ 0.768
//! where K_T = 0). Elsewhere the four-quadrant form of [`super::open_water`] is needed:
//!
//! * **Shape:** the Wageningen B4-70 four-quadrant series of Roddy, Hess & Faller (2006),
//!   coefficients interpolated linearly in P/D (between the P/D 0.6 and 0.8 sets for 0.721).
//! * **CT*:** for `0 ≤ beta ≤ beta_0` (`0 ≤ J ≤ J_0`) the MMG polynomial exactly,
//!   `CT* = K_T(J)/((π/8)(J² + (0.7π)²))`; elsewhere the shape scaled so that
//!   `CT*(0) = k0/1.8991`; a cubic-Hermite bridge on (beta_0, 45°) in between, matching value
//!   and slope (the rule of models.md §5.5 step 4; see [`super::composite`]).
//! * **CQ*:** there is no MMG torque polynomial, so CQ* is the scaled B4-70 shape everywhere,
//!   including quadrant 1, with the scale chosen so that `K_Q(J = 0) = kq0`. The project value
//!   of kq0 is the Wageningen B-series polynomial (Oosterveld & van Oossanen 1975) at Z = 4,
//!   Ae/A0 = 0.431, P/D = 0.721 ([`bseries_kq0`]: 0.03115, quoted as 0.0312 in models.md).
//! * k0, k1, k2, P/D and kq0 are constructor inputs ([`TankerCurveParams`]), normally read from
//!   the vessel file; none is a constant of this module.
//!
//! Supporting check (models.md §3.6): the B-series polynomial gives K_T(0) = 0.2923 for the
//! same screw against the MMG k0 = 0.2931, so a B4-43 equivalent is a fair stand-in. Thrust
//! deduction, shaft states (locked or windmilling) and the rudder inflow belong to the
//! callers.

use super::bseries::{BSeriesPoly, ScrewGeometry};
use super::composite::{CompositeCurves, CompositeOptions, CurveSpec};
use super::error::{PropellerError, Result};
use super::fourier::RoddyTable;
use super::numerics::{Polynomial, first_root};
use super::open_water::FourQuadrantCurves;

/// MMG open-water thrust polynomial `K_T = k0 + k1·J + k2·J²` (quadrant 1 only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MmgThrustPolynomial {
    /// k0 [-] (K_T at J = 0; > 0).
    pub k0: f64,
    /// k1 [-].
    pub k1: f64,
    /// k2 [-].
    pub k2: f64,
}

impl MmgThrustPolynomial {
    /// K_T at advance ratio `j`.
    pub fn kt(&self, j: f64) -> f64 {
        self.k0 + j * (self.k1 + j * self.k2)
    }

    /// J_0: the first J in [0, 3] where K_T = 0.
    pub fn j0(&self) -> Result<f64> {
        first_root(|j| self.kt(j), 0.0, 3.0, 0.005)
            .ok_or_else(|| PropellerError::NoRoot { what: "the MMG K_T(J) polynomial".into(), j_max: 3.0 })
    }

    fn polynomial(&self) -> Polynomial {
        Polynomial::new(&[self.k0, self.k1, self.k2])
    }
}

/// Inputs of the tanker four-quadrant curves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TankerCurveParams {
    /// Pitch ratio P/D at 0.7R [-] used to interpolate the B4-70 shape (KVLCC2: 0.721).
    pub pd: f64,
    /// MMG thrust polynomial (KVLCC2: 0.2931, −0.2753, −0.1385).
    pub mmg: MmgThrustPolynomial,
    /// Target K_Q at J = 0 [-] that scales CQ* (KVLCC2: B-series value 0.0312, [`bseries_kq0`]).
    pub kq0: f64,
}

/// K_Q at J = 0 of the Wageningen B-series polynomial (Rn = 2·10⁶) for `geometry`: the
/// torque scaling target of [`TankerCurveParams::kq0`].
pub fn bseries_kq0(poly: &BSeriesPoly, geometry: ScrewGeometry) -> Result<f64> {
    poly.kq(0.0, geometry)
}

/// Four-quadrant CT*(beta), CQ*(beta) of the tanker propeller.
#[derive(Debug, Clone, PartialEq)]
pub struct TankerPropellerCurves {
    params: TankerCurveParams,
    curves: CompositeCurves,
}

impl TankerPropellerCurves {
    /// Builds the curves from the Roddy table and the parameters.
    ///
    /// Errors if a parameter is non-finite or non-positive where it must be positive
    /// (k0, kq0), if the MMG polynomial has no zero in [0, 3], if P/D is outside the B4-70
    /// table range, or if the construction fails (see [`CompositeCurves::new`]).
    pub fn new(roddy: &RoddyTable, params: TankerCurveParams, options: CompositeOptions) -> Result<Self> {
        let TankerCurveParams { pd, mmg, kq0 } = params;
        for (field, v) in [("pd", pd), ("mmg.k0", mmg.k0), ("mmg.k1", mmg.k1), ("mmg.k2", mmg.k2), ("kq0", kq0)] {
            if !v.is_finite() {
                return Err(PropellerError::NonFinite { field: field.into() });
            }
        }
        for (field, v) in [("mmg.k0", mmg.k0), ("kq0", kq0)] {
            if v <= 0.0 {
                return Err(PropellerError::Invalid { field: field.into(), reason: format!("must be positive, found {v}") });
            }
        }
        mmg.j0()?;
        let shape = roddy.b4_70_at_pd(pd)?;
        let curves = CompositeCurves::new(
            shape,
            CurveSpec::PolynomialQ1 { k_of_j: mmg.polynomial() },
            CurveSpec::ScaledShape { k_at_j0: kq0 },
            options,
        )?;
        Ok(Self { params, curves })
    }

    /// The parameters the curves were built from.
    pub fn params(&self) -> TankerCurveParams {
        self.params
    }

    /// The composite curves (shape, scales, bridge data).
    pub fn curves(&self) -> &CompositeCurves {
        &self.curves
    }

    /// Thrust shape scale s_T = (k0/1.8991)/CT*_B(0) [-].
    pub fn s_t(&self) -> f64 {
        self.curves.s_t()
    }

    /// Torque shape scale s_Q = (kq0/1.8991)/CQ*_B(0) [-].
    pub fn s_q(&self) -> f64 {
        self.curves.s_q()
    }

    /// J_0 of the MMG polynomial [-].
    pub fn j0(&self) -> f64 {
        self.curves.j0_t().unwrap_or(f64::NAN)
    }

    /// beta_0 \[rad\]: end of the exact MMG part of CT*.
    pub fn beta0(&self) -> f64 {
        self.curves.beta0_t().unwrap_or(f64::NAN)
    }
}

impl FourQuadrantCurves for TankerPropellerCurves {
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
}

#[cfg(test)]
mod tests {
    use super::super::composite::tests::max_difference;
    use super::super::numerics::test_util::{jump_scan, one_sided_slopes};
    use super::super::open_water::{KT_PER_CT_STAR_AT_J0, beta_from_j, kt_per_ct_star, open_water};
    use super::*;
    use std::f64::consts::{FRAC_PI_2, TAU};

    const RODDY: &str = include_str!("../../../assets/propellers/bseries_4q_roddy.toml");
    const POLY: &str = include_str!("../../../assets/propellers/bseries_poly.toml");

    /// KVLCC2 geometry (models.md 3.6 / 8.1).
    const KVLCC2: ScrewGeometry = ScrewGeometry { blades: 4.0, ear: 0.431, pd: 0.721 };
    const MMG: MmgThrustPolynomial = MmgThrustPolynomial { k0: 0.2931, k1: -0.2753, k2: -0.1385 };

    fn kq0() -> f64 {
        bseries_kq0(&BSeriesPoly::from_toml_str(POLY).unwrap(), KVLCC2).unwrap()
    }

    fn tanker() -> TankerPropellerCurves {
        let roddy = RoddyTable::from_toml_str(RODDY).unwrap();
        let params = TankerCurveParams { pd: KVLCC2.pd, mmg: MMG, kq0: kq0() };
        TankerPropellerCurves::new(&roddy, params, CompositeOptions::default()).unwrap()
    }

    #[test]
    fn scaling_targets() {
        let kq0 = kq0();
        // B-series K_Q(0) for Z 4, Ae/A0 0.431, P/D 0.721: 0.03115 (models.md: 0.0312).
        assert!((kq0 - 0.0312).abs() < 1e-4, "{kq0}");
        let t = tanker();
        assert!((t.ct_star(0.0) - 0.2931 / KT_PER_CT_STAR_AT_J0).abs() < 1e-15);
        assert!((t.ct_star(0.0) - 0.2931 / 1.8991).abs() < 1e-5);
        assert!((t.cq_star(0.0) * KT_PER_CT_STAR_AT_J0 - kq0).abs() < 1e-15);
        // J_0 = 0.768 (models.md 3.4).
        assert!((t.j0() - 0.768).abs() < 5e-4, "{}", t.j0());
        assert!(MMG.kt(t.j0()).abs() < 1e-14);
        assert!(t.s_t() > 0.0 && t.s_q() > 0.0);
        assert_eq!(t.params().mmg, MMG);
    }

    #[test]
    fn first_quadrant_is_the_mmg_polynomial() {
        let t = tanker();
        let j0 = t.j0();
        let mut worst: f64 = 0.0;
        for i in 0..=1000 {
            let j = j0 * f64::from(i) / 1000.0;
            let kt = t.ct_star(beta_from_j(j)) * kt_per_ct_star(j);
            worst = worst.max((kt - MMG.kt(j)).abs() / MMG.kt(j).abs().max(0.01 * MMG.k0));
        }
        assert!(worst < 1e-12, "{worst:e}");
        // Through open_water with dimensional inputs (T = K_T rho n^2 D^4).
        let (n, d, rho) = (1.2, 9.86, 1025.0);
        for j in [0.0, 0.3, 0.6] {
            let l = open_water(&t, n, j * n * d, d, rho);
            let kt = l.thrust_n / (rho * n * n * d.powi(4));
            assert!((kt - MMG.kt(j)).abs() < 1e-12 * MMG.k0, "J {j}: {kt}");
            assert!((l.j.unwrap() - j).abs() < 1e-12);
        }
    }

    #[test]
    fn torque_in_quadrant_1_is_the_scaled_shape() {
        // Not a polynomial fit: report how far the scaled B4-70 shape is from the B4-43
        // polynomial K_Q(J) of the same screw (informative bound only).
        let t = tanker();
        let bs = BSeriesPoly::from_toml_str(POLY).unwrap().screw(KVLCC2).unwrap();
        let dev = |j: f64| t.cq_star(beta_from_j(j)) * kt_per_ct_star(j) / bs.kq(j) - 1.0;
        assert!(dev(0.0).abs() < 1e-12);
        // The open B4-70 shape falls off faster with J than the B4-43 polynomial: about
        // -5 % at J = 0.3, -13 % at J = 0.5, -21 % at J = 0.6.
        assert!((dev(0.3) + 0.052).abs() < 0.01, "{}", dev(0.3));
        assert!((dev(0.5) + 0.132).abs() < 0.01, "{}", dev(0.5));
        assert!((0..=60).all(|i| {
            let d = dev(0.01 * f64::from(i));
            (-0.22..0.01).contains(&d)
        }));
    }

    #[test]
    fn continuous_around_the_circle() {
        let t = tanker();
        for f in [&(|b: f64| t.ct_star(b)) as &dyn Fn(f64) -> f64, &|b: f64| t.cq_star(b)] {
            let (ratio, at) = jump_scan(f, 0.01);
            assert!(ratio < 1.05, "jump ratio {ratio} at {at} deg");
            assert!((f(TAU - 1e-10) - f(0.0)).abs() < 1e-8);
        }
        for b in [t.beta0(), t.curves().beta_bridge()] {
            let (sl, sr) = one_sided_slopes(|x| t.ct_star(x), b, 1e-4);
            assert!((sl - sr).abs() < 1e-5 + 1e-4 * sl.abs(), "{sl} vs {sr}");
            assert!((t.ct_star(b - 1e-12) - t.ct_star(b + 1e-12)).abs() < 1e-10);
        }
    }

    #[test]
    fn signs_after_a_propulsion_failure() {
        let t = tanker();
        // Locked shaft (n = 0) with the ship going ahead: beta = 90 deg and T < 0 (drag),
        // models.md 3.6; the flow drives the screw ahead (Q < 0).
        let l = open_water(&t, 0.0, 3.0, 9.86, 1025.0);
        assert!((l.beta_4q_rad - FRAC_PI_2).abs() < 1e-15);
        assert!(l.thrust_n < 0.0 && l.torque_nm < 0.0, "{l:?}");
        // Windmilling settles where CQ* = 0: a zero exists in quadrant 1 beyond J_0.
        let z = first_root(|b| t.cq_star(b), t.beta0(), FRAC_PI_2, 1e-3).unwrap();
        assert!(z > t.beta0() && z < 45f64.to_radians(), "{}", z.to_degrees());
        // Astern (n < 0) at zero speed: astern thrust; ahead at zero speed: ahead thrust.
        assert!(open_water(&t, -1.0, 0.0, 9.86, 1025.0).thrust_n < 0.0);
        assert!(open_water(&t, 1.0, 0.0, 9.86, 1025.0).thrust_n > 0.0);
        assert_eq!(open_water(&t, 0.0, 0.0, 9.86, 1025.0).thrust_n, 0.0);
    }

    #[test]
    fn tabulated_shape_matches_the_direct_composite() {
        let roddy = RoddyTable::from_toml_str(RODDY).unwrap();
        let params = tanker().params();
        let opts = CompositeOptions { shape_table_intervals: 0, ..CompositeOptions::default() };
        let direct = TankerPropellerCurves::new(&roddy, params, opts).unwrap();
        let (e, peak) = max_difference(&tanker(), &direct);
        assert!(e[0] < 1e-6 * peak[0] && e[1] < 1e-6 * peak[1], "{e:?} {peak:?}");
    }

    #[test]
    fn invalid_parameters_are_errors() {
        let roddy = RoddyTable::from_toml_str(RODDY).unwrap();
        let ok = TankerCurveParams { pd: 0.721, mmg: MMG, kq0: 0.0312 };
        let cases = [
            (TankerCurveParams { pd: 0.3, ..ok }, "P/D"),
            (TankerCurveParams { kq0: -0.01, ..ok }, "kq0"),
            (TankerCurveParams { kq0: f64::NAN, ..ok }, "kq0"),
            (TankerCurveParams { mmg: MmgThrustPolynomial { k0: 0.0, ..MMG }, ..ok }, "mmg.k0"),
            (TankerCurveParams { mmg: MmgThrustPolynomial { k1: 0.1, k2: 0.0, ..MMG }, ..ok }, "MMG"),
        ];
        for (p, field) in cases {
            let e = TankerPropellerCurves::new(&roddy, p, CompositeOptions::default()).unwrap_err();
            assert!(e.to_string().contains(field), "{field}: {e}");
        }
        assert!(TankerPropellerCurves::new(&roddy, ok, CompositeOptions::default()).is_ok());
    }
}
