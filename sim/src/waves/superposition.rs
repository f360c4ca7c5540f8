//! The sums of a vessel's wave-frequency motion over the wave components it answers to, the
//! inner loop of [`super::motion`]: per DOF j, with each component's response coefficients
//! (Pⱼ, Qⱼ), phase ψ and encounter frequency ω_e,
//! `x_j = Σ Pⱼ cos ψ + Qⱼ sin ψ`, `ẋ_j = Σ ω_e (Qⱼ cos ψ − Pⱼ sin ψ)`, `ẍ_j = −Σ ω_e² x_jᵢ`.
//!
//! The components are held as columns (one array per quantity) of [`LANES`] components an entry,
//! padded with silent components (P = Q = 0), and each sum is accumulated in [`LANES`] partial
//! sums added in a fixed order at the end, so the loops vectorise and the result is the same on
//! every run. The phases advance by rotation: (sin, cos) of ψ + ω_e dt/2 from those of ψ and of the
//! half-step angle, whose series needs no division.

use wide::{CmpLt, f64x4};

use super::field::WaveComponent;
use super::motion::{ComponentResponse, DOF};

/// Partial sums per quantity (the vector width the loops are written for).
pub const LANES: usize = 4;

/// The displacement, velocity and acceleration sums of one instant: `[x; DOF] ++ [ẋ; DOF] ++ [ẍ; DOF]`.
pub type MotionSums = [f64; 3 * DOF];

/// [`LANES`] components' values of one quantity.
type Lane = f64x4;

/// The active components of a vessel, column by column, [`LANES`] components to an entry.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Columns {
    /// Each held component's index in the wave field (`usize::MAX` for the padding).
    indices: Vec<usize>,
    omega: Vec<Lane>,
    kx: Vec<Lane>,
    ky: Vec<Lane>,
    p: [Vec<Lane>; DOF],
    q: [Vec<Lane>; DOF],
    /// sin ψ and cos ψ at the end of the last step.
    sin: Vec<Lane>,
    cos: Vec<Lane>,
    /// Scratch of one step: per entry the factors of two instants' sums.
    factors: Vec<[StageFactors; 2]>,
    /// Per DOF, whether every P is zero (surge and sway: X = Q sin ψ), so its sums skip them
    /// (the same bits: 0·f + y = y).
    p_zero: [bool; DOF],
    /// Whether the accelerations are summed (a vessel moved kinematically uses none; they are
    /// left at zero).
    accelerations: bool,
}

/// The factors one instant's sums need of an entry's phases, for the kernel [`stage_sums`]:
/// x = P·cos + Q·sin, ẋ = P·(−ω_e sin) + Q·(ω_e cos), ẍ = −(P·(ω_e² cos) + Q·(ω_e² sin)).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct StageFactors {
    cos: Lane,
    sin: Lane,
    minus_we_sin: Lane,
    we_cos: Lane,
    minus_we2_cos: Lane,
    minus_we2_sin: Lane,
}

impl StageFactors {
    fn of(we: Lane, sin: Lane, cos: Lane) -> Self {
        let we2 = we * we;
        Self { cos, sin, minus_we_sin: -(we * sin), we_cos: we * cos, minus_we2_cos: -(we2 * cos), minus_we2_sin: -(we2 * sin) }
    }
}

/// One active component: its wave (ω, k_x, k_y), response and phase now.
pub struct ActiveComponent<'a> {
    /// Its index in the wave field.
    pub index: usize,
    /// Wave frequency [rad/s].
    pub omega: f64,
    /// Wave-number vector, NED [rad/m].
    pub kx: f64,
    /// Wave-number vector, NED [rad/m].
    pub ky: f64,
    /// The vessel's response to it.
    pub response: &'a ComponentResponse,
    /// Its phase ψ at the vessel now [rad].
    pub phase: f64,
}

