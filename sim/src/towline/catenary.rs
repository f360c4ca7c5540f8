//! Quasi-static elastic catenary of a fully suspended towline (models.md 6.2-6.6).
//!
//! End A (arc length s = 0) is the origin at the ship's towing point, end B (s = L) is the tug's towing
//! point. The line lies in the vertical plane through A and B; `span` l >= 0 is the horizontal distance
//! A -> B and `height` h = z_B - z_A is positive **up**. The line has zero bending stiffness, uniform
//! weight per unit length W (N/m; W > 0 sinks, W < 0 is buoyant, W = 0 is allowed), is linear elastic
//! with axial stiffness EA (N) and never carries compression. L is the unstretched length.
//!
//! # Equations (models.md 6.2, paper eq. 2 in clean form; MAP++ and MoorPy "no seabed contact" branch)
//!
//! The unknowns are the horizontal tension H = T_H > 0 (constant along the line) and the vertical
//! tension component V = T_V at B (positive when the line rises into B, i.e. pulls B down).
//! V_A = V - W*L is the vertical component at A, which is also the vertical force on A, positive up.
//!
//! ```text
//! F1(H,V) = H*L/EA + (H/W)*[ asinh(V/H) - asinh(V_A/H) ]                       - l = 0
//! F2(H,V) = (V*L - W*L^2/2)/EA + (H/W)*[ sqrt(1 + (V/H)^2) - sqrt(1 + (V_A/H)^2) ] - h = 0
//! T(s)    = sqrt(H^2 + (V_A + W*s)^2),   T_A = T(0),   T_B = T(L)
//! ```
//!
//! The Jacobian (models.md 6.3) is symmetric positive definite with eigenvalues >= L/EA for any sign
//! of W; with a = V/H, b = V_A/H, S_a = sqrt(1+a^2), S_b = sqrt(1+b^2):
//!
//! ```text
//! dF1/dH = L/EA + [ asinh(a) - asinh(b) - (a/S_a - b/S_b) ] / W
//! dF1/dV = dF2/dH = ( 1/S_a - 1/S_b ) / W
//! dF2/dV = L/EA + ( a/S_a - b/S_b ) / W
//! ```
//!
//! (l, h) is the gradient of the complementary energy C(H,V) = INT_0^L [T + T^2/(2 EA)] ds, so the
//! solution is the unique minimiser of the convex merit function Phi(H,V) = C - l*H - h*V with
//! grad Phi = (F1, F2).
//!
//! # Evaluation without cancellation (models.md 6.4 item 5)
//!
//! With delta = W*L/H and p(u) = u + sqrt(1+u^2) = exp(asinh u) (evaluated as 1/(sqrt(1+u^2) - u) for
//! u < 0), the differences are evaluated in forms that never subtract nearly equal numbers:
//!
//! ```text
//! (H/W)*(S_a - S_b)            = L*(a + b)/(S_a + S_b)
//! asinh(a) - asinh(b)          = ln_1p(y),   y = p_a/p_b - 1 = delta*(p_a + p_b) / ((S_a + S_b)*p_b)    (W > 0)
//!                              = -ln_1p(y'), y' = p_b/p_a - 1 = -delta*(p_a + p_b) / ((S_a + S_b)*p_a)  (W < 0)
//! a/S_a - b/S_b                = sinh(asinh a - asinh b)/(S_a*S_b)
//!                              = delta*(p_a + p_b)^2 / (2*(S_a + S_b)*p_a*p_b*S_a*S_b)
//! 1/S_a - 1/S_b                = -delta*(a + b) / (S_a*S_b*(S_a + S_b))
//! ```
//!
//! y, y' >= 0, so ln_1p needs no second form; it is ln(1 + y) plus the rounding error of 1 + y
//! (Kahan's correction, with 1/(1+y) replaced by 2 - (1+y), exact to the last bit that matters).
//! With p_a = n_a/d_a, p_b = n_b/d_b (one of each pair is 1) an evaluation costs two sqrt, one ln
//! and three independent divisions.
//!
//! For |delta| < 1e-4 (W = 0 and very taut near-neutral lines) the series branch of
//! models.md 6.4 item 5 is used, with m = (a+b)/2 and S_m = sqrt(1+m^2). The residuals and the
//! Jacobian are the mean values over the line of the integrands 1/S(u), u/S(u), u^2/S^3, u/S^3,
//! 1/S^3 (u = V(s)/H runs linearly from b to a), expanded as `mean(g) = g(m) + (delta^2/24) g''(m) + O(delta^4)`:
//!
//! ```text
//! F1 + l = H L/EA + L [ 1/S_m + (delta^2/24)(2m^2 - 1)/S_m^5 ]
//! F2 + h = (V L - W L^2/2)/EA + L [ m/S_m - (delta^2/8) m/S_m^5 ]
//! dF1/dH = L/EA + (L/H)[ m^2/S_m^3 + (delta^2/24)(2 - 11 m^2 + 2 m^4)/S_m^7 ]
//! dF1/dV = -(L/H)[ m/S_m^3 + (delta^2/24)(6 m^3 - 9 m)/S_m^7 ]
//! dF2/dV = L/EA + (L/H)[ 1/S_m^3 + (delta^2/24)(12 m^2 - 3)/S_m^7 ]
//! INT T ds = H L [ S_m + (delta^2/24)/S_m^3 ]
//! ```
//!
//! The first-order terms are those of models.md 6.4 item 5; the delta^2 terms of the Jacobian keep
//! Newton quadratic on very taut, nearly weightless lines. The truncation error is O(delta^4), about
//! 1e-19 (relative) at the switch: below the round-off of F even after the stiffness K_B of a stiff,
//! nearly taut line multiplies it into the tensions (models.md gives the switch at 1e-3, where
//! the 1e-12 truncation, times K_B up to EA/L, reached 2e-8 of the tension).
//!
//! # Solver (models.md 6.4)
//!
//! * Seed: the previous (H, V) when given (warm start; [`CatenarySolution::predict_warm_start`]
//!   adds the first-order change J^-1 [(dl, dh) - dF/dL dL] from the inverse Jacobian K_B = J^-1 kept
//!   with the previous solution: multiplications only). Otherwise (cold) a seed closer than the Peyrot & Goulois (1979, Computers & Structures
//!   10:805-813) guess of models.md 6.4, from the same two limits:
//!   * slack (L > chord): the inextensible catenary through the ends, sinh(lambda)/lambda = q =
//!     sqrt(L^2 - h^2)/l with lambda = |W| l/(2 H). lambda = sqrt(t (6 + 1.2 t)), t = ln q (the
//!     series 6u - 1.8u^2 of lambda^2 at small u = q - 1, and within 0.2 % up to q = 300; refining
//!     it by a Newton step on sinh(lambda) - q lambda saved 0.2 % of an iteration per solve and cost
//!     more time than that, measured on the random set). Near taut (u < 0.1) H0 is
//!     capped by the tension that takes up the slack by sag alone, T_c l/chord, T_c^3 = EA (W_perp L)^2/24,
//!     W_perp = |W| l/chord. V0 = (|W|/2) h coth(lambda) + W L/2 (exact for the inextensible line;
//!     Peyrot-Goulois's V0 with this lambda);
//!   * taut (L <= chord): the straight bar T0 = EA (chord/L - 1) with its sag correction,
//!     T = T0 + T_c^3/(T0^2 + T_c^2) (T -> T_c at chord = L, T0 + T_c^3/T0^2 far from it), along the
//!     chord plus the weight split between the ends;
//!   * H0 >= 1e-6 |W| L.
//! * Newton steps J d = -F by Cramer's rule (det J > 0; one division yields 1/det, 1/H_new and
//!   V_new/H_new). The step is scaled so that H_new >= 0.1 H and halved (down to s = 1e-8) until
//!   max|F| decreases or Armijo holds on Phi: Phi(x + s d) <= Phi(x) + 1e-4 s F.d.
//! * Converged when both
//!   * the tensions: with T_p = H + max(|V|, |V_A|) (>= the peak tension) and |d| the size
//!     max(|dH|, |dV|) of the Newton step from the current iterate x, |d| <= 1e-12 T_p; or the
//!     Kantorovich estimate of the error left after the step, k_t |d|^2 <= 1e-12 T_p, with the
//!     curvature from the Jacobians at x and at the previous iterate x_prev,
//!     k_t = ||J^-1 (J - J_prev)||_inf / (2 |x - x_prev|); or, once |d| no longer halves (the
//!     round-off floor), |d| <= 1e-10 T_p; and
//!   * the position residual max(|F1|, |F2|) < 1e-9 max(L, 1 m) (models.md 6.4) at x, or after the
//!     step by the same estimate, k_f |d|^2 with k_f = ||J - J_prev||_inf / (2 |x - x_prev|).
//!
//!   The position residual alone does not bound the tensions of stiff, nearly taut lines (their
//!   stiffness K_B = J^-1 reaches EA/L); the step does. The last step is then applied without a
//!   new evaluation (its error is second order in |d|): `residual` is that of the last evaluated
//!   iterate, or the estimate after the step when smaller. [`solve_next`] starts from the prediction
//!   with J_prev the Jacobian kept with the previous solution, so a well-predicted step is accepted
//!   after one evaluation. At most 50 iterations; an attempt that meets the position residual but not the
//!   tension test within them (or whose line search stalls there) is converged at the round-off
//!   floor. On failure the solve
//!   is re-seeded once (with the cold seed after a warm start, otherwise with ten times its
//!   H0); if that also fails the straight elastic spring T = EA max(chord/L - 1, 0)
//!   along the chord is returned with `converged = false` and
//!   [`CatenaryBranch::StraightSpringFallback`] (never NaN).
//!
//! # Edge cases (models.md 6.5)
//!
//! * Buoyant line (W < 0): no flip, the same equations hold.
//! * Weightless: W L = 0, or a taut line (chord > L) whose weight is negligible against its tension
//!   T = EA (chord/L - 1), (W L/T)^2 max(1, EA/T) <= 1e-12 (the sag shortens the chord by
//!   (W L/T)^2 L/24 against the stretch T L/EA). Chord > L gives the straight bar T (the weight, if
//!   any, is split equally between the ends); chord <= L with W = 0 carries no tension. A slack line
//!   with W != 0 is never weightless, however stiff: its tension is proportional to W (the weight is
//!   compared with the tension, not with EA).
//! * Near-vertical (l <= 1e-6 |h|): analytic branches with H = 0. For W > 0 the line hangs in two legs
//!   when |h| <= L (1 + |W| L/(2 EA)): L_B = (L + h/k)/2, k = 1 + |W| L/(2 EA), V = W L_B,
//!   V_A = -W L_A (V_A < 0: the line pulls A down; MoorPy's slack-vertical branch has the opposite
//!   sign and is not used). A buoyant line is the mirror image (z -> -z), which gives
//!   L_B = (L - h/k)/2 with the same V = W L_B, V_A = -W (L - L_B). Otherwise the line is taut:
//!   V_A = sgn(h)(|h| - L) EA/L - W L/2, V = V_A + W L.
//!
//! # Stiffness and sensitivities (models.md 6.3, 6.11)
//!
//! * In-plane tangent stiffness at B on (dl, dh) in (c1, up): K_B = J^-1, dF_B = -K_B (dl, dh).
//! * Out-of-plane (along c2): k_t = H/l.
//! * Winch sensitivity: dF1/dL = H/EA + 1/S_b, dF2/dL = V_A/EA + b/S_b, d(H,V)/dL = -J^-1 dF/dL.
//!
//! # Line shape (for drawing)
//!
//! ```text
//! x(s) = H s/EA + (H/W)[asinh((V_A + W s)/H) - asinh(V_A/H)]
//! z(s) = (V_A s + W s^2/2)/EA + (H/W)[sqrt(1 + ((V_A + W s)/H)^2) - sqrt(1 + (V_A/H)^2)]
//! ```
//!
//! evaluated with the same cancellation-free and series forms (a sub-line of length s).
//!
//! Sources: Piaggio, Martelli, Viviani & Figari (2017), eq. 2; Peyrot & Goulois (1979); NREL/MoorPy
//! `moorpy/Catenary.py`; OpenFAST/openfast MAP++ `modules/map/src/jacobian.c`.

use thiserror::Error;

