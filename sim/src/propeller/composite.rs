//! Composite four-quadrant curves: an exact first-quadrant polynomial, a cubic-Hermite bridge
//! and a scaled Fourier shape elsewhere (models.md §5.5 steps 1–4 and 7, §3.6, with
//! correction §0.1.1: the composite is evaluated directly, never refitted).
//!
//! For each coefficient X (CT* or CQ*) with a first-quadrant polynomial K_X(J):
//!
//! ```text
//! X_K(beta) = K_X(J) / ((π/8)(J² + (0.7π)²)),  J = 0.7π·tan(beta)
//! beta_0    = atan(J_0/(0.7π)),  J_0 = first zero of K_X(J) (J ≥ 0)
//! s         = X_K(0) / X_B(0)                                 (X_B: Fourier shape)
//!
//!            ⎧ X_K(beta)                       0 ≤ beta ≤ beta_0
//! X(beta) =  ⎨ H(beta)                         beta_0 < beta < beta_b      (beta_b = 45° default)
//!            ⎩ g(beta) · s · X_B(beta)         beta_b ≤ beta < 2π
//! ```
//!
//! `H` is the cubic Hermite with the value and slope of X_K at beta_0 and of s·X_B at beta_b;
//! both slopes are central differences (step 1e-6 rad). Without a first-quadrant polynomial
//! (e.g. the tanker's CQ*), X = g·s·X_B everywhere, with s set by a target K_X(J = 0).
//!
//! `g(beta)` carries the sensitivity scale factors of quadrants 2–4 ([`QuadrantScales`],
//! default 1). It is 1 in quadrant 1 and equal to the quadrant's factor inside quadrants 2–4;
//! between neighbouring quadrants it changes with a cubic smoothstep over a window of
//! `2·w` (`w` = [`CompositeOptions::transition_half_width_rad`]), centred on the Q2/Q3 and Q3/Q4
//! boundaries and lying wholly inside Q2 or Q4 next to quadrant 1, so quadrant 1 stays
//! untouched and the curves stay C¹.
//!
//! Evaluation: the quadrant-1 polynomial and the bridge are evaluated directly; the Fourier
//! shape X_B is read from a [`FourierTable`] (cubic Hermite on a 0.25° grid of the exact values
//! and slopes, error < 5e-8 of the peak; [`CompositeOptions::shape_table_intervals`] = 0
//! selects the exact Clenshaw sum instead). The tests check that the tabulated composite
//! matches the direct one to better than 1e-6 of the peak value.
//!
//! Properties: continuous everywhere, C¹ across both bridge ends; continuous at 0 = 2π (the
//! scale s makes s·X_B(2π) = X_K(0)), but with a slope jump there, because the polynomial and
//! the Fourier shape have different slopes at J = 0 (the reason a truncated refit rings,
//! correction §0.1.1).

use super::error::{PropellerError, Result};
use super::fourier::{DEFAULT_TABLE_INTERVALS, FourierSet, FourierTable};
use super::numerics::{HermiteSegment, Polynomial, central_difference, first_root, smoothstep};
use super::open_water::{FourQuadrantCurves, KT_PER_CT_STAR_AT_J0, beta_from_j, j_from_beta, kt_per_ct_star, wrap_beta};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Step \[rad\] of the central differences that give the bridge-end slopes.
pub const SLOPE_STEP_RAD: f64 = 1e-6;

/// Upper end [-] of the J range scanned for the zero of a first-quadrant polynomial.
pub const J_SCAN_MAX: f64 = 3.0;

/// Sensitivity scale factors [-] of quadrants 2, 3 and 4 (1.0 = the scaled shape unchanged).
///
/// They express the open uncertainty of the construction: a ducted screw (propeller + nozzle)
/// behaves differently from the open B-series screw in astern running (Q2, Q3) and with
/// inflow from behind (Q4, the escort case), and the ratio is not known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadrantScales {
    /// Factor on quadrant 2 (n < 0, V_a ≥ 0).
    pub q2: f64,
    /// Factor on quadrant 3 (n < 0, V_a < 0).
    pub q3: f64,
    /// Factor on quadrant 4 (n ≥ 0, V_a < 0).
    pub q4: f64,
}