impl Columns {
    /// The columns of `components`, padded with silent components to a multiple of [`LANES`].
    pub fn new<'a>(components: impl Iterator<Item = ActiveComponent<'a>>, accelerations: bool) -> Self {
        let mut c = Self { accelerations, ..Self::default() };
        for (i, a) in components.enumerate() {
            let (entry, lane) = (i / LANES, i % LANES);
            if lane == 0 {
                c.grow();
            }
            c.indices[i] = a.index;
            let set = |v: &mut Vec<Lane>, x: f64| v[entry].as_array_mut()[lane] = x;
            set(&mut c.omega, a.omega);
            set(&mut c.kx, a.kx);
            set(&mut c.ky, a.ky);
            for (j, (p, q)) in a.response.pq.iter().enumerate() {
                set(&mut c.p[j], *p);
                set(&mut c.q[j], *q);
            }
            let (s, co) = a.phase.sin_cos();
            set(&mut c.sin, s);
            set(&mut c.cos, co);
        }
        c.p_zero = std::array::from_fn(|j| c.p[j].iter().all(|p| p.to_array() == [0.0; LANES]));
        c
    }

    /// One more entry of silent components (no response, phase 0).
    fn grow(&mut self) {
        self.indices.extend([usize::MAX; LANES]);
        for v in [&mut self.omega, &mut self.kx, &mut self.ky, &mut self.sin] {
            v.push(f64x4::ZERO);
        }
        for v in self.p.iter_mut().chain(self.q.iter_mut()) {
            v.push(f64x4::ZERO);
        }
        self.cos.push(f64x4::ONE);
        self.factors.push([StageFactors::default(); 2]);
    }

    /// Sets the phases to those of the wave field's `components` at the point (`x`, `y`) of the
    /// NED frame [m] at `t` [s].
    pub fn anchor(&mut self, components: &[WaveComponent], x: f64, y: f64, t: f64) {
        for (i, &index) in self.indices.iter().enumerate() {
            let Some(c) = components.get(index) else { continue };
            let (s, co) = c.phase_at(x, y, t).sin_cos();
            self.sin[i / LANES].as_array_mut()[i % LANES] = s;
            self.cos[i / LANES].as_array_mut()[i % LANES] = co;
        }
    }

    /// ω_e of entry `i` for a vessel moving at `(vn, ve)` over the ground [m/s].
    fn encounter(&self, i: usize, vn: f64, ve: f64) -> Lane {
        self.omega[i] - (self.kx[i] * vn + self.ky[i] * ve)
    }

    /// The sums at the phases held (the last step's end), with the encounter frequencies of a
    /// vessel moving at `(vn, ve)` over the ground [m/s].
    pub fn sums_now(&mut self, vn: f64, ve: f64) -> MotionSums {
        for i in 0..self.omega.len() {
            self.factors[i][0] = StageFactors::of(self.encounter(i, vn, ve), self.sin[i], self.cos[i]);
        }
        self.stage_sums(1)[0]
    }

    /// Advances the phases by a step `dt` at the encounter frequencies of a vessel moving at
    /// `(vn, ve)` over the ground [m/s], and returns the sums at the half step and at its end.
    pub fn advance(&mut self, vn: f64, ve: f64, dt: f64) -> [MotionSums; 2] {
        let waves = self.omega.iter().zip(&self.kx).zip(&self.ky);
        let phases = self.sin.iter_mut().zip(self.cos.iter_mut());
        let half_dt = 0.5 * dt;
        for ((((&omega, &kx), &ky), (sin, cos)), factors) in waves.zip(phases).zip(self.factors.iter_mut()) {
            let we = omega - (kx * vn + ky * ve);
            let (sh, ch) = rotations(we * half_dt);
            let (s0, c0) = (*sin, *cos);
            let (s1, c1) = (s0 * ch + c0 * sh, c0 * ch - s0 * sh);
            let (s2, c2) = (s1 * ch + c1 * sh, c1 * ch - s1 * sh);
            (*sin, *cos) = (s2, c2);
            *factors = [StageFactors::of(we, s1, c1), StageFactors::of(we, s2, c2)];
        }
        self.stage_sums(2)
    }

    /// The sums of the first `instants` (1 or 2) of the two instants whose factors are held,
    /// DOF by DOF (the others left at zero).
    fn stage_sums(&self, instants: usize) -> [MotionSums; 2] {
        let mut out = [[0.0; 3 * DOF]; 2];
        for j in 0..DOF {
            for (k, o) in out.iter_mut().enumerate().take(instants) {
                let (p, q, f) = (&self.p[j], &self.q[j], &self.factors);
                [o[j], o[DOF + j], o[2 * DOF + j]] = match (self.p_zero[j], self.accelerations) {
                    (false, true) => stage_sums::<true, true>(p, q, f, k),
                    (false, false) => stage_sums::<true, false>(p, q, f, k),
                    (true, true) => stage_sums::<false, true>(p, q, f, k),
                    (true, false) => stage_sums::<false, false>(p, q, f, k),
                };
            }
        }
        out
    }
}