/// |W L / H| below which the series forms are used (models.md 6.4 item 5 has 1e-3; module docs).
pub const SERIES_DELTA: f64 = 1e-4;
/// l/|h| at or below which the analytic vertical branches are used (models.md 6.5).
pub const VERTICAL_RATIO: f64 = 1e-6;
/// Relative convergence tolerance: max(|F1|, |F2|) < 1e-9 max(L, 1 m) (models.md 6.4, 8.4).
pub const TOLERANCE_REL: f64 = 1e-9;
/// Maximum Newton iterations per attempt (models.md 6.4).
pub const MAX_ITERATIONS: u32 = 50;
/// Convergence on the tensions: the last Newton step (or its predicted error) below STEP_REL of
/// the peak tension.
pub const STEP_REL: f64 = 1e-12;
/// Round-off floor accepted when the Newton step no longer decreases: FLOOR_REL of the peak tension.
pub const FLOOR_REL: f64 = 1e-10;
/// A taut line whose weight changes its tension by less than this fraction, (W L/T)^2 max(1, EA/T),
/// is solved as the straight bar (models.md 6.5; the sag term of the chord is (W L/T)^2 L/24).
pub const WEIGHTLESS_REL: f64 = 1e-12;

/// Armijo constant of the backtracking line search.
const ARMIJO_C: f64 = 1e-4;
/// Smallest backtracking step fraction.
const MIN_STEP: f64 = 1e-8;

/// Geometry and properties of one catenary solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatenaryInput {
    /// Horizontal span l from A to B, m (>= 0).
    pub span: f64,
    /// Height h = z_B - z_A of B above A, m (positive up).
    pub height: f64,
    /// Unstretched length L, m (> 0).
    pub length: f64,
    /// Weight per unit length W, N/m (> 0 sinks, < 0 buoyant, 0 allowed).
    pub weight: f64,
    /// Axial stiffness EA, N (> 0).
    pub ea: f64,
}

impl CatenaryInput {
    /// Chord length sqrt(l^2 + h^2), m.
    #[inline]
    pub fn chord(&self) -> f64 {
        (self.span * self.span + self.height * self.height).sqrt()
    }

    /// Convergence tolerance on max(|F1|, |F2|), m.
    #[inline]
    pub fn tolerance(&self) -> f64 {
        TOLERANCE_REL * max2(self.length, 1.0)
    }

    /// Checks the domain: all finite, l >= 0, L > 0, EA > 0.
    #[inline]
    pub fn validate(&self) -> Result<(), CatenaryError> {
        // fast path: straight-line checks, the details only on failure
        // one test for all five: the sum of the magnitudes is finite (it is NaN or infinite
        // otherwise; a sum above the range of f64 goes the detailed way, which accepts it)
        let size = self.span.abs() + self.height.abs() + self.length.abs() + self.weight.abs() + self.ea.abs();
        if finite(size) && self.span >= 0.0 && self.length > 0.0 && self.ea > 0.0 {
            return Ok(());
        }
        self.domain_error()
    }

    #[cold]
    #[inline(never)]
    fn domain_error(&self) -> Result<(), CatenaryError> {
        let fields = [("span", self.span), ("height", self.height), ("length", self.length), ("weight", self.weight), ("ea", self.ea)];
        for (field, value) in fields {
            if !value.is_finite() {
                return Err(CatenaryError::NonFinite { field, value });
            }
        }
        if self.span < 0.0 {
            return Err(CatenaryError::OutOfRange { field: "span", value: self.span, expected: ">= 0 m" });
        }
        if self.length <= 0.0 {
            return Err(CatenaryError::OutOfRange { field: "length", value: self.length, expected: "> 0 m" });
        }
        if self.ea <= 0.0 {
            return Err(CatenaryError::OutOfRange { field: "ea", value: self.ea, expected: "> 0 N" });
        }
        Ok(())
    }
}

/// Input outside the domain of the catenary solver.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum CatenaryError {
    /// A field is NaN or infinite.
    #[error("catenary input `{field}` must be finite, got {value}")]
    NonFinite {
        /// Name of the offending field.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A field is finite but outside its range.
    #[error("catenary input `{field}` must be {expected}, got {value}")]
    OutOfRange {
        /// Name of the offending field.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range, with units.
        expected: &'static str,
    },
}

/// Which branch produced a [`CatenarySolution`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CatenaryBranch {
    /// Newton on eq. 2 with the direct (cancellation-free) formulas at the solution.
    General,
    /// Newton on eq. 2 with the series formulas (|W L/H| < 1e-4) at the solution: near-neutral lines.
    Series,
    /// Analytic near-vertical line hanging in two legs (H = 0).
    VerticalSlack,
    /// Analytic near-vertical taut line (H = 0).
    VerticalTaut,
    /// Weightless line with chord > L: straight bar.
    WeightlessTaut,
    /// Weightless line with chord <= L: no tension.
    WeightlessSlack,
    /// Newton failed twice: straight elastic spring along the chord (a warning, `converged = false`).
    StraightSpringFallback,
}

/// Result of a catenary solve. Forces in N, residual in m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatenarySolution {
    /// The input this solution belongs to.
    pub input: CatenaryInput,
    /// Horizontal tension H = T_H >= 0, N (constant along the line).
    pub horizontal_tension: f64,
    /// Vertical tension component at B, V = T_V,B, N (positive when the line rises into B, i.e. it pulls B down).
    pub vertical_tension_b: f64,
    /// Vertical force of the line on A, V_A = V - W L, N (positive up).
    pub vertical_force_a: f64,
    /// Tension at A, T_A = sqrt(H^2 + V_A^2), N.
    pub tension_a: f64,
    /// Tension at B, T_B = sqrt(H^2 + V^2), N.
    pub tension_b: f64,
    /// Newton iterations (both attempts together; 0 for the analytic branches).
    pub iterations: u32,
    /// True unless the straight-spring fallback was used.
    pub converged: bool,
    /// True if the first Newton attempt failed and the solve was re-seeded.
    pub reseeded: bool,
    /// Branch that produced the result.
    pub branch: CatenaryBranch,
    /// Final residual max(|F1|, |F2|), m: at the last evaluated iterate, or its estimate after the final
    /// (unevaluated) Newton correction when smaller (module docs); 0 for the analytic branches.
    pub residual: f64,
    /// Jacobian (dF1/dH, dF1/dV, dF2/dV) at the solution, m/N (Newton branches; zero otherwise).
    jacobian: [f64; 3],
    /// Its inverse, the in-plane stiffness K_B = J^-1 as (K_ll, K_lh, K_hh), N/m (Newton branches).
    stiffness: [f64; 3],
    /// 1/EA + 1/T_A, 1/N (Newton branches; zero otherwise): dF/dL = (H, V_A) times this (models.md
    /// 6.3: with S_b = T_A/H, dF1/dL = H/EA + 1/S_b and dF2/dL = V_A/EA + b/S_b). Kept so that the
    /// next solve's prediction waits for no division.
    length_rate: f64,
}

/// Tangent stiffness of the line at B (models.md 6.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentStiffness {
    /// In-plane stiffness K_B = J^-1 on (dl, dh), N/m, in the (c1, up) axes: dF_B = -K_B (dl, dh).
    pub in_plane: [[f64; 2]; 2],
    /// Out-of-plane (lateral, along c2) stiffness k_t = H/l, N/m.
    pub lateral: f64,
}

/// Residuals and Jacobian at one point.
#[derive(Clone, Copy, Debug)]
struct Eval {
    f1: f64,
    f2: f64,
    j11: f64,
    j12: f64,
    j22: f64,
    /// The part of F1 and dF1/dH that waits for the `ln`: F1 = F1_base + H beta and dF1/dH =
    /// J11_base + beta, beta = (asinh a - asinh b)/W = ln_1p(y)/|W| (zero in the series forms).
    /// The full Newton step's numerator `dd` = H det + num_h = H `det_base` + j12 F2 - j22 F1_base,
    /// with `det_base` = J11_base j22 - j12^2, does not contain beta ([`newton_base`]), so it is
    /// ready before the `ln` is; det J = `det_base` + beta j22 waits for it.
    det_base: f64,
    dd: f64,
    beta: f64,
    series: bool,
}

/// Per-solve constants.
#[derive(Clone, Copy, Debug)]
struct Line {
    l: f64,
    h: f64,
    len: f64,
    w: f64,
    ea: f64,
    /// W L, N.
    wl: f64,
    /// L/EA, m/N.
    len_ea: f64,
    /// 1/W (unused when W = 0: the series branch is taken).
    inv_w: f64,
    /// 1/|W|.
    inv_aw: f64,
    /// -W L^2/(2 EA) - h, m.
    c2: f64,
    /// Convergence tolerance, m.
    tol: f64,
}

impl Line {
    #[inline(always)]
    fn new(input: &CatenaryInput) -> Self {
        let len = input.length;
        let w = input.weight;
        // 1/W and L/EA from one division when W != 0
        let (inv_w, len_ea) = if w != 0.0 {
            let q = 1.0 / (w * input.ea);
            (input.ea * q, len * w * q)
        } else {
            (0.0, len / input.ea)
        };
        Line {
            l: input.span,
            h: input.height,
            len,
            w,
            ea: input.ea,
            wl: w * len,
            len_ea,
            inv_w,
            inv_aw: inv_w.abs(),
            c2: -0.5 * w * len * len_ea - input.height,
            tol: input.tolerance(),
        }
    }
}

/// max(a, b) as one `maxsd` (no NaN handling: `a` when b is NaN, NaN when a is; the callers test
/// for NaN where it matters).
#[inline(always)]
fn max2(a: f64, b: f64) -> f64 {
    if b > a { b } else { a }
}

/// min(a, b) as one `minsd`: `a` when b is NaN.
#[inline(always)]
fn min2(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// True when x is finite, by one comparison (false for NaN).
#[inline(always)]
fn finite(x: f64) -> bool {
    x.abs() < f64::INFINITY
}

/// ln(1 + y) for y >= 0 with one `ln` and no division: w = 1 + y rounds, and the rounding error
/// c = y - (w - 1) (exact for w < 2) enters as c/w, approximated by c (2 - w) (relative error
/// (w-1)^2 on a term of one ulp; dropped for w >= 2, where c/w is below half an ulp of ln w).
#[inline(always)]
fn ln_1p_pos(y: f64) -> f64 {
    let w = 1.0 + y;
    w.ln() + (y - (w - 1.0)) * max2(2.0 - w, 0.0)
}

/// p(u) = u + sqrt(1+u^2) = exp(asinh u) as a ratio n/d without cancellation; `s` = sqrt(1+u^2):
/// (s + |u|, 1) for u >= 0, (1, s + |u|) for u < 0. Selected by the sign bit, without a branch
/// (the sign of u is as random as the lines are).
#[inline(always)]
fn p_ratio(u: f64, s: f64) -> (f64, f64) {
    let t = s + u.abs();
    let neg = sign_mask(u);
    (pick(neg, t, 1.0), pick(neg, 1.0, t))
}

/// All ones when x has its sign bit set (x < 0 or -0), zero otherwise.
#[inline(always)]
fn sign_mask(x: f64) -> u64 {
    ((x.to_bits() as i64) >> 63) as u64
}

/// `if_pos` or `if_neg` by a [`sign_mask`], without a branch.
#[inline(always)]
fn pick(neg: u64, if_pos: f64, if_neg: f64) -> f64 {
    f64::from_bits((if_pos.to_bits() & !neg) | (if_neg.to_bits() & neg))
}

/// Residuals (F1, F2) and the analytic Jacobian at (H, V), H > 0, with `r` = 1/H and `a` = V/H.
///
/// Direct branch: asinh(a) - asinh(b) = +-ln_1p(y) with y >= 0 (y = p_a/p_b - 1 for W > 0,
/// p_b/p_a - 1 for W < 0), so an evaluation costs two `sqrt`, one `ln` and three independent
/// divisions. When the product in a/S_a - b/S_b overflows (|V/H| beyond ~1e60) the evaluation
/// falls back to [`eval_wide`].
#[inline(always)]
fn eval_r(p: &Line, hh: f64, r: f64, v: f64, a: f64) -> Eval {
    let delta = p.wl * r;
    let lr = p.len * r;
    let base1 = hh * p.len_ea - p.l;
    let base2 = v * p.len_ea + p.c2;
    if delta.abs() < SERIES_DELTA {
        return eval_series(p, hh, r, v, delta, lr, base1, base2);
    }
    let b = a - delta;
    let sa = (1.0 + a * a).sqrt();
    let sb = (1.0 + b * b).sqrt();
    let sum = sa + sb;
    let (na, da) = p_ratio(a, sa);
    let (nb, db) = p_ratio(b, sb);
    // (p_a + p_b) d_a d_b
    let nsum = na * db + nb * da;
    let sab = sa * sb;
    // three independent divisions (they overlap; only y is on the path to the residual)
    let inv3 = 1.0 / (sab * sum);
    let d_over_delta = 0.5 * nsum * nsum / (da * db * na * nb * sab * sum);
    // p_a/p_b - 1 = delta (p_a + p_b)/((S_a + S_b) p_b) and p_b/p_a - 1 = -delta (p_a + p_b)/((S_a + S_b) p_a)
    // both signs of W in one expression (the sign is as random as the lines): y = |delta| (p_a + p_b)
    // d_a d_b / ((S_a + S_b) * (d_a n_b for W > 0, d_b n_a for W < 0)), asinh(a) - asinh(b) = sgn(W) ln_1p(y)
    // (a branch: weighting the two by the sign bit as 0 or 1 measured slower)
    let den = if delta >= 0.0 { da * nb } else { db * na };
    let y = delta.abs() * nsum / (den * sum);
    let f2 = base2 + p.len * (a + b) * sab * inv3;
    let j12 = -lr * (a + b) * inv3;
    let j22 = p.len_ea + lr * d_over_delta;
    let j11_base = p.len_ea - lr * d_over_delta;
    // Pinned before the `ln` call by `black_box` (it costs the store and load that keeping them
    // across the call costs anyway): left alone, the compiler computes them, and the division in
    // them, after the call, where they lengthen the chain to the Newton step (8 ns a predicted
    // solve, README "Benchmarks").
    let (det_base, dd) = std::hint::black_box(newton_base(hh, base1, f2, j11_base, j12, j22));
    let ln_1p = ln_1p_pos(y);
    if !finite(d_over_delta) {
        return eval_wide(p, hh, r, v, delta, lr, base1, base2);
    }
    // delta has the sign of W: (asinh a - asinh b)/W = ln_1p(y)/|W|
    let beta = ln_1p * p.inv_aw;
    Eval { f1: base1 + hh * beta, f2, j11: j11_base + beta, j12, j22, det_base, dd, beta, series: false }
}

/// (det_base, H det + num_h) from the parts of F and J that do not wait for the `ln`:
/// det_base = `j11_base` j22 - j12^2 and H det + num_h = H det_base + j12 F2 - j22 `f1_base` (the
/// `ln`'s part cancels from it; see [`Eval`]).
#[inline(always)]
fn newton_base(hh: f64, f1_base: f64, f2: f64, j11_base: f64, j12: f64, j22: f64) -> (f64, f64) {
    let det_base = j11_base * j22 - j12 * j12;
    (det_base, hh * det_base + (j12 * f2 - j22 * f1_base))
}

/// Series branch of [`eval_r`] (|delta| < 1e-4, module docs).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn eval_series(p: &Line, hh: f64, r: f64, v: f64, delta: f64, lr: f64, base1: f64, base2: f64) -> Eval {
    let m = (v - 0.5 * p.wl) * r;
    let m2 = m * m;
    let sm = (1.0 + m2).sqrt();
    let is = 1.0 / sm;
    let is2 = is * is;
    let is3 = is2 * is;
    let is5 = is3 * is2;
    let is7 = is5 * is2;
    let e = delta * delta * (1.0 / 24.0);
    let f1 = base1 + p.len * (is + e * (2.0 * m2 - 1.0) * is5);
    let j11 = p.len_ea + lr * (m2 * is3 + e * (2.0 + m2 * (2.0 * m2 - 11.0)) * is7);
    let f2 = base2 + p.len * m * (is - 3.0 * e * is5);
    let j12 = -lr * m * (is3 + e * (6.0 * m2 - 9.0) * is7);
    let j22 = p.len_ea + lr * (is3 + e * (12.0 * m2 - 3.0) * is7);
    let (det_base, dd) = newton_base(hh, f1, f2, j11, j12, j22);
    Eval { f1, f2, j11, j12, j22, det_base, dd, beta: 0.0, series: true }
}