impl Default for QuadrantScales {
    fn default() -> Self {
        Self { q2: 1.0, q3: 1.0, q4: 1.0 }
    }
}

/// Options of the composite construction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompositeOptions {
    /// End of the Hermite bridge beta_b \[rad\]; default 45°. Must lie in (beta_0, 90°].
    pub beta_bridge_rad: f64,
    /// Quadrant 2–4 sensitivity factors on CT*.
    pub thrust_scales: QuadrantScales,
    /// Quadrant 2–4 sensitivity factors on CQ*.
    pub torque_scales: QuadrantScales,
    /// Half width w \[rad\] of the smoothstep between quadrant factors; default 5°, at most 20°.
    pub transition_half_width_rad: f64,
    /// Intervals of the [`FourierTable`] that evaluates the Fourier shape (default 1440,
    /// i.e. 0.25°; error below 5e-8 of the peak). `0` evaluates the series directly
    /// (Clenshaw), which is exact but several times slower.
    pub shape_table_intervals: usize,
}

impl Default for CompositeOptions {
    fn default() -> Self {
        Self {
            beta_bridge_rad: 45f64.to_radians(),
            thrust_scales: QuadrantScales::default(),
            torque_scales: QuadrantScales::default(),
            transition_half_width_rad: 5f64.to_radians(),
            shape_table_intervals: DEFAULT_TABLE_INTERVALS,
        }
    }
}

/// How one coefficient (CT* or CQ*) of a composite is built.
#[derive(Debug, Clone, PartialEq)]
pub enum CurveSpec {
    /// First quadrant from the polynomial K_X(J) up to its first zero beta_0, then the
    /// bridge, then the scaled shape with `s = X_K(0)/X_B(0)`.
    PolynomialQ1 {
        /// K_T(J) (for CT*) or K_Q(J) (for CQ*) as a polynomial in J.
        k_of_j: Polynomial,
    },
    /// Scaled shape everywhere, with s such that K_X(J = 0) = `k_at_j0`.
    ScaledShape {
        /// Target K_T(0) or K_Q(0) [-].
        k_at_j0: f64,
    },
}

/// First-quadrant part of one curve.
#[derive(Debug, Clone, PartialEq)]
struct Q1Part {
    k_of_j: Polynomial,
    j0: f64,
    beta0: f64,
    bridge: HermiteSegment,
}

impl Q1Part {
    /// `X = K(J)/((π/8)(J² + (0.7π)²))` at the advance ratio J of the pitch angle.
    #[inline]
    fn x_k_at_j(&self, j: f64) -> f64 {
        self.k_of_j.value(j) / kt_per_ct_star(j)
    }
}

/// The piecewise quadrant factor g(beta).
#[derive(Debug, Clone, Copy, PartialEq)]
struct QuadrantFactor {
    scales: QuadrantScales,
    w: f64,
    identity: bool,
}

impl QuadrantFactor {
    fn new(scales: QuadrantScales, w: f64) -> Self {
        Self { scales, w, identity: scales == QuadrantScales::default() }
    }