/// One DOF's (x, ẋ, ẍ) sums at instant `k` (0 or 1) from the response columns `p`, `q` and the
/// instants' factors, in [`LANES`] partial sums (vector lanes: multiplications and additions
/// only, no fused multiply-add, so the same on every processor) added in a fixed order; the P
/// terms only `WITH_P`, ẍ only `WITH_ACC` (else 0).
fn stage_sums<const WITH_P: bool, const WITH_ACC: bool>(p: &[Lane], q: &[Lane], factors: &[[StageFactors; 2]], k: usize) -> [f64; 3] {
    let (mut x, mut v, mut a) = (f64x4::ZERO, f64x4::ZERO, f64x4::ZERO);
    for ((&p, &q), f) in p.iter().zip(q).zip(factors) {
        let f = &f[k & 1];
        if WITH_P {
            x += p * f.cos + q * f.sin;
            v += p * f.minus_we_sin + q * f.we_cos;
            if WITH_ACC {
                a += p * f.minus_we2_cos + q * f.minus_we2_sin;
            }
        } else {
            x += q * f.sin;
            v += q * f.we_cos;
            if WITH_ACC {
                a += q * f.minus_we2_sin;
            }
        }
    }
    let total = |s: f64x4| {
        let s = s.to_array();
        (s[0] + s[1]) + (s[2] + s[3])
    };
    [total(x), total(v), total(a)]
}

/// [`rotation`] of each lane: the series in every lane, a lane beyond its range exactly.
fn rotations(th: Lane) -> (Lane, Lane) {
    let t2 = th * th;
    let one = f64x4::ONE;
    let s = th * (one - t2 * S3 * (one - t2 * S5 * (one - t2 * S7 * (one - t2 * S9 * (one - t2 * S11)))));
    let c = one - t2 * C2 * (one - t2 * C4 * (one - t2 * C6 * (one - t2 * C8 * (one - t2 * C10 * (one - t2 * C12)))));
    if th.abs().cmp_lt(f64x4::splat(SERIES_LIMIT)).all() {
        return (s, c);
    }
    let (mut s, mut c) = (s.to_array(), c.to_array());
    for (l, t) in th.to_array().into_iter().enumerate() {
        (s[l], c[l]) = rotation(t);
    }
    (f64x4::new(s), f64x4::new(c))
}

/// Reciprocals of the series' factorial ratios (multiplications, not divisions, in the loop).
const S3: f64 = 1.0 / 6.0;
const S5: f64 = 1.0 / 20.0;
const S7: f64 = 1.0 / 42.0;
const S9: f64 = 1.0 / 72.0;
const S11: f64 = 1.0 / 110.0;
const C2: f64 = 1.0 / 2.0;
const C4: f64 = 1.0 / 12.0;
const C6: f64 = 1.0 / 30.0;
const C8: f64 = 1.0 / 56.0;
const C10: f64 = 1.0 / 90.0;
const C12: f64 = 1.0 / 132.0;

/// (sin θ, cos θ) of a small angle from their series (to θ¹¹ and θ¹²: the first term left out
/// is below 3·10⁻¹⁷ of the result under 0.3 rad, where a step's phase advance lies), else exactly.
fn rotation(th: f64) -> (f64, f64) {
    if th.abs() < SERIES_LIMIT { series(th) } else { exactly(th) }
}