/// Direct branch of [`eval_r`] with separate divisions, for |V/H| so large that the product of
/// [`eval_r`] leaves the range of f64.
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn eval_wide(p: &Line, hh: f64, r: f64, v: f64, delta: f64, lr: f64, base1: f64, base2: f64) -> Eval {
    let a = v * r;
    let b = a - delta;
    let sa = (1.0 + a * a).sqrt();
    let sb = (1.0 + b * b).sqrt();
    let sum = sa + sb;
    let (na, da) = p_ratio(a, sa);
    let (nb, db) = p_ratio(b, sb);
    let pa = na / da;
    let pb = nb / db;
    // asinh(a) - asinh(b) = ln(p_a/p_b), via ln_1p of the smaller-over-larger ratio
    let ratio_m1 = delta * (pa + pb) / sum;
    let asinh_diff = if delta >= 0.0 { ln_1p_pos(ratio_m1 / pb) } else { -ln_1p_pos(-ratio_m1 / pa) };
    let inv3 = 1.0 / (sa * sb * sum);
    let d_over_delta = 0.5 * ((pa + pb) / pa) * ((pa + pb) / pb) * inv3;
    let cat1 = hh * asinh_diff * p.inv_w;
    let (f1, j11) = (base1 + cat1, p.len_ea + cat1 * r - lr * d_over_delta);
    let f2 = base2 + p.len * (a + b) / sum;
    let j12 = -lr * (a + b) * inv3;
    let j22 = p.len_ea + lr * d_over_delta;
    let (det_base, dd) = newton_base(hh, f1, f2, j11, j12, j22);
    Eval { f1, f2, j11, j12, j22, det_base, dd, beta: 0.0, series: false }
}

/// Residuals (F1, F2) and the analytic Jacobian at (H, V), H > 0.
#[inline(always)]
fn eval(p: &Line, hh: f64, v: f64) -> Eval {
    let r = 1.0 / hh;
    eval_r(p, hh, r, v, v * r)
}

/// asinh(a) - asinh(b) without cancellation, b = a - delta, `sa`, `sb` = sqrt(1 + a^2), sqrt(1 + b^2)
/// (the forms of [`eval_wide`]; used outside the Newton loop).
fn asinh_difference(a: f64, b: f64, sa: f64, sb: f64, delta: f64) -> f64 {
    let (na, da) = p_ratio(a, sa);
    let (nb, db) = p_ratio(b, sb);
    let pa = na / da;
    let pb = nb / db;
    let ratio_m1 = delta * (pa + pb) / (sa + sb);
    if delta >= 0.0 { ln_1p_pos(ratio_m1 / pb) } else { -ln_1p_pos(-ratio_m1 / pa) }
}

/// INT_0^L T ds at (H, V), H > 0, without cancellation (series form for |delta| < 1e-4).
fn integral_tension(p: &Line, hh: f64, v: f64) -> f64 {
    let r = 1.0 / hh;
    let delta = p.wl * r;
    if delta.abs() < SERIES_DELTA {
        let m = (v - 0.5 * p.wl) * r;
        let s2 = 1.0 + m * m;
        let sm = s2.sqrt();
        hh * p.len * (sm + delta * delta / (24.0 * s2 * sm))
    } else {
        let a = v * r;
        let b = a - delta;
        let sa = (1.0 + a * a).sqrt();
        let sb = (1.0 + b * b).sqrt();
        let asinh_diff = asinh_difference(a, b, sa, sb, delta);
        // a S_a - b S_b without cancellation when a and b have the same sign
        let sdiff = if a * b > 0.0 { delta * (a + b) * (1.0 + a * a + b * b) / (a * sa + b * sb) } else { a * sa - b * sb };
        // INT T ds = H^2 [a S_a - b S_b + asinh a - asinh b] / (2 W)
        0.5 * hh * hh * (sdiff + asinh_diff) * p.inv_w
    }
}

/// Merit function Phi(H,V) = C(H,V) - l H - h V, N m.
fn merit_line(p: &Line, hh: f64, v: f64) -> f64 {
    let va = v - p.wl;
    integral_tension(p, hh, v) + (hh * hh * p.len + p.len * (v * v + v * va + va * va) / 3.0) / (2.0 * p.ea) - p.l * hh - p.h * v
}

/// Residuals (F1, F2) of eq. 2 at (H, V), m. H must be > 0.
pub fn residual(input: &CatenaryInput, horizontal_tension: f64, vertical_tension_b: f64) -> [f64; 2] {
    let e = eval(&Line::new(input), horizontal_tension, vertical_tension_b);
    [e.f1, e.f2]
}

/// Analytic Jacobian d(F1, F2)/d(H, V) at (H, V), m/N. H must be > 0.
pub fn jacobian(input: &CatenaryInput, horizontal_tension: f64, vertical_tension_b: f64) -> [[f64; 2]; 2] {
    let e = eval(&Line::new(input), horizontal_tension, vertical_tension_b);
    [[e.j11, e.j12], [e.j12, e.j22]]
}

/// Merit function Phi(H, V) = C(H,V) - l H - h V of models.md 6.3, N m; grad Phi = (F1, F2). H must be > 0.
pub fn merit(input: &CatenaryInput, horizontal_tension: f64, vertical_tension_b: f64) -> f64 {
    merit_line(&Line::new(input), horizontal_tension, vertical_tension_b)
}

/// Outcome of one Newton attempt.
#[derive(Clone, Copy, Debug)]
struct Attempt {
    hh: f64,
    v: f64,
    iterations: u32,
    converged: bool,
    residual: f64,
    series: bool,
    /// (dF1/dH, dF1/dV, dF2/dV) at (hh, v).
    jac: [f64; 3],
    /// 1/det of `jac`.
    idet: f64,
}

#[inline(always)]
fn fmax(e: &Eval) -> f64 {
    max2(e.f1.abs(), e.f2.abs())
}

/// Curvature factors of the Newton step d from the current iterate (Kantorovich): the error after
/// the step, |e| <= k_t |d|^2 (N), and the residual after it, |F| <= k_f |d|^2 (m), with
/// k_t = ||J^-1 (J - J_prev)||_inf / (2 |x - x_prev|), k_f = ||J - J_prev||_inf / (2 |x - x_prev|)
/// from the Jacobians at the current and the previous iterate. NaN (never accepting) before
/// the first step.
#[inline(always)]
fn curvature(e: &Eval, last_jac: &[f64; 3], last_move: f64, idet: f64) -> (f64, f64) {
    let (a, b, c) = (e.j11 - last_jac[0], e.j12 - last_jac[1], e.j22 - last_jac[2]);
    let m1 = (e.j22 * a - e.j12 * b).abs() + (e.j22 * b - e.j12 * c).abs();
    let m2 = (e.j11 * b - e.j12 * a).abs() + (e.j11 * c - e.j12 * b).abs();
    let half = 0.5 / last_move;
    let kt = max2(m1, m2) * idet * half;
    let kf = max2(a.abs() + b.abs(), b.abs() + c.abs()) * half;
    // NaN (no previous iterate, or no move) is never accepted: every test on these is a
    // comparison that NaN fails, as infinity does
    (kt, kf)
}

/// Damped Newton from (H, V), H > 0 (module docs: convergence on the position residual and on the
/// tension step).
#[inline(always)]
fn newton(p: &Line, hh: f64, v: f64) -> Attempt {
    newton_from(p, hh, v, [f64::NAN; 3], f64::NAN)
}