    #[inline]
    fn value(&self, beta: f64) -> f64 {
        if self.identity || beta <= FRAC_PI_2 {
            return 1.0;
        }
        let QuadrantScales { q2, q3, q4 } = self.scales;
        let w = self.w;
        let ramp = |a: f64, b: f64, lo: f64, hi: f64| a + (b - a) * smoothstep((beta - lo) / (hi - lo));
        if beta < FRAC_PI_2 + 2.0 * w {
            ramp(1.0, q2, FRAC_PI_2, FRAC_PI_2 + 2.0 * w)
        } else if beta < PI - w {
            q2
        } else if beta < PI + w {
            ramp(q2, q3, PI - w, PI + w)
        } else if beta < 1.5 * PI - w {
            q3
        } else if beta < 1.5 * PI + w {
            ramp(q3, q4, 1.5 * PI - w, 1.5 * PI + w)
        } else if beta < TAU - 2.0 * w {
            q4
        } else {
            ramp(q4, 1.0, TAU - 2.0 * w, TAU)
        }
    }
}

/// One composite coefficient curve.
#[derive(Debug, Clone, PartialEq)]
struct Curve {
    q1: Option<Q1Part>,
    scale: f64,
    factor: QuadrantFactor,
}

impl Curve {
    /// Value given the advance ratio `j` of `beta` (only used in the polynomial region) and the
    /// unscaled shape value `x_b` at `beta` (only used in the shape region).
    #[inline]
    fn value(&self, beta: f64, j: impl FnOnce() -> f64, x_b: impl FnOnce() -> f64) -> f64 {
        if let Some(q1) = &self.q1 {
            if beta <= q1.beta0 {
                return q1.x_k_at_j(j());
            }
            if beta < q1.bridge.x1 {
                return q1.bridge.value(beta);
            }
        }
        self.factor.value(beta) * self.scale * x_b()
    }

    /// Whether `beta` needs the Fourier shape.
    #[inline]
    fn needs_shape(&self, beta: f64) -> bool {
        self.q1.as_ref().is_none_or(|q| beta >= q.bridge.x1)
    }
}

/// CT* and CQ* built from a Fourier shape by the composite rule of the module docs.
///
/// The shape is evaluated through a [`FourierTable`] unless
/// [`CompositeOptions::shape_table_intervals`] is 0; the bridges are built from the same
/// evaluator, so the evaluated curve is continuous to rounding either way.
#[derive(Debug, Clone, PartialEq)]
pub struct CompositeCurves {
    shape: FourierSet,
    table: Option<FourierTable>,
    ct: Curve,
    cq: Curve,
    beta_bridge: f64,
}

/// `X(beta) = K(J)/((π/8)(J² + (0.7π)²))` with `J = 0.7π·tan(beta)`.
#[inline]
fn x_from_k(k_of_j: &Polynomial, beta: f64) -> f64 {
    let j = j_from_beta(beta);
    k_of_j.value(j) / kt_per_ct_star(j)
}

impl CompositeCurves {
    /// Builds the composite from the unscaled Fourier `shape` (CT*/CQ* units) and one spec
    /// per coefficient.
    ///
    /// Errors if an option is out of range, a polynomial has no zero in [0, 3] or it lies
    /// beyond the bridge end, the shape is zero at beta = 0, or a scale factor comes out
    /// non-positive or non-finite.
    pub fn new(shape: FourierSet, thrust: CurveSpec, torque: CurveSpec, options: CompositeOptions) -> Result<Self> {
        let beta_b = options.beta_bridge_rad;
        if !(beta_b > 0.0 && beta_b <= FRAC_PI_2) {
            return Err(PropellerError::OutOfRange { field: "beta_bridge_rad".into(), value: beta_b, min: 0.0, max: FRAC_PI_2 });
        }
        let w = options.transition_half_width_rad;
        let w_max = 20f64.to_radians();
        if !(w > 0.0 && w <= w_max) {
            return Err(PropellerError::OutOfRange { field: "transition_half_width_rad".into(), value: w, min: 0.0, max: w_max });
        }
        for (name, s) in [("thrust_scales", options.thrust_scales), ("torque_scales", options.torque_scales)] {
            for (q, v) in [("q2", s.q2), ("q3", s.q3), ("q4", s.q4)] {
                if !v.is_finite() {
                    return Err(PropellerError::NonFinite { field: format!("{name}.{q}") });
                }
            }
        }
        let table = match options.shape_table_intervals {
            0 => None,
            n => Some(FourierTable::new(&shape, n)?),
        };
        let eval = |b: f64| shape_ct_cq(&shape, table.as_ref(), b);
        let ct = build_curve(shape.name(), thrust, beta_b, QuadrantFactor::new(options.thrust_scales, w), "CT*", |b| eval(b).0)?;
        let cq = build_curve(shape.name(), torque, beta_b, QuadrantFactor::new(options.torque_scales, w), "CQ*", |b| eval(b).1)?;
        Ok(Self { shape, table, ct, cq, beta_bridge: beta_b })
    }