/// (sin θ, cos θ) from the library, out of line: the optimiser treats the trigonometric
/// intrinsics as free of effects and, inlined, would evaluate them on every call, series or not.
#[cold]
#[inline(never)]
fn exactly(th: f64) -> (f64, f64) {
    th.sin_cos()
}

/// The angle below which [`series`] is exact to round-off [rad].
const SERIES_LIMIT: f64 = 0.3;

/// The series of (sin θ, cos θ).
#[inline]
fn series(th: f64) -> (f64, f64) {
    let t2 = th * th;
    let s = th * (1.0 - t2 * S3 * (1.0 - t2 * S5 * (1.0 - t2 * S7 * (1.0 - t2 * S9 * (1.0 - t2 * S11)))));
    let c = 1.0 - t2 * C2 * (1.0 - t2 * C4 * (1.0 - t2 * C6 * (1.0 - t2 * C8 * (1.0 - t2 * C10 * (1.0 - t2 * C12)))));
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_series_rotation_is_the_sine_and_cosine() {
        for k in -300..300 {
            let th = f64::from(k) * 1e-3;
            let (s, c) = rotation(th);
            assert!((s - th.sin()).abs() < 2e-16 && (c - th.cos()).abs() < 2e-16, "{th}: {s} {c}");
        }
        let (s, c) = rotation(1.0);
        assert_eq!((s, c), 1.0f64.sin_cos());
    }

    #[test]
    fn the_lane_sums_are_the_plain_sums() {
        let n = 3 * LANES;
        let f = |i: usize, a: f64| (a * i as f64 + 0.3).sin();
        let column = |a: f64, b: f64| -> Vec<Lane> {
            (0..n / LANES).map(|e| f64x4::new(std::array::from_fn(|l| b + f(e * LANES + l, a)))).collect()
        };
        let (p, q, w, s, c) = (column(1.1, 0.0), column(2.3, 0.0), column(0.7, 1.0), column(0.9, 0.0), column(1.9, 0.0));
        let factors: Vec<[StageFactors; 2]> =
            (0..n / LANES).map(|e| [StageFactors::of(w[e], s[e], c[e]), StageFactors::of(w[e], c[e], s[e])]).collect();
        let (first, second) = (stage_sums::<true, true>(&p, &q, &factors, 0), stage_sums::<true, true>(&p, &q, &factors, 1));
        // Without P the sums are those of the Q terms alone, to the bit; without ẍ, ẍ is 0.
        let zero = vec![f64x4::ZERO; p.len()];
        assert_eq!(stage_sums::<false, true>(&zero, &q, &factors, 1), stage_sums::<true, true>(&zero, &q, &factors, 1));
        let [x, v, a] = stage_sums::<true, false>(&p, &q, &factors, 0);
        assert_eq!([x, v, a], [first[0], first[1], 0.0]);
        let at = |col: &[Lane], i: usize| col[i / LANES].to_array()[i % LANES];
        let plain = |s: &[Lane], c: &[Lane]| -> [f64; 3] {
            let x = (0..n).map(|i| at(&p, i) * at(c, i) + at(&q, i) * at(s, i)).sum();
            let v = (0..n).map(|i| at(&w, i) * (at(&q, i) * at(c, i) - at(&p, i) * at(s, i))).sum();
            let a = (0..n).map(|i| -at(&w, i).powi(2) * (at(&p, i) * at(c, i) + at(&q, i) * at(s, i))).sum();
            [x, v, a]
        };
        for (lanes, plain) in [(first, plain(&s, &c)), (second, plain(&c, &s))] {
            for (a, b) in lanes.iter().zip(plain) {
                assert!((a - b).abs() < 1e-13, "{lanes:?} against {plain:?}");
            }
        }
    }

    #[test]
    fn a_lane_beyond_the_series_is_computed_exactly() {
        let angles = [0.01f64, 0.5, -0.2, 0.0];
        let (s, c) = rotations(f64x4::new(angles));
        let (s, c) = (s.to_array(), c.to_array());
        for (l, th) in angles.into_iter().enumerate() {
            assert!((s[l] - th.sin()).abs() < 2e-16 && (c[l] - th.cos()).abs() < 2e-16);
        }
    }
}