/// [`newton`] with the Jacobian `last_jac` at a previous point `last_move` (max(|dH|, |dV|), N)
/// away from (H, V), for the curvature estimate of the first tension test (NaN: none).
#[inline(always)]
fn newton_from(p: &Line, mut hh: f64, mut v: f64, mut last_jac: [f64; 3], mut last_move: f64) -> Attempt {
    let r0 = 1.0 / hh;
    let mut e = eval_r(p, hh, r0, v, v * r0);
    let mut fm = fmax(&e);
    let mut iterations = 0;
    // size of the last Newton step, N (infinite before the first); `last_jac` is the Jacobian
    // before the last move, `last_move` its size
    let mut last_step = f64::INFINITY;
    loop {
        // det J with the `ln`'s part added last (see `Eval`)
        let det = e.det_base + e.beta * e.j22;
        if !(det > 0.0 && finite(e.f1 + e.f2)) {
            let converged = fm < p.tol;
            return Attempt { hh, v, iterations, converged, residual: fm, series: e.series, jac: [e.j11, e.j12, e.j22], idet: 1.0 / det };
        }
        // Newton step d = (num_h, num_v)/det; the full step gives H_new = dd/det with dd = H det + num_h
        // (formed without the `ln`'s part, which cancels in it: see `Eval`), and one division
        // 1/(det dd) yields both 1/det and 1/H_new.
        let num_h = e.j12 * e.f2 - e.j22 * e.f1;
        let num_v = e.j12 * e.f1 - e.j11 * e.f2;
        let hdet = hh * det;
        let dd_full = e.dd;
        // and V_new/H_new = (V det + num_v)/dd = (V det + num_v) det q, ready one multiply after q
        let nv_det = (v * det + num_v) * det;
        let (idet, r_full, a_full) = if dd_full > 0.1 * hdet {
            let q = 1.0 / (det * dd_full);
            (dd_full * q, det * det * q, nv_det * q)
        } else {
            (1.0 / det, f64::NAN, f64::NAN)
        };
        let step = max2(num_h.abs(), num_v.abs()) * idet;
        // T_p >= max(T_A, T_B) >= T_p/sqrt(2)
        let tp = hh + max2(v.abs(), (v - p.wl).abs());
        let (kt, kf) = curvature(&e, &last_jac, last_move, idet);
        let (t_after, f_after) = (kt * step * step, kf * step * step);
        // `|` and `&`, not `||` and `&&`: one test instead of a chain of unpredictable branches
        let tension_ok = (step <= STEP_REL * tp) | (t_after <= STEP_REL * tp) | ((step > 0.5 * last_step) & (step <= FLOOR_REL * tp));
        let hn = hh + num_h * idet;
        // one branch (it is taken on most first iterates of a prediction; a chain of
        // short-circuit branches on the same data is predicted worse)
        let position_ok = (fm < p.tol) | ((f_after < p.tol) & (t_after <= STEP_REL * tp));
        if tension_ok & (hn > 0.0) & position_ok {
            // the final correction, not evaluated: its error is second order in `step`
            let residual = min2(fm, f_after);
            return Attempt {
                hh: hn,
                v: v + num_v * idet,
                iterations: iterations + 1,
                converged: true,
                residual,
                series: e.series,
                jac: [e.j11, e.j12, e.j22],
                idet,
            };
        }
        if iterations >= MAX_ITERATIONS {
            // the position residual is met but the tension step stalls above 1e-10 of the
            // tension: the round-off floor of f64 for this line (reported as converged)
            let converged = fm < p.tol;
            return Attempt { hh, v, iterations, converged, residual: fm, series: e.series, jac: [e.j11, e.j12, e.j22], idet: 1.0 / det };
        }
        iterations += 1;
        // Keep H_new >= 0.1 H.
        let mut s = if num_h < -0.9 * hdet { -0.9 * hdet / num_h } else { 1.0 };
        let mut phi0 = f64::NAN;
        loop {
            let vt = v + s * num_v * idet;
            let (ht, rt, at) = if s == 1.0 && r_full.is_finite() {
                (dd_full * idet, r_full, a_full)
            } else {
                let dd = hdet + s * num_h;
                let rt = det / dd;
                (dd * idet, rt, vt * rt)
            };
            let et = eval_r(p, ht, rt, vt, at);
            let fmt = fmax(&et);
            let accept = fmt < fm || {
                if phi0.is_nan() {
                    phi0 = merit_line(p, hh, v);
                }
                merit_line(p, ht, vt) <= phi0 + ARMIJO_C * s * (e.f1 * num_h + e.f2 * num_v) * idet
            };
            if accept {
                last_step = step;
                last_jac = [e.j11, e.j12, e.j22];
                last_move = max2((ht - hh).abs(), (vt - v).abs());
                hh = ht;
                v = vt;
                e = et;
                fm = fmt;
                break;
            }
            s *= 0.5;
            if s < MIN_STEP {
                // no descent left: converged if the position residual is met (round-off floor)
                let converged = fm < p.tol;
                return Attempt {
                    hh,
                    v,
                    iterations,
                    converged,
                    residual: fm,
                    series: e.series,
                    jac: [e.j11, e.j12, e.j22],
                    idet: 1.0 / det,
                };
            }
        }
    }
}

/// Cold seed (module docs): the inextensible catenary through the ends for a slack line (capped
/// by the tension at chord = L near taut), the straight bar with its sag correction for a taut one.
#[inline]
fn seed(p: &Line) -> (f64, f64) {
    let chord = (p.l * p.l + p.h * p.h).sqrt();
    let aw = p.w.abs();
    // tension that brings the chord to L by sag alone: T_c^3 = EA (W_perp L)^2/24, W_perp = |W| l/chord
    let tc3 = || {
        let wp = p.wl.abs() * p.l / chord;
        p.ea * wp * wp * (1.0 / 24.0)
    };
    let floor = 1e-6 * (aw * p.len);
    if p.len <= chord {
        let t0 = p.ea * (chord / p.len - 1.0);
        let t3 = tc3();
        let tc = cbrt_seed(t3);
        let t = t0 + t3 / (t0 * t0 + tc * tc);
        let t = if t.is_finite() && t > 0.0 { t } else { t0.max(floor) };
        return ((t * p.l / chord).max(floor), t * p.h / chord + 0.5 * p.wl);
    }
    // slack: sinh(lambda)/lambda = q = sqrt(L^2 - h^2)/l, lambda = |W| l/(2 H) (inextensible)
    let sq = (p.len * p.len - p.h * p.h).sqrt();
    let u = (p.len - chord) * (p.len + chord) / (p.l * (sq + p.l));
    let q = 1.0 + u;
    let t = ln_1p_pos(u);
    // no refinement: a Newton step on sinh(lambda) - q lambda (an exp and a division) cost more
    // time than the 0.2 % of an iteration per solve it saved on the random set (module docs)
    let lambda = (t * (6.0 + 1.2 * t)).sqrt();
    if !(lambda > 0.0 && lambda.is_finite()) {
        return (floor.max(f64::MIN_POSITIVE), 0.5 * p.wl);
    }
    let h0 = aw * p.l / (2.0 * lambda);
    if u < 0.1 {
        // near taut the elastic stretch takes over: T <= T_c
        let hc = cbrt_seed(tc3()) * p.l / chord;
        if hc < h0 || h0 < floor {
            let h0 = hc.min(h0).max(floor);
            let lam = aw * p.l / (2.0 * h0);
            return (h0, 0.5 * p.wl + p.h * h0 / p.l * lambda_coth(lam));
        }
    } else if h0 < floor {
        let lam = aw * p.l / (2.0 * floor);
        return (floor, 0.5 * p.wl + p.h * floor / p.l * lambda_coth(lam));
    }
    // V + V_A = |W| h coth(lambda); at the root sinh(lambda) = q lambda, so
    // (h H0/l) lambda coth(lambda) = h (|W|/2) sqrt(1 + (q lambda)^2)/(q lambda)
    let ql = q * lambda;
    (h0, 0.5 * p.wl + 0.5 * aw * p.h * (1.0 + ql * ql).sqrt() / ql)
}

/// Cube root to about 1e-6 relative, for the seeds: Kahan's bit-level first guess (the exponent
/// divided by three, within 1/32; fdlibm `s_cbrt.c`) and two Newton steps (the error squares at
/// each): two divisions, against some 36 ns for the exact `f64::cbrt` (a software routine).
/// Non-positive and non-normal x go to `f64::cbrt`.
#[inline(always)]
fn cbrt_seed(x: f64) -> f64 {
    if !(x.is_normal() && x > 0.0) {
        return x.cbrt();
    }
    let mut y = f64::from_bits(x.to_bits() / 3 + 0x2A9F_7893_0000_0000);
    for _ in 0..2 {
        y = (2.0 * y + x / (y * y)) * (1.0 / 3.0);
    }
    y
}

/// lambda coth(lambda) for lambda >= 0, to about 1e-6 relative (a seed only): series below 0.5,
/// exponential form above.
#[inline(always)]
fn lambda_coth(lambda: f64) -> f64 {
    if lambda < 0.5 {
        let l2 = lambda * lambda;
        1.0 + l2 * (1.0 / 3.0 + l2 * (-1.0 / 45.0 + l2 * (2.0 / 945.0)))
    } else if lambda < 18.0 {
        lambda * (1.0 + 2.0 / ((2.0 * lambda).exp() - 1.0))
    } else {
        lambda
    }
}

/// Builds a solution from (H, V) with zero iterations, converged, not re-seeded, zero residual.
#[inline(always)]
fn make_solution(input: &CatenaryInput, hh: f64, v: f64, branch: CatenaryBranch) -> CatenarySolution {
    let va = v - input.weight * input.length;
    CatenarySolution {
        input: *input,
        horizontal_tension: hh,
        vertical_tension_b: v,
        vertical_force_a: va,
        tension_a: (hh * hh + va * va).sqrt(),
        tension_b: (hh * hh + v * v).sqrt(),
        iterations: 0,
        converged: true,
        reseeded: false,
        branch,
        residual: 0.0,
        jacobian: [0.0; 3],
        stiffness: [0.0; 3],
        length_rate: 0.0,
    }
}

/// Straight elastic bar along the chord, T = EA max(chord/L - 1, 0); the weight, if any, is split
/// equally between the ends. Returns (H, V).
#[inline]
fn straight_bar(input: &CatenaryInput) -> (f64, f64) {
    let chord = input.chord();
    let wl2 = 0.5 * input.weight * input.length;
    if chord <= 0.0 {
        return (0.0, wl2);
    }
    let t = input.ea * (chord / input.length - 1.0).max(0.0);
    (t * input.span / chord, t * input.height / chord + wl2)
}

/// Analytic near-vertical line (models.md 6.5), W != 0. Returns (V, V_A, taut).
fn vertical(input: &CatenaryInput) -> (f64, f64, bool) {
    let len = input.length;
    let w = input.weight;
    let h = input.height;
    let k = 1.0 + w.abs() * len / (2.0 * input.ea);
    if h.abs() <= len * k {
        let lb = 0.5 * (len + w.signum() * h / k);
        (w * lb, -w * (len - lb), false)
    } else {
        let va = h.signum() * (h.abs() - len) * input.ea / len - 0.5 * w * len;
        (va + w * len, va, true)
    }
}

/// True when the line is solved as weightless (models.md 6.5): W L = 0 (no tension when slack),
/// or a taut line whose weight is negligible against its tension T = EA (chord/L - 1):
/// (W L/T)^2 max(1, EA/T) <= [`WEIGHTLESS_REL`]. The comparison is with the tension, never with EA
/// alone: a slack line carries a tension proportional to its weight however stiff it is.
#[inline(always)]
fn weightless(input: &CatenaryInput) -> bool {
    let len = input.length;
    let wl = input.weight * len;
    if wl == 0.0 {
        return true;
    }
    if input.span * input.span + input.height * input.height <= len * len {
        return false;
    }
    // with t_l = T L = EA (chord - L): (W L)^2 max(T, EA) <= 1e-12 T^3, times L^3
    let tl = input.ea * (input.chord() - len);
    tl > 0.0 && wl * wl * max2(tl * len * len, input.ea * len * len * len) <= WEIGHTLESS_REL * tl * tl * tl
}

/// Solves the elastic catenary.
///
/// `warm` is a previous (H, V) in N; it is used as the seed when H > 0 (otherwise Peyrot-Goulois).
/// Errors only for inputs outside the domain (non-finite values, l < 0, L <= 0, EA <= 0, or a
/// non-finite warm start); every valid input returns a finite solution. Does not allocate.
#[inline]
pub fn solve(input: &CatenaryInput, warm: Option<(f64, f64)>) -> Result<CatenarySolution, CatenaryError> {
    input.validate()?;
    if let Some((wh, wv)) = warm {
        if !wh.is_finite() {
            return Err(CatenaryError::NonFinite { field: "warm start H", value: wh });
        }
        if !wv.is_finite() {
            return Err(CatenaryError::NonFinite { field: "warm start V", value: wv });
        }
    }
    let p = Line::new(input);
    if weightless(input) {
        let (hh, v) = straight_bar(input);
        let taut = input.chord() > input.length;
        let branch = if taut { CatenaryBranch::WeightlessTaut } else { CatenaryBranch::WeightlessSlack };
        return Ok(make_solution(input, hh, v, branch));
    }
    if p.l <= VERTICAL_RATIO * p.h.abs() {
        let (v, _, taut) = vertical(input);
        let branch = if taut { CatenaryBranch::VerticalTaut } else { CatenaryBranch::VerticalSlack };
        return Ok(make_solution(input, 0.0, v, branch));
    }
    let warm = warm.filter(|&(wh, _)| wh > 0.0);
    let (h0, v0) = match warm {
        Some(hv) => hv,
        None => seed(&p),
    };
    let first = newton(&p, h0, v0);
    if first.converged {
        return Ok(finish(input, &first, false));
    }
    let (h1, v1) = seed(&p);
    let second = if warm.is_some() { newton(&p, h1, v1) } else { newton(&p, 10.0 * h1, v1) };
    let mut total = second;
    total.iterations += first.iterations;
    if second.converged {
        return Ok(finish(input, &total, true));
    }
    let (hh, v) = straight_bar(input);
    // best residual reached, for the warning
    let best = [first.residual, second.residual].into_iter().filter(|r| r.is_finite()).fold(f64::MAX, f64::min);
    let mut sol = make_solution(input, hh, v, CatenaryBranch::StraightSpringFallback);
    sol.iterations = total.iterations;
    sol.converged = false;
    sol.reseeded = true;
    sol.residual = best;
    Ok(sol)
}