    /// The unscaled Fourier shape.
    pub fn shape(&self) -> &FourierSet {
        &self.shape
    }

    /// Whether the shape is evaluated through a table (see [`CompositeOptions`]).
    pub fn is_tabulated(&self) -> bool {
        self.table.is_some()
    }

    #[inline]
    fn shape_at(&self, beta: f64) -> (f64, f64) {
        shape_ct_cq(&self.shape, self.table.as_ref(), beta)
    }

    /// Scale s_T of the CT* shape [-].
    pub fn s_t(&self) -> f64 {
        self.ct.scale
    }

    /// Scale s_Q of the CQ* shape [-].
    pub fn s_q(&self) -> f64 {
        self.cq.scale
    }

    /// End of the bridge beta_b \[rad\].
    pub fn beta_bridge(&self) -> f64 {
        self.beta_bridge
    }

    /// J_0 of the CT* polynomial (K_T = 0), if CT* has one.
    pub fn j0_t(&self) -> Option<f64> {
        self.ct.q1.as_ref().map(|q| q.j0)
    }

    /// J of the CQ* polynomial's zero (K_Q = 0), if CQ* has one.
    pub fn j0_q(&self) -> Option<f64> {
        self.cq.q1.as_ref().map(|q| q.j0)
    }

    /// beta_0 \[rad\] of CT* (end of the exact polynomial part), if CT* has one.
    pub fn beta0_t(&self) -> Option<f64> {
        self.ct.q1.as_ref().map(|q| q.beta0)
    }

    /// beta_0 \[rad\] of CQ*, if CQ* has one.
    pub fn beta0_q(&self) -> Option<f64> {
        self.cq.q1.as_ref().map(|q| q.beta0)
    }
}

impl CompositeCurves {
    /// `(CT*, CQ*)` at `beta_4q`, with the first quadrant's advance ratio `j` when the caller has
    /// it (else J = 0.7π tan β, computed once for both curves).
    #[inline]
    fn coefficients_at(&self, beta_4q: f64, j: Option<f64>) -> (f64, f64) {
        let b = wrap_beta(beta_4q);
        let j_cell = std::cell::OnceCell::new();
        let j_of = || *j_cell.get_or_init(|| j.unwrap_or_else(|| j_from_beta(b)));
        if self.ct.needs_shape(b) || self.cq.needs_shape(b) {
            let (xt, xq) = self.shape_at(b);
            (self.ct.value(b, j_of, || xt), self.cq.value(b, j_of, || xq))
        } else {
            (self.ct.value(b, j_of, || 0.0), self.cq.value(b, j_of, || 0.0))
        }
    }
}

impl FourQuadrantCurves for CompositeCurves {
    fn ct_star(&self, beta_4q: f64) -> f64 {
        let b = wrap_beta(beta_4q);
        self.ct.value(b, || j_from_beta(b), || self.shape_at(b).0)
    }

    fn cq_star(&self, beta_4q: f64) -> f64 {
        let b = wrap_beta(beta_4q);
        self.cq.value(b, || j_from_beta(b), || self.shape_at(b).1)
    }

    #[inline]
    fn coefficients(&self, beta_4q: f64) -> (f64, f64) {
        self.coefficients_at(beta_4q, None)
    }

    #[inline]
    fn coefficients_with_j(&self, beta_4q: f64, j: f64) -> (f64, f64) {
        self.coefficients_at(beta_4q, Some(j))
    }
}

#[inline]
fn shape_ct_cq(shape: &FourierSet, table: Option<&FourierTable>, beta: f64) -> (f64, f64) {
    match table {
        Some(t) => t.ct_cq(beta),
        None => shape.ct_cq(beta),
    }
}

fn build_curve(
    shape_name: &str,
    spec: CurveSpec,
    beta_b: f64,
    factor: QuadrantFactor,
    name: &str,
    x_b: impl Fn(f64) -> f64,
) -> Result<Curve> {
    let xb0 = x_b(0.0);
    if xb0.is_nan() || xb0.abs() <= 1e-9 {
        return Err(PropellerError::Invalid {
            field: format!("{name} shape ({shape_name})"),
            reason: format!("value at beta = 0 is {xb0}, cannot scale it"),
        });
    }
    let (k0, poly) = match spec {
        CurveSpec::PolynomialQ1 { k_of_j } => (k_of_j.value(0.0), Some(k_of_j)),
        CurveSpec::ScaledShape { k_at_j0 } => (k_at_j0, None),
    };
    let scale = k0 / KT_PER_CT_STAR_AT_J0 / xb0;
    if !(scale.is_finite() && scale > 0.0) {
        return Err(PropellerError::Invalid {
            field: format!("{name} scale factor"),
            reason: format!("K(0) = {k0} and shape value {xb0} at beta = 0 give s = {scale}; need s > 0"),
        });
    }
    let q1 = match poly {
        None => None,
        Some(k_of_j) => {
            let j0 = first_root(|j| k_of_j.value(j), 0.0, J_SCAN_MAX, 0.005)
                .ok_or_else(|| PropellerError::NoRoot { what: format!("the {name} first-quadrant polynomial"), j_max: J_SCAN_MAX })?;
            let beta0 = beta_from_j(j0);
            if beta0 >= beta_b - 1f64.to_radians() {
                return Err(PropellerError::Invalid {
                    field: "beta_bridge_rad".into(),
                    reason: format!(
                        "bridge end {:.2} deg must exceed beta_0 = {:.2} deg of {name} by 1 deg",
                        beta_b.to_degrees(),
                        beta0.to_degrees()
                    ),
                });
            }
            let h = SLOPE_STEP_RAD;
            let y0 = x_from_k(&k_of_j, beta0);
            let m0 = central_difference(|b| x_from_k(&k_of_j, b), beta0, h);
            let y1 = scale * x_b(beta_b);
            let m1 = scale * central_difference(&x_b, beta_b, h);
            let bridge = HermiteSegment::new(beta0, beta_b, y0, m0, y1, m1).ok_or_else(|| PropellerError::Invalid {
                field: format!("{name} bridge"),
                reason: "non-finite end values or slopes".into(),
            })?;
            Some(Q1Part { k_of_j, j0, beta0, bridge })
        }
    };
    Ok(Curve { q1, scale, factor })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::super::fourier::RoddyTable;
    use super::super::numerics::test_util::{jump_scan, one_sided_slopes};
    use super::*;

    const RODDY: &str = include_str!("../../../assets/propellers/bseries_4q_roddy.toml");

    fn shape() -> FourierSet {
        RoddyTable::from_toml_str(RODDY).unwrap().get("B4_70_1").cloned().unwrap()
    }

    /// Largest |fast - direct| of CT* and CQ* on a 0.001-deg scan, and the peak |values|.
    pub(crate) fn max_difference(fast: &dyn FourQuadrantCurves, direct: &dyn FourQuadrantCurves) -> ([f64; 2], [f64; 2]) {
        let (mut e, mut peak) = ([0.0f64; 2], [0.0f64; 2]);
        for i in 0..360_000 {
            let b = TAU * f64::from(i) / 360_000.0;
            let (ft, fq) = fast.coefficients(b);
            let (dt, dq) = direct.coefficients(b);
            e[0] = e[0].max((ft - dt).abs());
            e[1] = e[1].max((fq - dq).abs());
            peak[0] = peak[0].max(dt.abs());
            peak[1] = peak[1].max(dq.abs());
        }
        (e, peak)
    }

    /// A simple K_T-like quadratic with J_0 = 0.8: K = 0.5 (1 - (J/0.8)^2).
    fn quad() -> Polynomial {
        Polynomial::new(&[0.5, 0.0, -0.5 / 0.64])
    }

    #[test]
    fn pieces_join_with_value_and_slope() {
        let c = CompositeCurves::new(
            shape(),
            CurveSpec::PolynomialQ1 { k_of_j: quad() },
            CurveSpec::ScaledShape { k_at_j0: 0.05 },
            CompositeOptions::default(),
        )
        .unwrap();
        let b0 = c.beta0_t().unwrap();
        assert!((c.j0_t().unwrap() - 0.8).abs() < 1e-12);
        assert!(c.j0_q().is_none() && c.beta0_q().is_none());
        let bb = c.beta_bridge();
        for b in [b0, bb] {
            let (l, r) = (c.ct_star(b - 1e-12), c.ct_star(b + 1e-12));
            assert!((l - r).abs() < 1e-10, "value jump at {b}: {l} {r}");
            let (sl, sr) = one_sided_slopes(|x| c.ct_star(x), b, 1e-4);
            assert!((sl - sr).abs() < 1e-5 + 1e-4 * sl.abs(), "slope jump at {b}: {sl} {sr}");
        }
        // Exact polynomial in Q1.
        for j in [0.0, 0.2, 0.5, 0.79] {
            let b = beta_from_j(j);
            let kt = c.ct_star(b) * kt_per_ct_star(j);
            assert!((kt - quad().value(j)).abs() < 1e-14);
        }
        // CQ*: scaled shape with K_Q(0) = 0.05.
        assert!((c.cq_star(0.0) * KT_PER_CT_STAR_AT_J0 - 0.05).abs() < 1e-14);
        assert!((c.s_q() - 0.05 / KT_PER_CT_STAR_AT_J0 / shape().cq(0.0)).abs() < 1e-14);
        // Continuity at 0 = 2π.
        assert!((c.ct_star(TAU - 1e-9) - c.ct_star(0.0)).abs() < 1e-7);
        // coefficients() equals the single evaluations.
        for i in 0..720 {
            let b = TAU * f64::from(i) / 720.0;
            let (t, q) = c.coefficients(b);
            assert_eq!(t, c.ct_star(b));
            assert_eq!(q, c.cq_star(b));
        }
    }

    #[test]
    fn quadrant_factors_scale_the_middle_of_each_quadrant_only() {
        let base = CompositeCurves::new(
            shape(),
            CurveSpec::ScaledShape { k_at_j0: 0.45 },
            CurveSpec::ScaledShape { k_at_j0: 0.06 },
            CompositeOptions::default(),
        )
        .unwrap();
        let opts = CompositeOptions {
            thrust_scales: QuadrantScales { q2: 0.5, q3: 2.0, q4: 1.5 },
            torque_scales: QuadrantScales { q2: 0.8, q3: 1.0, q4: 1.2 },
            ..CompositeOptions::default()
        };
        let scaled =
            CompositeCurves::new(shape(), CurveSpec::ScaledShape { k_at_j0: 0.45 }, CurveSpec::ScaledShape { k_at_j0: 0.06 }, opts)
                .unwrap();
        let r = |deg: f64| {
            let b = f64::to_radians(deg);
            (scaled.ct_star(b) / base.ct_star(b), scaled.cq_star(b) / base.cq_star(b))
        };
        for deg in [0.0, 30.0, 60.0, 90.0] {
            assert_eq!(r(deg), (1.0, 1.0), "{deg}");
        }
        assert!((r(135.0).0 - 0.5).abs() < 1e-12 && (r(135.0).1 - 0.8).abs() < 1e-12);
        assert!((r(225.0).0 - 2.0).abs() < 1e-12);
        assert!((r(315.0).0 - 1.5).abs() < 1e-12 && (r(315.0).1 - 1.2).abs() < 1e-12);
        // Midway between Q2 and Q3 factors at 180 deg.
        assert!((r(180.0).0 - 1.25).abs() < 1e-12);
        // Back to 1 at 360.
        assert!((r(359.999_999).0 - 1.0).abs() < 1e-9);
        // Smooth: no step larger than its neighbours in a 0.01-deg scan.
        for f in [&(|b: f64| scaled.ct_star(b)) as &dyn Fn(f64) -> f64, &|b: f64| scaled.cq_star(b)] {
            let (ratio, at) = jump_scan(f, 0.01);
            assert!(ratio < 1.05, "jump ratio {ratio} at {at} deg");
        }
    }

    #[test]
    fn tabulated_composite_matches_the_direct_one() {
        let build = |intervals: usize| {
            CompositeCurves::new(
                shape(),
                CurveSpec::PolynomialQ1 { k_of_j: quad() },
                CurveSpec::ScaledShape { k_at_j0: 0.05 },
                CompositeOptions { shape_table_intervals: intervals, ..CompositeOptions::default() },
            )
            .unwrap()
        };
        let (fast, direct) = (build(DEFAULT_TABLE_INTERVALS), build(0));
        assert!(fast.is_tabulated() && !direct.is_tabulated());
        let (e, peak) = max_difference(&fast, &direct);
        assert!(e[0] < 1e-6 * peak[0] && e[1] < 1e-6 * peak[1], "{e:?} {peak:?}");
    }

    #[test]
    fn invalid_constructions_are_errors() {
        let no_root = Polynomial::new(&[0.5, 0.0, 0.1]);
        let e = CompositeCurves::new(
            shape(),
            CurveSpec::PolynomialQ1 { k_of_j: no_root },
            CurveSpec::ScaledShape { k_at_j0: 0.05 },
            CompositeOptions::default(),
        )
        .unwrap_err();
        assert!(matches!(e, PropellerError::NoRoot { .. }), "{e}");
        let e = CompositeCurves::new(
            shape(),
            CurveSpec::ScaledShape { k_at_j0: -0.4 },
            CurveSpec::ScaledShape { k_at_j0: 0.05 },
            CompositeOptions::default(),
        )
        .unwrap_err();
        assert!(e.to_string().contains("CT* scale"), "{e}");
        // Bridge end before beta_0 (J_0 = 0.8 -> 20 deg).
        let opts = CompositeOptions { beta_bridge_rad: 15f64.to_radians(), ..CompositeOptions::default() };
        let e = CompositeCurves::new(shape(), CurveSpec::PolynomialQ1 { k_of_j: quad() }, CurveSpec::ScaledShape { k_at_j0: 0.05 }, opts)
            .unwrap_err();
        assert!(e.to_string().contains("beta_bridge_rad"), "{e}");
        for opts in [
            CompositeOptions { beta_bridge_rad: 2.0, ..CompositeOptions::default() },
            CompositeOptions { transition_half_width_rad: 0.0, ..CompositeOptions::default() },
            CompositeOptions { thrust_scales: QuadrantScales { q2: f64::NAN, ..QuadrantScales::default() }, ..CompositeOptions::default() },
        ] {
            assert!(
                CompositeCurves::new(shape(), CurveSpec::ScaledShape { k_at_j0: 0.4 }, CurveSpec::ScaledShape { k_at_j0: 0.05 }, opts)
                    .is_err()
            );
        }
    }
}