/// Solves the elastic catenary for `input` starting from a `previous` solution of the same line
/// (the previous time step): the seed is [`CatenarySolution::predict_warm_start`], and the
/// Jacobian kept with `previous` gives the curvature for the tension test at the first iterate
/// (module docs), so a well-predicted solve takes one evaluation. Falls back to
/// [`solve`] with the previous (H, V) (or cold) when W or EA changed or `previous` is not a Newton
/// solution. Same errors and guarantees as [`solve`].
#[inline]
pub fn solve_next(input: &CatenaryInput, previous: &CatenarySolution) -> Result<CatenarySolution, CatenaryError> {
    // the same line: W and EA bit for bit (one integer test each; +0 against -0 only takes the
    // general way)
    let same_line = (input.weight.to_bits() == previous.input.weight.to_bits()) & (input.ea.to_bits() == previous.input.ea.to_bits());
    let newton_prev = matches!(previous.branch, CatenaryBranch::General | CatenaryBranch::Series);
    if !(same_line && newton_prev) || input.validate().is_err() || weightless(input) || input.span <= VERTICAL_RATIO * input.height.abs() {
        return solve(input, previous.warm_start());
    }
    // H0 >= 0.1 H > 0 when finite
    let (h0, v0) = previous.first_order_prediction(input);
    if !finite(h0 + v0) {
        return solve(input, previous.warm_start());
    }
    let p = Line::new(input);
    let moved = max2((h0 - previous.horizontal_tension).abs(), (v0 - previous.vertical_tension_b).abs());
    let first = newton_from(&p, h0, v0, previous.jacobian, moved);
    if first.converged {
        return Ok(finish(input, &first, false));
    }
    solve(input, None).map(|mut s| {
        s.iterations += first.iterations;
        s.reseeded = true;
        s
    })
}

#[inline(always)]
fn finish(input: &CatenaryInput, a: &Attempt, reseeded: bool) -> CatenarySolution {
    let branch = if a.series { CatenaryBranch::Series } else { CatenaryBranch::General };
    let mut sol = make_solution(input, a.hh, a.v, branch);
    sol.iterations = a.iterations;
    sol.reseeded = reseeded;
    sol.residual = a.residual;
    sol.jacobian = a.jac;
    let [j11, j12, j22] = a.jac;
    sol.stiffness = [j22 * a.idet, -j12 * a.idet, j11 * a.idet];
    sol.length_rate = 1.0 / input.ea + 1.0 / sol.tension_a;
    sol
}

/// `n` Newton evaluations and steps at one point (H, V), H > 0, each made to wait for the last (its
/// result times zero is added to the point: two dependent operations more): the latency of one
/// evaluation and step, the unit a solve's time is made of, for `tugsim bench`
/// (`catenary_evaluation_ns`). Returns the last step's (H, V). Errors as [`solve`], and for H <= 0.
pub fn chained_newton_steps(input: &CatenaryInput, hh: f64, v: f64, n: usize) -> Result<(f64, f64), CatenaryError> {
    input.validate()?;
    if !(hh > 0.0 && finite(hh + v)) {
        return Err(CatenaryError::OutOfRange { field: "H", value: hh, expected: "finite and > 0 N, with a finite V" });
    }
    let p = Line::new(input);
    let (h0, r0, v0) = (hh, 1.0 / hh, v);
    let a0 = v0 * r0;
    let zero = std::hint::black_box(0.0);
    let (mut h, mut r, mut vv, mut a) = (h0, r0, v0, a0);
    let mut last = (hh, v);
    for _ in 0..n {
        let e = eval_r(&p, h, r, vv, a);
        // the step of `newton_from`: one division for 1/det, 1/H_new and V_new/H_new
        let det = e.det_base + e.beta * e.j22;
        let dd = e.dd;
        let num_v = e.j12 * e.f1 - e.j11 * e.f2;
        let nv_det = (vv * det + num_v) * det;
        let q = 1.0 / (det * dd);
        let idet = dd * q;
        last = (dd * idet, vv + num_v * idet);
        h = h0 + last.0 * zero;
        r = r0 + det * det * q * zero;
        vv = v0 + last.1 * zero;
        a = a0 + nv_det * q * zero;
    }
    Ok(last)
}

/// Catenary parts of x(s) and z(s) for a (sub-)line of length `s` leaving A with vertical component
/// `va`: ((H/W)[asinh(V_s/H) - asinh(V_A/H)], (H/W)[sqrt(1+(V_s/H)^2) - sqrt(1+(V_A/H)^2)]), m.
fn catenary_parts(hh: f64, va: f64, w: f64, s: f64) -> (f64, f64) {
    let r = 1.0 / hh;
    let delta = w * s * r;
    if delta.abs() < SERIES_DELTA {
        let m = (va + 0.5 * w * s) * r;
        let m2 = m * m;
        let is = 1.0 / (1.0 + m2).sqrt();
        let is5 = is * is * is * is * is;
        let e = delta * delta / 24.0;
        (s * (is + e * (2.0 * m2 - 1.0) * is5), s * m * (is - 3.0 * e * is5))
    } else {
        let b = va * r;
        let a = b + delta;
        let sa = (1.0 + a * a).sqrt();
        let sb = (1.0 + b * b).sqrt();
        let asinh_diff = asinh_difference(a, b, sa, sb, delta);
        (hh * asinh_diff / w, s * (a + b) / (sa + sb))
    }
}

impl CatenarySolution {
    /// True when the straight-spring fallback was used (a warning).
    pub fn is_fallback(&self) -> bool {
        self.branch == CatenaryBranch::StraightSpringFallback
    }

    /// (H, V) to warm-start the next solve, N, when this solution came from Newton.
    #[inline]
    pub fn warm_start(&self) -> Option<(f64, f64)> {
        match self.branch {
            CatenaryBranch::General | CatenaryBranch::Series => Some((self.horizontal_tension, self.vertical_tension_b)),
            _ => None,
        }
    }

    /// Maximum tension along the line, max(T_A, T_B), N (T(s)^2 is convex in s, models.md 6.6).
    pub fn max_tension(&self) -> f64 {
        self.tension_a.max(self.tension_b)
    }

    /// Tension T(s) = sqrt(H^2 + (V_A + W s)^2) at arc length s (unstretched, 0 <= s <= L) from A, N.
    pub fn tension_at(&self, s: f64) -> f64 {
        if self.branch == CatenaryBranch::WeightlessSlack {
            return 0.0;
        }
        let vs = self.vertical_force_a + self.input.weight * s;
        (self.horizontal_tension * self.horizontal_tension + vs * vs).sqrt()
    }

    /// Position (x, z) of the line at unstretched arc length s from A, m: x horizontal from A towards
    /// B, z up from A. s is clamped to [0, L]. Straight chord for the weightless-slack and fallback
    /// branches.
    pub fn shape_point(&self, s: f64) -> (f64, f64) {
        let inp = &self.input;
        let s = s.clamp(0.0, inp.length);
        let frac = s / inp.length;
        match self.branch {
            CatenaryBranch::General | CatenaryBranch::Series => {
                let hh = self.horizontal_tension;
                let va = self.vertical_force_a;
                let (cx, cz) = catenary_parts(hh, va, inp.weight, s);
                (hh * s / inp.ea + cx, (va * s + 0.5 * inp.weight * s * s) / inp.ea + cz)
            }
            CatenaryBranch::VerticalSlack | CatenaryBranch::VerticalTaut => {
                let va = self.vertical_force_a;
                let w = inp.weight;
                let elastic = (va * s + 0.5 * w * s * s) / inp.ea;
                // INT_0^s sgn(V(sigma)) d sigma, V(sigma) = V_A + W sigma
                let s0 = if w != 0.0 { -va / w } else { -1.0 };
                let geometric =
                    if s0 > 0.0 && s0 < s { va.signum() * s0 + (va + w * s).signum() * (s - s0) } else { (va + 0.5 * w * s).signum() * s };
                (inp.span * frac, geometric + elastic)
            }
            CatenaryBranch::WeightlessTaut | CatenaryBranch::WeightlessSlack | CatenaryBranch::StraightSpringFallback => {
                (inp.span * frac, inp.height * frac)
            }
        }
    }

    /// Samples the line shape at `out.len()` points uniformly spaced in unstretched arc length from A
    /// (first point) to B (last point); see [`CatenarySolution::shape_point`]. Does not allocate.
    pub fn sample_shape(&self, out: &mut [(f64, f64)]) {
        let n = out.len();
        if n == 0 {
            return;
        }
        let ds = if n > 1 { self.input.length / (n - 1) as f64 } else { 0.0 };
        for (i, pt) in out.iter_mut().enumerate() {
            *pt = self.shape_point(ds * i as f64);
        }
    }

    /// Jacobian at the solution (kept from the last Newton evaluation), for the Newton branches.
    #[inline]
    fn newton_jacobian(&self) -> Option<Eval> {
        match self.branch {
            CatenaryBranch::General | CatenaryBranch::Series => {
                let [j11, j12, j22] = self.jacobian;
                let series = self.branch == CatenaryBranch::Series;
                Some(Eval { f1: 0.0, f2: 0.0, j11, j12, j22, det_base: 0.0, dd: 0.0, beta: 0.0, series })
            }
            _ => None,
        }
    }

    /// First-order prediction of (H, V) for a nearby input, N, to warm-start its solve:
    /// (H, V) + J^-1 [(dl, dh) - dF/dL dL] with the J^-1 kept from this solve (no evaluation
    /// of the catenary). The prediction error is second order in the change of geometry, so
    /// Newton typically needs one step less than from the plain previous (H, V). Falls back to
    /// [`CatenarySolution::warm_start`] when W or EA changed, and returns None for the analytic
    /// branches. H is kept >= 0.1 of its previous value.
    #[inline]
    pub fn predict_warm_start(&self, next: &CatenaryInput) -> Option<(f64, f64)> {
        self.newton_jacobian()?;
        let (hh, v) = (self.horizontal_tension, self.vertical_tension_b);
        let inp = &self.input;
        if next.weight != inp.weight || next.ea != inp.ea {
            return Some((hh, v));
        }
        let (pred, pv) = self.first_order_prediction(next);
        if pred.is_finite() && pv.is_finite() { Some((pred, pv)) } else { Some((hh, v)) }
    }

    /// The prediction of [`CatenarySolution::predict_warm_start`] for the same line (W and EA
    /// unchanged), of a Newton solution, without its checks: H is kept >= 0.1 of its previous
    /// value; non-finite (NaN or infinite) when the change overflows.
    #[inline(always)]
    fn first_order_prediction(&self, next: &CatenaryInput) -> (f64, f64) {
        let (hh, v) = (self.horizontal_tension, self.vertical_tension_b);
        let inp = &self.input;
        let dlen = (next.length - inp.length) * self.length_rate;
        let r1 = next.span - inp.span - hh * dlen;
        let r2 = next.height - inp.height - self.vertical_force_a * dlen;
        let [k11, k12, k22] = self.stiffness;
        let dh = k11 * r1 + k12 * r2;
        let dv = k12 * r1 + k22 * r2;
        // NaN stays NaN (max2 returns its first argument then)
        (max2(hh + dh, 0.1 * hh), v + dv)
    }

    /// Tangent stiffness at B (models.md 6.3): K_B = J^-1 in plane, k_t = H/l laterally.
    ///
    /// Analytic branches: straight bar K = (EA/L) e e^T + (T/chord)(I - e e^T) for the weightless-taut
    /// and fallback branches (zero when slack); vertical lines get k_ll = k_t = 1/(L/EA + INT ds/T)
    /// (pendulum string, zero when slack), k_hh = EA/L (taut) or |W|/(2 (1 + |W| L/(2 EA))) (slack).
    pub fn tangent_stiffness(&self) -> TangentStiffness {
        let inp = &self.input;
        if self.newton_jacobian().is_some() {
            let [k11, k12, k22] = self.stiffness;
            let lateral = if inp.span > 0.0 { self.horizontal_tension / inp.span } else { 0.0 };
            return TangentStiffness { in_plane: [[k11, k12], [k12, k22]], lateral };
        }
        match self.branch {
            CatenaryBranch::VerticalTaut => {
                let va = self.vertical_force_a;
                let w = inp.weight;
                let int_inv_t = if va == 0.0 {
                    f64::INFINITY
                } else if w != 0.0 {
                    va.signum() * (w * inp.length / va).ln_1p() / w
                } else {
                    inp.length / va.abs()
                };
                let k_ll = 1.0 / (inp.length / inp.ea + int_inv_t);
                TangentStiffness { in_plane: [[k_ll, 0.0], [0.0, inp.ea / inp.length]], lateral: k_ll }
            }
            CatenaryBranch::VerticalSlack => {
                let aw = inp.weight.abs();
                let k = 1.0 + aw * inp.length / (2.0 * inp.ea);
                TangentStiffness { in_plane: [[0.0, 0.0], [0.0, aw / (2.0 * k)]], lateral: 0.0 }
            }
            _ => {
                let chord = inp.chord();
                if chord <= inp.length || chord <= 0.0 {
                    return TangentStiffness { in_plane: [[0.0; 2]; 2], lateral: 0.0 };
                }
                let t = inp.ea * (chord / inp.length - 1.0);
                let (el, eh) = (inp.span / chord, inp.height / chord);
                let ka = inp.ea / inp.length;
                let kg = t / chord;
                TangentStiffness {
                    in_plane: [
                        [ka * el * el + kg * (1.0 - el * el), (ka - kg) * el * eh],
                        [(ka - kg) * el * eh, ka * eh * eh + kg * (1.0 - eh * eh)],
                    ],
                    lateral: kg,
                }
            }
        }
    }

    /// Winch sensitivity d(H, V)/dL, N/m (models.md 6.3): -J^-1 dF/dL with dF1/dL = H/EA + 1/S_b and
    /// dF2/dL = V_A/EA + b/S_b (b = V_A/H). Analytic derivatives for the other branches.
    pub fn length_sensitivity(&self) -> [f64; 2] {
        let inp = &self.input;
        let (len, w, ea) = (inp.length, inp.weight, inp.ea);
        if self.newton_jacobian().is_some() {
            // dF/dL = (H/EA + 1/S_b, V_A/EA + b/S_b) = (H, V_A) (1/EA + 1/T_A)
            let g1 = self.horizontal_tension * self.length_rate;
            let g2 = self.vertical_force_a * self.length_rate;
            let [k11, k12, k22] = self.stiffness;
            return [-(k11 * g1 + k12 * g2), -(k12 * g1 + k22 * g2)];
        }
        match self.branch {
            CatenaryBranch::VerticalTaut => {
                let h = inp.height;
                let dva = -h.signum() * h.abs() * ea / (len * len) - 0.5 * w;
                [0.0, dva + w]
            }
            CatenaryBranch::VerticalSlack => {
                let aw = w.abs();
                let k = 1.0 + aw * len / (2.0 * ea);
                let dlb = 0.5 - 0.5 * w.signum() * inp.height / (k * k) * aw / (2.0 * ea);
                [0.0, w * dlb]
            }
            CatenaryBranch::WeightlessSlack => [0.0, 0.5 * w],
            _ => {
                let chord = inp.chord();
                if chord <= len || chord <= 0.0 {
                    return [0.0, 0.5 * w];
                }
                let dt = -ea * chord / (len * len);
                [dt * inp.span / chord, dt * inp.height / chord + 0.5 * w]
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    /// 80 mm HMPE (models.md 8.3).
    const W_AIR: f64 = 31.1;
    const W_WATER: f64 = -1.60;
    const EA_HMPE: f64 = 2.265e8;

    fn inp(span: f64, height: f64, length: f64, weight: f64, ea: f64) -> CatenaryInput {
        CatenaryInput { span, height, length, weight, ea }
    }

    fn solve_ok(i: &CatenaryInput) -> CatenarySolution {
        solve(i, None).expect("valid input")
    }

    use crate::towline::random_cases::{SplitMix64 as Rng, property_case as random_case};

    /// Independent residual of eq. 2: asinh(a) - asinh(b) = asinh(a S_b - b S_a) (std asinh),
    /// written as delta (a+b)/(a S_b + b S_a) when a and b have the same sign.
    fn residual_ref(i: &CatenaryInput, hh: f64, v: f64) -> [f64; 2] {
        let (len, w, ea) = (i.length, i.weight, i.ea);
        let delta = w * len / hh;
        let a = v / hh;
        let b = (v - w * len) / hh;
        let sa = (1.0 + a * a).sqrt();
        let sb = (1.0 + b * b).sqrt();
        let cat1 = if a * b > 0.0 {
            let g = (a + b) / (a * sb + b * sa);
            let x = delta * g;
            if x == 0.0 { len * g } else { len * x.asinh() / delta }
        } else {
            let x = a * sb - b * sa;
            if delta == 0.0 { len } else { len * x.asinh() / delta }
        };
        let f1 = hh * len / ea + cat1 - i.span;
        let f2 = (v * len - 0.5 * w * len * len) / ea + len * (a + b) / (sa + sb) - i.height;
        [f1, f2]
    }

    fn rel(a: f64, b: f64, scale: f64) -> f64 {
        (a - b).abs() / scale
    }

    fn jac_fd(i: &CatenaryInput, hh: f64, v: f64) -> [[f64; 2]; 2] {
        let dh = 1e-5 * hh;
        let dv = 1e-5 * hh.max(v.abs());
        let fp = residual(i, hh + dh, v);
        let fm = residual(i, hh - dh, v);
        let gp = residual(i, hh, v + dv);
        let gm = residual(i, hh, v - dv);
        [[(fp[0] - fm[0]) / (2.0 * dh), (gp[0] - gm[0]) / (2.0 * dv)], [(fp[1] - fm[1]) / (2.0 * dh), (gp[1] - gm[1]) / (2.0 * dv)]]
    }

    /// (case, H, V) points that cover both evaluation branches and both signs of W.
    fn eval_points() -> Vec<(CatenaryInput, f64, f64)> {
        let mut pts = Vec::new();
        for &(w, hh, v) in &[
            (W_AIR, 3000.0, 1500.0),
            (W_AIR, 800.0, 3500.0),
            (W_AIR, 5e5, 1e5),
            (W_AIR, 5e5, -2e5),
            (W_WATER, 2000.0, -300.0),
            (W_WATER, 300.0, 50.0),
            (-200.0, 1e4, 2e4),
            (W_AIR, 1e8, 3e7),
            (0.0, 1e5, 2e4),
        ] {
            pts.push((inp(80.0, -5.0, 100.0, w, EA_HMPE), hh, v));
        }
        pts
    }

    #[test]
    fn jacobian_matches_central_differences() {
        let mut branches = (0, 0);
        for (i, hh, v) in eval_points() {
            let j = jacobian(&i, hh, v);
            let fd = jac_fd(&i, hh, v);
            let scale = j.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
            for r in 0..2 {
                for c in 0..2 {
                    let e = rel(j[r][c], fd[r][c], scale);
                    assert!(e < 1e-6, "J[{r}][{c}] {} vs fd {} (rel {e:e}) at {i:?} H={hh} V={v}", j[r][c], fd[r][c]);
                }
            }
            // SPD, eigenvalues >= L/EA
            let l_ea = i.length / i.ea;
            let tr = j[0][0] + j[1][1];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            let lam_min = 0.5 * (tr - (tr * tr - 4.0 * det).max(0.0).sqrt());
            assert!(lam_min >= l_ea * (1.0 - 1e-9), "lambda_min {lam_min} < L/EA {l_ea}");
            if eval(&Line::new(&i), hh, v).series {
                branches.1 += 1;
            } else {
                branches.0 += 1;
            }
        }
        assert!(branches.0 >= 3 && branches.1 >= 2, "both branches covered: {branches:?}");
    }

    #[test]
    fn merit_gradient_is_residual() {
        for (i, hh, v) in eval_points() {
            let f = residual(&i, hh, v);
            let dh = 1e-4 * hh;
            let dv = 1e-4 * hh.max(v.abs());
            let gh = (merit(&i, hh + dh, v) - merit(&i, hh - dh, v)) / (2.0 * dh);
            let gv = (merit(&i, hh, v + dv) - merit(&i, hh, v - dv)) / (2.0 * dv);
            let scale = f[0].abs().max(f[1].abs()).max(1e-3 * i.length);
            assert!(rel(gh, f[0], scale) < 1e-6, "dPhi/dH {gh} vs F1 {} at H={hh} V={v} W={}", f[0], i.weight);
            assert!(rel(gv, f[1], scale) < 1e-6, "dPhi/dV {gv} vs F2 {} at H={hh} V={v} W={}", f[1], i.weight);
        }
    }

    #[test]
    fn series_and_direct_forms_agree_at_switch() {
        // |W L / H| = 1e-3 on both sides of the switch.
        for &(w, m) in &[(W_AIR, 0.0), (W_AIR, 0.4), (W_AIR, -3.0), (W_WATER, 0.2), (W_WATER, 25.0)] {
            let i = inp(95.0, 10.0, 100.0, w, EA_HMPE);
            let p = Line::new(&i);
            let hh = (w * i.length).abs() / SERIES_DELTA;
            let v = m * hh + 0.5 * w * i.length;
            let lo = eval(&p, hh * (1.0 + 1e-12), v);
            let hi = eval(&p, hh * (1.0 - 1e-12), v);
            assert!(lo.series && !hi.series);
            let fs = [lo.f1 + i.span, lo.f2 + i.height];
            let fd = [hi.f1 + i.span, hi.f2 + i.height];
            let jscale = lo.j11.abs().max(lo.j22.abs());
            for k in 0..2 {
                assert!(rel(fs[k], fd[k], i.length) < 1e-12, "F{k}: series {} direct {}", fs[k], fd[k]);
            }
            assert!(rel(lo.j11, hi.j11, jscale) < 1e-9, "J11 {} {}", lo.j11, hi.j11);
            assert!(rel(lo.j12, hi.j12, jscale) < 1e-9, "J12 {} {}", lo.j12, hi.j12);
            assert!(rel(lo.j22, hi.j22, jscale) < 1e-9, "J22 {} {}", lo.j22, hi.j22);
            // and both agree with the independent reference
            let fr = residual_ref(&i, hh, v);
            assert!(rel(lo.f1, fr[0], i.length) < 1e-12 && rel(lo.f2, fr[1], i.length) < 1e-12);
        }
    }

    #[test]
    fn residual_at_solution_below_tolerance() {
        let cases = [
            inp(95.0, 0.0, 100.0, W_AIR, EA_HMPE),
            inp(79.0, -8.0, 80.0, W_AIR, EA_HMPE),
            inp(80.2, -8.0, 80.0, W_AIR, EA_HMPE),
            inp(60.0, -12.0, 80.0, W_WATER, EA_HMPE),
            inp(30.0, 20.0, 100.0, 500.0, 1e6),
            inp(250.0, -100.0, 300.0, -400.0, 1e10),
        ];
        for i in cases {
            let s = solve_ok(&i);
            assert!(s.converged && !s.is_fallback());
            assert!(matches!(s.branch, CatenaryBranch::General | CatenaryBranch::Series));
            let r = residual_ref(&i, s.horizontal_tension, s.vertical_tension_b);
            let tol = i.tolerance();
            assert!(r[0].abs() < tol && r[1].abs() < tol, "{i:?}: residual {r:?}");
            assert!(s.residual < tol);
            assert!((s.vertical_force_a - (s.vertical_tension_b - i.weight * i.length)).abs() < 1e-9 * s.tension_b.max(1.0));
        }
    }

    #[test]
    fn weightless_limit_is_straight_bar() {
        let (l, h, len): (f64, f64, f64) = (96.0, -30.0, 100.0);
        let chord = (l * l + h * h).sqrt();
        let t_bar = EA_HMPE * (chord / len - 1.0);
        let (cos_t, sin_t) = (l / chord, h / chord);
        for w in [1e-3, -1e-3, 0.0] {
            let i = inp(l, h, len, w, EA_HMPE);
            let s = solve_ok(&i);
            if w == 0.0 {
                assert_eq!(s.branch, CatenaryBranch::WeightlessTaut);
            } else {
                assert_eq!(s.branch, CatenaryBranch::Series);
            }
            assert!(rel(s.horizontal_tension, t_bar * cos_t, t_bar) < 1e-6, "H {} vs {}", s.horizontal_tension, t_bar * cos_t);
            assert!(rel(s.vertical_tension_b, t_bar * sin_t + 0.5 * w * len, t_bar) < 1e-6);
            assert!(rel(s.tension_b, t_bar, t_bar) < 1e-6);
        }
        // slack and weightless: no tension
        let s = solve_ok(&inp(90.0, 10.0, 100.0, 0.0, EA_HMPE));
        assert_eq!(s.branch, CatenaryBranch::WeightlessSlack);
        assert_eq!(s.tension_b, 0.0);
        assert_eq!(s.tension_a, 0.0);
    }

    #[test]
    fn inextensible_limit_matches_closed_form() {
        for &(l, h, w) in &[(90.0, 0.0, W_AIR), (70.0, 20.0, W_AIR), (60.0, -25.0, 200.0), (85.0, 10.0, W_WATER)] {
            let len = 100.0;
            let i = inp(l, h, len, w, 1e14);
            let s = solve_ok(&i);
            let hh = s.horizontal_tension;
            let lam = w * l / (2.0 * hh);
            // L^2 - h^2 = (2H/W)^2 sinh^2(W l/(2H))
            let lhs = len * len - h * h;
            let rhs = (2.0 * hh / w * lam.sinh()).powi(2);
            assert!(rel(lhs, rhs, len * len) < 1e-8, "{lhs} vs {rhs}");
            // V + V_A = W h coth(W l/(2H))
            let vs = s.vertical_tension_b + s.vertical_force_a;
            assert!(rel(vs, w * h / lam.tanh(), hh.max(w.abs() * len)) < 1e-8);
        }
    }

    #[test]
    fn symmetric_ends_give_opposite_vertical_forces() {
        for w in [W_AIR, W_WATER, 300.0] {
            for l in [60.0, 95.0, 99.99, 100.3] {
                let s = solve_ok(&inp(l, 0.0, 100.0, w, EA_HMPE));
                let scale = s.tension_b.max(1.0);
                assert!(rel(s.vertical_force_a, -s.vertical_tension_b, scale) < 1e-10, "{s:?}");
            }
        }
    }

    #[test]
    fn mirror_swapping_ends() {
        let mut rng = Rng(7);
        for _ in 0..200 {
            let i = random_case(&mut rng);
            let m = CatenaryInput { height: -i.height, ..i };
            let s = solve_ok(&i);
            let t = solve_ok(&m);
            let scale = s.tension_a.max(s.tension_b).max(1.0);
            assert!(rel(s.horizontal_tension, t.horizontal_tension, scale) < 1e-8);
            assert!(rel(t.vertical_force_a, -s.vertical_tension_b, scale) < 1e-8, "{s:?} {t:?}");
            assert!(rel(t.vertical_tension_b, -s.vertical_force_a, scale) < 1e-8, "{s:?} {t:?}");
        }
    }

    #[test]
    fn continuous_through_chord_equal_length() {
        for (w, ea) in [(W_AIR, EA_HMPE), (W_WATER, EA_HMPE), (100.0, 1e10)] {
            let (len, h) = (100.0, -5.0);
            let at = |chord: f64| {
                let l = (chord * chord - h * h).sqrt();
                solve_ok(&inp(l, h, len, w, ea))
            };
            let eps = 1e-7 * len;
            let s0 = at(len);
            let sm = at(len - eps);
            let sp = at(len + eps);
            // the local slope from the tangent stiffness bounds the jump
            let k = s0.tangent_stiffness().in_plane;
            let kmax = k.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
            for (a, b) in [(sm, s0), (s0, sp)] {
                assert!((a.horizontal_tension - b.horizontal_tension).abs() <= 2.0 * kmax * eps);
                assert!((a.vertical_tension_b - b.vertical_tension_b).abs() <= 2.0 * kmax * eps);
            }
            assert!(sm.horizontal_tension < s0.horizontal_tension && s0.horizontal_tension < sp.horizontal_tension);
            // the derivative (tangent stiffness) is continuous too: its jump across chord = L
            // shrinks in proportion to the interval (a kink would leave a finite jump)
            let jump = |e: f64| {
                let km = at(len - e).tangent_stiffness().in_plane;
                let kp = at(len + e).tangent_stiffness().in_plane;
                (km[0][0] - kp[0][0]).abs().max((km[1][1] - kp[1][1]).abs())
            };
            let (j1, j2) = (jump(1e-7 * len), jump(1e-8 * len));
            assert!(j1 < 0.1 * kmax, "K jumps at chord = L: {j1} vs {kmax}");
            assert!(j2 < 0.2 * j1, "K not continuous at chord = L: jumps {j1} and {j2}");
        }
    }

    #[test]
    fn vertical_branch_continuous_with_general_solver() {
        for &(h, len, w) in &[
            (50.0_f64, 100.0, W_AIR),
            (-50.0, 100.0, W_AIR),
            (50.0, 100.0, W_WATER),
            (-70.0, 100.0, -200.0),
            (100.5, 100.0, W_AIR),
            (-100.5, 100.0, W_AIR),
            (100.5, 100.0, W_WATER),
            (-100.2, 100.0, -300.0),
        ] {
            let vert = solve_ok(&inp(0.999e-6 * h.abs(), h, len, w, EA_HMPE));
            let gen_ = solve_ok(&inp(1.001e-6 * h.abs(), h, len, w, EA_HMPE));
            assert!(matches!(vert.branch, CatenaryBranch::VerticalSlack | CatenaryBranch::VerticalTaut));
            assert!(matches!(gen_.branch, CatenaryBranch::General | CatenaryBranch::Series), "{gen_:?}");
            let scale = vert.tension_a.max(vert.tension_b).max(w.abs() * len);
            assert!(rel(vert.vertical_tension_b, gen_.vertical_tension_b, scale) < 1e-5, "{vert:?}\n{gen_:?}");
            assert!(rel(vert.vertical_force_a, gen_.vertical_force_a, scale) < 1e-5);
            assert!(gen_.horizontal_tension < 1e-4 * scale);
        }
    }

    #[test]
    fn vertical_slack_force_on_a_points_down_for_sinking_line() {
        let s = solve_ok(&inp(0.0, 20.0, 100.0, W_AIR, EA_HMPE));
        assert_eq!(s.branch, CatenaryBranch::VerticalSlack);
        assert!(s.vertical_force_a < 0.0 && s.vertical_tension_b > 0.0);
        assert!(rel(s.vertical_tension_b - s.vertical_force_a, W_AIR * 100.0, 1.0) < 1e-9);
        // B higher: longer leg at B
        assert!(s.vertical_tension_b > -s.vertical_force_a);
    }

    #[test]
    fn stiffness_and_length_sensitivity_match_finite_differences() {
        let cases = [
            inp(90.0, -8.0, 100.0, W_AIR, EA_HMPE),
            inp(100.2, -8.0, 100.0, W_AIR, EA_HMPE),
            inp(70.0, 15.0, 100.0, W_WATER, EA_HMPE),
            inp(40.0, 30.0, 100.0, 300.0, 1e7),
        ];
        for i in cases {
            let s = solve_ok(&i);
            let k = s.tangent_stiffness();
            let dl = 1e-6 * i.length;
            let f = |j: CatenaryInput| {
                let t = solve_ok(&j);
                [t.horizontal_tension, t.vertical_tension_b]
            };
            let pl = f(CatenaryInput { span: i.span + dl, ..i });
            let ml = f(CatenaryInput { span: i.span - dl, ..i });
            let ph = f(CatenaryInput { height: i.height + dl, ..i });
            let mh = f(CatenaryInput { height: i.height - dl, ..i });
            let fd = [
                [(pl[0] - ml[0]) / (2.0 * dl), (ph[0] - mh[0]) / (2.0 * dl)],
                [(pl[1] - ml[1]) / (2.0 * dl), (ph[1] - mh[1]) / (2.0 * dl)],
            ];
            let scale = k.in_plane.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
            for r in 0..2 {
                for c in 0..2 {
                    assert!(rel(k.in_plane[r][c], fd[r][c], scale) < 1e-4, "K[{r}][{c}] {} vs {} for {i:?}", k.in_plane[r][c], fd[r][c]);
                }
            }
            assert!(rel(k.lateral, s.horizontal_tension / i.span, 1.0) < 1e-12);
            let pl = f(CatenaryInput { length: i.length + dl, ..i });
            let ml = f(CatenaryInput { length: i.length - dl, ..i });
            let sens = s.length_sensitivity();
            let sc = sens[0].abs().max(sens[1].abs());
            for c in 0..2 {
                let fdv = (pl[c] - ml[c]) / (2.0 * dl);
                assert!(rel(sens[c], fdv, sc) < 1e-4, "dL sens {c}: {} vs {fdv}", sens[c]);
            }
        }
    }

    #[test]
    fn analytic_branch_stiffness_matches_finite_differences() {
        // vertical taut (h > L) and weightless taut: vertical derivatives by finite differences
        for i in [
            inp(0.0, 101.0, 100.0, W_AIR, EA_HMPE),
            inp(0.0, -101.0, 100.0, W_WATER, EA_HMPE),
            inp(0.0, 50.0, 100.0, W_AIR, EA_HMPE),
            inp(80.0, 61.0, 100.0, 0.0, EA_HMPE),
        ] {
            let s = solve_ok(&i);
            let k = s.tangent_stiffness();
            let d = 1e-6;
            let vp = solve_ok(&CatenaryInput { height: i.height + d, ..i }).vertical_tension_b;
            let vm = solve_ok(&CatenaryInput { height: i.height - d, ..i }).vertical_tension_b;
            let fd = (vp - vm) / (2.0 * d);
            assert!(rel(k.in_plane[1][1], fd, fd.abs().max(1.0)) < 1e-5, "{:?}: k_hh {} vs {fd}", s.branch, k.in_plane[1][1]);
            let lp = solve_ok(&CatenaryInput { length: i.length + d, ..i }).vertical_tension_b;
            let lm = solve_ok(&CatenaryInput { length: i.length - d, ..i }).vertical_tension_b;
            let fdl = (lp - lm) / (2.0 * d);
            let sens = s.length_sensitivity();
            assert!(rel(sens[1], fdl, fdl.abs().max(1.0)) < 1e-5, "{:?}: dV/dL {} vs {fdl}", s.branch, sens[1]);
        }
        // vertical taut lateral stiffness against the general solver just off vertical
        let i = inp(1e-3, 101.0, 100.0, W_AIR, EA_HMPE);
        let gen_ = solve_ok(&i);
        let vert = solve_ok(&CatenaryInput { span: 0.0, ..i });
        assert_eq!(vert.branch, CatenaryBranch::VerticalTaut);
        let k = vert.tangent_stiffness();
        assert!(
            rel(k.lateral, gen_.horizontal_tension / i.span, k.lateral) < 1e-4,
            "{} vs {}",
            k.lateral,
            gen_.horizontal_tension / i.span
        );
    }

    #[test]
    fn prediction_error_is_second_order() {
        let i = inp(79.0, -8.0, 80.0, W_AIR, EA_HMPE);
        let s = solve_ok(&i);
        let mut errs = Vec::new();
        for d in [0.04, 0.02] {
            let next = CatenaryInput { span: i.span + d, height: i.height - 0.5 * d, length: i.length - 0.3 * d, ..i };
            let exact = solve_ok(&next);
            let (ph, pv) = s.predict_warm_start(&next).unwrap();
            let e_pred = (ph - exact.horizontal_tension).abs() + (pv - exact.vertical_tension_b).abs();
            let e_prev = (s.horizontal_tension - exact.horizontal_tension).abs() + (s.vertical_tension_b - exact.vertical_tension_b).abs();
            assert!(e_pred < 0.1 * e_prev, "prediction {e_pred} vs previous {e_prev}");
            errs.push(e_pred);
        }
        // halving the step divides the prediction error by about four
        assert!(errs[1] < 0.35 * errs[0] && errs[1] > 0.15 * errs[0], "{errs:?}");
        assert_eq!(solve_ok(&inp(0.0, 30.0, 80.0, W_AIR, EA_HMPE)).predict_warm_start(&i), None);
    }

    #[test]
    fn shape_ends_and_tension_along_line() {
        for i in [
            inp(95.0, 0.0, 100.0, W_AIR, EA_HMPE),
            inp(80.3, -8.0, 80.0, W_AIR, EA_HMPE),
            inp(60.0, 12.0, 80.0, W_WATER, EA_HMPE),
            inp(0.0, 30.0, 80.0, W_AIR, EA_HMPE),
            inp(0.0, -81.0, 80.0, W_AIR, EA_HMPE),
            inp(70.0, -30.0, 80.0, 1e-3, EA_HMPE),
        ] {
            let s = solve_ok(&i);
            let mut pts = [(0.0, 0.0); 33];
            s.sample_shape(&mut pts);
            let end = pts[32];
            let tol = 1e-8 * i.length;
            assert!(pts[0].0.abs() < tol && pts[0].1.abs() < tol);
            assert!(
                (end.0 - i.span).abs() < tol && (end.1 - i.height).abs() < tol,
                "{:?}: end {end:?} vs ({}, {})",
                s.branch,
                i.span,
                i.height
            );
            // segment lengths add up to the stretched length
            let stretched: f64 = pts.windows(2).map(|p| ((p[1].0 - p[0].0).powi(2) + (p[1].1 - p[0].1).powi(2)).sqrt()).sum();
            assert!(stretched <= i.length * 1.05 && stretched >= i.chord() * (1.0 - 1e-9));
            assert!(rel(s.tension_at(0.0), s.tension_a, s.tension_a.max(1.0)) < 1e-12);
            assert!(rel(s.tension_at(i.length), s.tension_b, s.tension_b.max(1.0)) < 1e-12);
        }
        // sagging line in air: the lowest point is below both ends
        let s = solve_ok(&inp(95.0, 0.0, 100.0, W_AIR, EA_HMPE));
        assert!(s.shape_point(50.0).1 < -5.0);
    }

    #[test]
    fn bad_input_is_an_error() {
        let ok = inp(80.0, -5.0, 100.0, W_AIR, EA_HMPE);
        let bad = [
            (CatenaryInput { length: 0.0, ..ok }, "length"),
            (CatenaryInput { length: -1.0, ..ok }, "length"),
            (CatenaryInput { ea: -1.0, ..ok }, "ea"),
            (CatenaryInput { ea: 0.0, ..ok }, "ea"),
            (CatenaryInput { span: -1.0, ..ok }, "span"),
            (CatenaryInput { span: f64::NAN, ..ok }, "span"),
            (CatenaryInput { height: f64::INFINITY, ..ok }, "height"),
            (CatenaryInput { weight: f64::NAN, ..ok }, "weight"),
            (CatenaryInput { length: f64::NAN, ..ok }, "length"),
        ];
        for (i, field) in bad {
            match solve(&i, None) {
                Err(CatenaryError::NonFinite { field: f, .. }) | Err(CatenaryError::OutOfRange { field: f, .. }) => {
                    assert_eq!(f, field)
                }
                Ok(s) => panic!("accepted {i:?}: {s:?}"),
            }
        }
        let e = solve(&CatenaryInput { ea: -1.0, ..ok }, None).unwrap_err();
        assert!(e.to_string().contains("ea") && e.to_string().contains("-1"));
        assert!(solve(&ok, Some((f64::NAN, 0.0))).is_err());
        // a zero warm start falls back to the seed
        assert!(solve(&ok, Some((0.0, 0.0))).unwrap().converged);
    }

    #[test]
    fn extreme_inputs_never_nan() {
        let mut branches = std::collections::HashMap::new();
        for &l in &[0.0, 1e-8, 1e-3, 1.0, 1e3, 1e6] {
            for &h in &[-1e6, -1.0, 0.0, 1e-9, 1.0, 1e6] {
                for &len in &[1e-6, 1.0, 1e3, 1e5] {
                    for &w in &[-1e6, -1.0, -1e-9, 0.0, 1e-3, 1.0, 1e6] {
                        for &ea in &[1e-3, 1e3, 1e9, 1e15] {
                            let i = inp(l, h, len, w, ea);
                            let s = solve(&i, None).expect("valid input");
                            for x in [s.horizontal_tension, s.vertical_tension_b, s.vertical_force_a, s.tension_a, s.tension_b, s.residual]
                            {
                                assert!(x.is_finite(), "{i:?}: {s:?}");
                            }
                            assert!(s.horizontal_tension >= 0.0);
                            if matches!(s.branch, CatenaryBranch::General | CatenaryBranch::Series) {
                                assert!(s.converged && s.residual < i.tolerance(), "{i:?}: {s:?}");
                            }
                            let k = s.tangent_stiffness();
                            assert!(k.lateral.is_finite() || s.is_fallback(), "{i:?}: {s:?} {k:?}");
                            *branches.entry(s.branch).or_insert(0) += 1;
                            // the fallback is reached only at absurd strains (EA of a few kN
                            // against MN loads), where round-off exceeds the tolerance
                            assert!(!s.is_fallback() || ea <= 1e3, "fallback for {i:?}: {s:?}");
                        }
                    }
                }
            }
        }
        eprintln!("extreme inputs: {branches:?}");
    }

    /// Perturbed neighbour of a case (one or a few time steps of relative motion).
    fn neighbour(rng: &mut Rng, i: &CatenaryInput) -> CatenaryInput {
        let d = 1e-3 * i.length;
        let height = i.height + rng.range(-d, d);
        let span = (i.span + rng.range(-d, d)).max(0.0);
        CatenaryInput { span, height, length: i.length * (1.0 + rng.range(-1e-4, 1e-4)), ..*i }
    }

    /// Newton correction J^-1 F at (H, V) from the independent residual, relative to the peak
    /// tension: the tension error to first order.
    fn tension_error(i: &CatenaryInput, s: &CatenarySolution) -> f64 {
        let f = residual_ref(i, s.horizontal_tension, s.vertical_tension_b);
        let j = jacobian(i, s.horizontal_tension, s.vertical_tension_b);
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let dh = (j[1][1] * f[0] - j[0][1] * f[1]) / det;
        let dv = (j[0][0] * f[1] - j[1][0] * f[0]) / det;
        dh.abs().max(dv.abs()) / s.max_tension()
    }

    /// The property test over `n` cases of `gen_`: cold, warm from a perturbed neighbour's solution
    /// and from its prediction, all converge with residual below tolerance and tensions within 1e-9
    /// of the peak (first-order error from the independent residual).
    fn property(label: &str, gen_: fn(&mut Rng) -> CatenaryInput, n: usize, seed: u64) {
        let mut rng = Rng(seed);
        let mut stats = [0u64; 6]; // iterations cold, warm, reseeded, series, predicted, next
        let (mut worst, mut worst_t) = (0.0_f64, 0.0_f64);
        let mut branches = std::collections::HashMap::new();
        for _ in 0..n {
            let i = gen_(&mut rng);
            let s = solve_ok(&i);
            assert!(s.converged && !s.is_fallback(), "fallback for {i:?}: {s:?}");
            *branches.entry(s.branch).or_insert(0) += 1;
            for x in [s.horizontal_tension, s.vertical_tension_b, s.vertical_force_a, s.tension_a, s.tension_b] {
                assert!(x.is_finite());
            }
            assert!(s.horizontal_tension > 0.0, "{i:?}: {s:?}");
            let tol = i.tolerance();
            let nb = neighbour(&mut rng, &i);
            if s.branch == CatenaryBranch::WeightlessTaut {
                // a taut line whose weight is negligible: the straight bar within 1e-12 of T
                let (hh, v) = straight_bar(&i);
                assert!(rel(s.horizontal_tension, hh, s.max_tension()) < 1e-15, "{s:?}");
                assert!(rel(s.vertical_tension_b, v, s.max_tension()) < 1e-15, "{s:?}");
                continue;
            }
            assert!(matches!(s.branch, CatenaryBranch::General | CatenaryBranch::Series), "{i:?}: {s:?}");
            let r = residual_ref(&i, s.horizontal_tension, s.vertical_tension_b);
            let rm = r[0].abs().max(r[1].abs());
            assert!(rm < tol, "residual {r:?} for {i:?}: {s:?}");
            worst = worst.max(rm / tol);
            let et = tension_error(&i, &s);
            assert!(et < 1e-9, "tension error {et:e} of the peak for {i:?}: {s:?}");
            worst_t = worst_t.max(et);
            stats[0] += u64::from(s.iterations);
            stats[2] += u64::from(s.reseeded);
            stats[3] += u64::from(s.branch == CatenaryBranch::Series);
            // warm start from a perturbed neighbour's solution
            let sn = solve_ok(&nb);
            let w = solve(&i, sn.warm_start()).expect("valid");
            assert!(w.converged && !w.is_fallback(), "warm fallback for {i:?}");
            let rw = residual_ref(&i, w.horizontal_tension, w.vertical_tension_b);
            assert!(rw[0].abs().max(rw[1].abs()) < tol, "warm residual {rw:?} for {i:?}");
            let ew = tension_error(&i, &w);
            assert!(ew < 1e-9, "warm tension error {ew:e} for {i:?}: {w:?}");
            // both are within 1e-9 of the peak tension of the exact solution: so of each other
            let peak = s.max_tension();
            let dh = (w.horizontal_tension - s.horizontal_tension).abs();
            let dv = (w.vertical_tension_b - s.vertical_tension_b).abs();
            assert!(dh < 2e-9 * peak && dv < 2e-9 * peak, "warm/cold differ by ({dh}, {dv}) for {i:?}: {s:?} {w:?}");
            stats[1] += u64::from(w.iterations);
            stats[2] += u64::from(w.reseeded);
            // and from the first-order prediction
            let wp = solve(&i, sn.predict_warm_start(&i)).expect("valid");
            assert!(wp.converged && !wp.is_fallback(), "predicted fallback for {i:?}");
            let rp = residual_ref(&i, wp.horizontal_tension, wp.vertical_tension_b);
            assert!(rp[0].abs().max(rp[1].abs()) < tol, "predicted residual {rp:?} for {i:?}");
            let ep = tension_error(&i, &wp);
            assert!(ep < 1e-9, "predicted tension error {ep:e} for {i:?}: {wp:?}");
            stats[4] += u64::from(wp.iterations);
            // and by solve_next from the neighbour's solution
            let wn = solve_next(&i, &sn).expect("valid");
            assert!(wn.converged && !wn.is_fallback(), "next fallback for {i:?}");
            let rn = residual_ref(&i, wn.horizontal_tension, wn.vertical_tension_b);
            assert!(rn[0].abs().max(rn[1].abs()) < tol, "next residual {rn:?} for {i:?}");
            let en = tension_error(&i, &wn);
            assert!(en < 1e-9, "next tension error {en:e} for {i:?}: {wn:?}");
            stats[5] += u64::from(wn.iterations);
        }
        eprintln!(
            "property {label}: {n} cases, mean iterations cold {:.2}, warm {:.2}, predicted {:.2}, next {:.2}, reseeded {}, series {}, worst residual/tol {worst:.2e}, worst tension error/peak {worst_t:.2e}, branches {branches:?}",
            stats[0] as f64 / n as f64,
            stats[1] as f64 / n as f64,
            stats[4] as f64 / n as f64,
            stats[5] as f64 / n as f64,
            stats[2],
            stats[3]
        );
    }

    #[test]
    fn property_random_cases_converge() {
        property("random", random_case, 100_000, 0x5EED_CA7E);
    }

    /// EA up to 1e20 N and |W| down to 1e-9 N/m (issue 16).
    #[test]
    fn property_extended_cases_converge() {
        property("extended", crate::towline::random_cases::extended_case, 100_000, 0x5EED_CA7F);
    }

    /// Stiff lines used to take the weightless-slack branch (TH = 0) once W L <= 1e-12 EA.
    #[test]
    fn stiff_slack_line_is_not_weightless() {
        for ea in [1e16, 1e18, 1e20] {
            let s = solve_ok(&inp(79.0, -6.6, 80.0, 31.13, ea));
            assert_eq!(s.branch, CatenaryBranch::General, "EA {ea:e}: {s:?}");
            assert!(rel(s.horizontal_tension, 5239.137657536909, 5239.0) < 1e-9, "EA {ea:e}: {s:?}");
        }
        // a nearly weightless slack line still hangs: its tension scales with W
        let s = solve_ok(&inp(79.0, -6.6, 80.0, 31.13e-10, 2.265e8));
        assert!(rel(s.horizontal_tension, 5239.14e-10, 5239.14e-10) < 1e-5, "{s:?}");
        // a taut line whose weight is negligible against its tension is the straight bar
        let s = solve_ok(&inp(80.0, 1.0, 80.0, 1e-9, 1e20));
        assert_eq!(s.branch, CatenaryBranch::WeightlessTaut);
    }

    #[test]
    fn seed_cube_root_is_within_two_millionths() {
        let mut rng = Rng(0xC0BE);
        for _ in 0..100_000 {
            let x = rng.log_range(1e-300, 1e300);
            let (fast, exact) = (cbrt_seed(x), x.cbrt());
            assert!((fast / exact - 1.0).abs() < 2e-6, "cbrt({x:e}) = {fast:e}, exact {exact:e}");
        }
        assert_eq!(cbrt_seed(0.0), 0.0);
        assert_eq!(cbrt_seed(-8.0), -2.0);
    }

    #[test]
    fn chained_newton_steps_at_a_solution_stay_there() {
        let input = CatenaryInput { span: 79.0, height: -6.6, length: 80.0, weight: 31.13, ea: 2.265e8 };
        let sol = solve(&input, None).unwrap();
        let (hh, v) = (sol.horizontal_tension, sol.vertical_tension_b);
        let (h1, v1) = chained_newton_steps(&input, hh, v, 1000).unwrap();
        assert!((h1 - hh).abs() <= 1e-12 * hh && (v1 - v).abs() <= 1e-12 * hh, "({h1}, {v1}) against ({hh}, {v})");
        // from 1 % off, one step: the quadratic error of Newton's method
        let (h2, _) = chained_newton_steps(&input, 1.01 * hh, v, 1).unwrap();
        assert!((h2 - hh).abs() < 1e-3 * hh && (h2 - hh).abs() > 0.0);
        assert_eq!(chained_newton_steps(&input, hh, v, 0).unwrap(), (hh, v));
        assert!(chained_newton_steps(&input, 0.0, v, 1).is_err());
        assert!(chained_newton_steps(&CatenaryInput { length: 0.0, ..input }, hh, v, 1).is_err());
    }
}
