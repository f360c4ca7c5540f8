//! Four-quadrant Fourier series of the Wageningen B-series (Roddy, Hess & Faller 2006).
//!
//! ```text
//! CT*(beta) = s_T · SUM_{k=0..K} [ A_T(k) cos(k·beta) + B_T(k) sin(k·beta) ]
//! CQ*(beta) = s_Q · SUM_{k=0..K} [ A_Q(k) cos(k·beta) + B_Q(k) sin(k·beta) ]
//! ```
//!
//! * Source of the numbers: R. F. Roddy, D. E. Hess, W. Faller (2006), "Neural network
//!   predictions of the 4-quadrant Wageningen propeller series", NSWCCD-50-TR-2006/004
//!   (convention of van Lammeren, van Manen & Oosterveld 1969), as transcribed in the
//!   BasilioPV/ShipSIM repository (`ShipSIM/Functions.mo`, `WageningenB_4Q_Matrix`); asset
//!   `assets/propellers/bseries_4q_roddy.toml`. The second B4-70 P/D ≈ 1.0 set of that file
//!   (NTNU-MCS/MarPowSim `thrusterInit.m`, already in CT*/CQ* units) is read as well.
//! * Table scaling (`[meta]`): the `[propellers.*]` sets store 100·CT* and −1000·CQ*, so
//!   `s_T = scaling_thrust = 1/100` and `s_Q = scaling_torque = −1/1000`. The
//!   `[propellers_ct_units.*]` sets are used unscaled.
//! * Evaluation: all four sums share one Clenshaw recurrence on `cos(beta)`
//!   (`y_k = c_k + 2cos(beta)·y_{k+1} − y_{k+2}`, then `SUM c_k cos(kβ) = c_0 + cos(β)·y_1 − y_2`
//!   and `SUM c_k sin(kβ) = sin(β)·y_1`), so one evaluation costs a single `sin_cos` and
//!   about 4K multiply-adds instead of 4K trigonometric calls.
//! * P/D interpolation of the B4-70 family (models.md §5.5 step 2 and §3.6): the Fourier
//!   coefficients are interpolated linearly in P/D between the tabulated sets with Z = 4,
//!   Ae/A0 = 0.70 (keys `B4_70_5`, `B4_70_6`, `B4_70_8`, `B4_70_1`, `B4_70_12`, `B4_70_14`:
//!   P/D 0.5, 0.6, 0.8, 1.0, 1.2, 1.4). These are open propellers.

use super::bseries::ScrewGeometry;
use super::error::{PropellerError, Result};
use super::open_water::{FourQuadrantCurves, KT_PER_CT_STAR_AT_J0, wrap_beta};
use super::toml_fields as tf;
use std::f64::consts::TAU;

/// Four-quadrant Fourier series of CT* and CQ* of one propeller, in CT*/CQ* units.
#[derive(Debug, Clone, PartialEq)]
pub struct FourierSet {
    name: String,
    blades: f64,
    ear: f64,
    pd: f64,
    /// Per harmonic k: `[A_T(k), B_T(k), A_Q(k), B_Q(k)]`, already scaled to CT*/CQ*.
    coeffs: Vec<[f64; 4]>,
    kt0_check: Option<f64>,
    kq0_check: Option<f64>,
    kt0_poly: Option<f64>,
    kq0_poly: Option<f64>,
}

impl FourierSet {
    /// Builds a set from coefficient arrays already in CT*/CQ* units.
    ///
    /// All four arrays must have the same, non-zero length K + 1 (harmonics 0…K) and be
    /// finite. `geometry` (Z, Ae/A0, P/D at 0.7R) is descriptive.
    pub fn from_coefficients(name: &str, geometry: ScrewGeometry, a_t: &[f64], b_t: &[f64], a_q: &[f64], b_q: &[f64]) -> Result<Self> {
        let n = a_t.len();
        if n == 0 {
            return Err(PropellerError::Invalid { field: format!("{name}.a_t"), reason: "no harmonics".into() });
        }
        for (field, arr) in [("a_t", a_t), ("b_t", b_t), ("a_q", a_q), ("b_q", b_q)] {
            if arr.len() != n {
                return Err(PropellerError::LengthMismatch { field: format!("{name}.{field}"), expected: n, found: arr.len() });
            }
            if let Some(i) = arr.iter().position(|x| !x.is_finite()) {
                return Err(PropellerError::NonFinite { field: format!("{name}.{field}[{i}]") });
            }
        }
        let coeffs = (0..n).map(|k| [a_t[k], b_t[k], a_q[k], b_q[k]]).collect();
        Ok(Self {
            name: name.to_owned(),
            blades: geometry.blades,
            ear: geometry.ear,
            pd: geometry.pd,
            coeffs,
            kt0_check: None,
            kq0_check: None,
            kt0_poly: None,
            kq0_poly: None,
        })
    }

    /// Name of the set (its TOML key, or a description for derived sets).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Number of blades Z.
    pub fn blades(&self) -> f64 {
        self.blades
    }

    /// Expanded blade-area ratio Ae/A0.
    pub fn ear(&self) -> f64 {
        self.ear
    }

    /// Pitch ratio P/D at 0.7R.
    pub fn pd(&self) -> f64 {
        self.pd
    }

    /// Highest harmonic K (the series has K + 1 terms per sum).
    pub fn max_harmonic(&self) -> usize {
        self.coeffs.len() - 1
    }

    /// `[A_T(k), B_T(k), A_Q(k), B_Q(k)]` of harmonic k in CT*/CQ* units, if present.
    pub fn harmonic(&self, k: usize) -> Option<[f64; 4]> {
        self.coeffs.get(k).copied()
    }

    /// The file's `kt0_check`: K_T at J = 0 from the series (project check value), if given.
    pub fn kt0_check(&self) -> Option<f64> {
        self.kt0_check
    }

    /// The file's `kq0_check`: K_Q at J = 0 from the series (project check value), if given.
    pub fn kq0_check(&self) -> Option<f64> {
        self.kq0_check
    }

    /// The file's `kt0_poly`: B-series polynomial K_T at J = 0 for this screw, if given.
    pub fn kt0_poly(&self) -> Option<f64> {
        self.kt0_poly
    }

    /// The file's `kq0_poly`: B-series polynomial K_Q at J = 0 for this screw, if given.
    pub fn kq0_poly(&self) -> Option<f64> {
        self.kq0_poly
    }

    /// CT* at `beta` \[rad\] (Clenshaw recurrence).
    pub fn ct(&self, beta: f64) -> f64 {
        let (c, s) = (beta.cos(), beta.sin());
        let (mut y1, mut y2, mut z1, mut z2) = (0.0, 0.0, 0.0, 0.0);
        let two_c = 2.0 * c;
        for h in self.coeffs[1..].iter().rev() {
            let y0 = h[0] + two_c * y1 - y2;
            let z0 = h[1] + two_c * z1 - z2;
            (y2, y1, z2, z1) = (y1, y0, z1, z0);
        }
        self.coeffs[0][0] + c * y1 - y2 + s * z1
    }

    /// CQ* at `beta` \[rad\] (Clenshaw recurrence).
    pub fn cq(&self, beta: f64) -> f64 {
        let (c, s) = (beta.cos(), beta.sin());
        let (mut y1, mut y2, mut z1, mut z2) = (0.0, 0.0, 0.0, 0.0);
        let two_c = 2.0 * c;
        for h in self.coeffs[1..].iter().rev() {
            let y0 = h[2] + two_c * y1 - y2;
            let z0 = h[3] + two_c * z1 - z2;
            (y2, y1, z2, z1) = (y1, y0, z1, z0);
        }
        self.coeffs[0][2] + c * y1 - y2 + s * z1
    }

    /// `(CT*, CQ*)` at `beta` \[rad\] with one shared recurrence.
    #[inline]
    pub fn ct_cq(&self, beta: f64) -> (f64, f64) {
        let (s, c) = beta.sin_cos();
        let two_c = 2.0 * c;
        let mut y1 = [0.0; 4];
        let mut y2 = [0.0; 4];
        for h in self.coeffs[1..].iter().rev() {
            let y0 =
                [h[0] + two_c * y1[0] - y2[0], h[1] + two_c * y1[1] - y2[1], h[2] + two_c * y1[2] - y2[2], h[3] + two_c * y1[3] - y2[3]];
            y2 = y1;
            y1 = y0;
        }
        let h0 = self.coeffs[0];
        (h0[0] + c * y1[0] - y2[0] + s * y1[1], h0[2] + c * y1[2] - y2[2] + s * y1[3])
    }

    /// The set with CT* multiplied by `s_t` and CQ* by `s_q`.
    pub fn scaled(&self, s_t: f64, s_q: f64) -> Self {
        let mut out = self.clone();
        for h in &mut out.coeffs {
            h[0] *= s_t;
            h[1] *= s_t;
            h[2] *= s_q;
            h[3] *= s_q;
        }
        out.name = format!("{} scaled (s_T {s_t}, s_Q {s_q})", self.name);
        out.kt0_check = None;
        out.kq0_check = None;
        out.kt0_poly = None;
        out.kq0_poly = None;
        out
    }

    /// The series of dCT*/dbeta and dCQ*/dbeta [1/rad]: `A'(k) = k·B(k)`, `B'(k) = −k·A(k)`.
    pub fn derivative(&self) -> Self {
        let mut out = self.clone();
        for (k, h) in out.coeffs.iter_mut().enumerate() {
            let kf = k as f64;
            *h = [kf * h[1], -kf * h[0], kf * h[3], -kf * h[2]];
        }
        out.name = format!("d/dbeta of {}", self.name);
        out
    }

    /// K_T at J = 0 from the series: `1.8991·CT*(0)`.
    pub fn kt0(&self) -> f64 {
        KT_PER_CT_STAR_AT_J0 * self.ct(0.0)
    }

    /// K_Q at J = 0 from the series: `1.8991·CQ*(0)`.
    pub fn kq0(&self) -> f64 {
        KT_PER_CT_STAR_AT_J0 * self.cq(0.0)
    }
}

impl FourQuadrantCurves for FourierSet {
    fn ct_star(&self, beta_4q: f64) -> f64 {
        self.ct(beta_4q)
    }

    fn cq_star(&self, beta_4q: f64) -> f64 {
        self.cq(beta_4q)
    }

    fn coefficients(&self, beta_4q: f64) -> (f64, f64) {
        self.ct_cq(beta_4q)
    }
}

/// A [`FourierSet`] tabulated on a uniform grid over one turn, evaluated by cubic-Hermite
/// interpolation of the exact values and slopes at the grid nodes.
///
/// The series is an analytic (trigonometric) polynomial, so the interpolation error is
/// uniform, of order `h⁴/384·max|X''''|` for grid step `h`. With the default 1440 intervals
/// (0.25°) it is below 5e-8 of the peak |CT*| and |CQ*| for every Roddy set (checked in the
/// tests; 720 intervals give up to 5e-7). Each interval stores the monomial coefficients of both cubics (one 64-byte cache
/// line), so one evaluation costs a table look-up and two cubic polynomials.
#[derive(Debug, Clone, PartialEq)]
pub struct FourierTable {
    inv_h: f64,
    /// Per interval: CT* cubic `[c0, c1, c2, c3]` then CQ* cubic, in `t ∈ [0, 1)`.
    intervals: Vec<[f64; 8]>,
}

/// Default number of intervals of a [`FourierTable`] over 360° (0.25° steps).
pub const DEFAULT_TABLE_INTERVALS: usize = 1440;

impl FourierTable {
    /// Tabulates `set` on `n_intervals` equal intervals over `[0, 2π)` (at least 16).
    pub fn new(set: &FourierSet, n_intervals: usize) -> Result<Self> {
        if n_intervals < 16 {
            return Err(PropellerError::Invalid {
                field: "table intervals".into(),
                reason: format!("need at least 16, found {n_intervals}"),
            });
        }
        let h = TAU / n_intervals as f64;
        let d = set.derivative();
        let node = |i: usize| {
            let b = h * i as f64;
            let (t, q) = set.ct_cq(b);
            let (dt, dq) = d.ct_cq(b);
            (t, dt * h, q, dq * h)
        };
        let cubic = |y0: f64, d0: f64, y1: f64, d1: f64| [y0, d0, -3.0 * y0 - 2.0 * d0 + 3.0 * y1 - d1, 2.0 * y0 + d0 - 2.0 * y1 + d1];
        let mut intervals = Vec::with_capacity(n_intervals);
        let mut left = node(0);
        for i in 0..n_intervals {
            let right = node(i + 1);
            let ct = cubic(left.0, left.1, right.0, right.1);
            let cq = cubic(left.2, left.3, right.2, right.3);
            intervals.push([ct[0], ct[1], ct[2], ct[3], cq[0], cq[1], cq[2], cq[3]]);
            left = right;
        }
        Ok(Self { inv_h: 1.0 / h, intervals })
    }

    /// Number of intervals over one turn.
    pub fn len(&self) -> usize {
        self.intervals.len()
    }

    /// Always false (a table has at least 16 intervals).
    pub fn is_empty(&self) -> bool {
        self.intervals.is_empty()
    }

    /// Interpolated `(CT*, CQ*)` at `beta` \[rad\] (any real value; NaN gives NaN).
    #[inline]
    pub fn ct_cq(&self, beta: f64) -> (f64, f64) {
        let x = wrap_beta(beta) * self.inv_h;
        // x >= 0; `as` saturates and maps NaN to 0, and min() guards x = n after rounding.
        let i = (x as usize).min(self.intervals.len() - 1);
        let t = x - i as f64;
        let c = &self.intervals[i];
        (c[0] + t * (c[1] + t * (c[2] + t * c[3])), c[4] + t * (c[5] + t * (c[6] + t * c[7])))
    }
}

/// All four-quadrant sets of the Roddy et al. (2006) table file.
#[derive(Debug, Clone, PartialEq)]
pub struct RoddyTable {
    sets: Vec<FourierSet>,
    /// `sets[..n_main]` come from `[propellers.*]`, the rest from `[propellers_ct_units.*]`.
    n_main: usize,
}

impl RoddyTable {
    /// Parses `bseries_4q_roddy.toml` text.
    ///
    /// Reads `[meta]` (`scaling_thrust`, `scaling_torque`, `n_harmonics`), every
    /// `[propellers.*]` set (scaled by the meta factors, length `n_harmonics`) and every
    /// `[propellers_ct_units.*]` set (unscaled; optional table). Each set needs `blades`,
    /// `ear`, `pd`, `k` (= 0, 1, …, K) and `a_t`, `b_t`, `a_q`, `b_q` of the same length;
    /// `kt0_check`, `kq0_check`, `kt0_poly`, `kq0_poly` are optional.
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let root = tf::parse_table(text)?;
        let meta = tf::table(&root, "", "meta")?;
        let s_t = tf::number(meta, "meta", "scaling_thrust")?;
        let s_q = tf::number(meta, "meta", "scaling_torque")?;
        let n_harm = tf::number(meta, "meta", "n_harmonics")?;
        if !(n_harm >= 1.0 && n_harm.fract() == 0.0 && n_harm <= 1000.0) {
            return Err(PropellerError::Invalid {
                field: "meta.n_harmonics".into(),
                reason: format!("must be a positive integer, found {n_harm}"),
            });
        }
        // Checked above: a small positive integer.
        let n_harm = n_harm as usize;
        if s_t == 0.0 || s_q == 0.0 {
            return Err(PropellerError::Invalid {
                field: "meta.scaling_thrust / meta.scaling_torque".into(),
                reason: "scaling factors must be non-zero".into(),
            });
        }
        let mut sets = Vec::new();
        let props = tf::table(&root, "", "propellers")?;
        for (key, value) in props {
            let path = format!("propellers.{key}");
            let t = value.as_table().ok_or_else(|| PropellerError::WrongType { field: path.clone(), expected: "a table" })?;
            sets.push(parse_set(t, &path, key, s_t, s_q, Some(n_harm))?);
        }
        let n_main = sets.len();
        if let Some(value) = root.get("propellers_ct_units") {
            let units =
                value.as_table().ok_or_else(|| PropellerError::WrongType { field: "propellers_ct_units".into(), expected: "a table" })?;
            for (key, value) in units {
                let path = format!("propellers_ct_units.{key}");
                let t = value.as_table().ok_or_else(|| PropellerError::WrongType { field: path.clone(), expected: "a table" })?;
                sets.push(parse_set(t, &path, key, 1.0, 1.0, None)?);
            }
        }
        if n_main == 0 {
            return Err(PropellerError::MissingField { field: "propellers.*".into() });
        }
        Ok(Self { sets, n_main })
    }

    /// All sets, in file order (`[propellers.*]` first).
    pub fn sets(&self) -> &[FourierSet] {
        &self.sets
    }

    /// The set with TOML key `name` (e.g. `"B4_70_1"`).
    pub fn get(&self, name: &str) -> Option<&FourierSet> {
        self.sets.iter().find(|s| s.name == name)
    }

    /// The B4-70 sets of the `[propellers.*]` table (Z = 4, Ae/A0 = 0.70), sorted by P/D.
    pub fn b4_70_family(&self) -> Vec<&FourierSet> {
        let mut fam: Vec<&FourierSet> =
            self.sets[..self.n_main].iter().filter(|s| s.blades == 4.0 && (s.ear - 0.70).abs() < 1e-9).collect();
        fam.sort_by(|a, b| a.pd.total_cmp(&b.pd));
        fam
    }

    /// B4-70 Fourier set at pitch ratio `pd`, with the coefficients interpolated linearly in
    /// P/D between the two neighbouring tabulated B4-70 sets (models.md §5.5 step 2).
    ///
    /// Errors if fewer than two B4-70 sets are present, if two have the same P/D, or if `pd`
    /// lies outside the tabulated range (0.5…1.4 for the project asset).
    pub fn b4_70_at_pd(&self, pd: f64) -> Result<FourierSet> {
        let fam = self.b4_70_family();
        let (Some(first), Some(last)) = (fam.first(), fam.last()) else {
            return Err(PropellerError::MissingField { field: "propellers.B4_70_* (Z = 4, Ae/A0 = 0.70)".into() });
        };
        if fam.len() < 2 {
            return Err(PropellerError::Invalid {
                field: "propellers.B4_70_*".into(),
                reason: "at least two B4-70 sets are needed for P/D interpolation".into(),
            });
        }
        if let Some(w) = fam.windows(2).find(|w| w[0].pd == w[1].pd) {
            return Err(PropellerError::Invalid {
                field: format!("propellers.{}.pd", w[1].name),
                reason: format!("duplicate B4-70 P/D {}", w[1].pd),
            });
        }
        if !(pd >= first.pd && pd <= last.pd) {
            return Err(PropellerError::OutOfRange {
                field: "P/D (B4-70 four-quadrant interpolation)".into(),
                value: pd,
                min: first.pd,
                max: last.pd,
            });
        }
        let i = fam.windows(2).position(|w| pd <= w[1].pd).unwrap_or(fam.len() - 2);
        let (lo, hi) = (fam[i], fam[i + 1]);
        if lo.coeffs.len() != hi.coeffs.len() {
            return Err(PropellerError::LengthMismatch {
                field: format!("propellers.{}.k", hi.name),
                expected: lo.coeffs.len(),
                found: hi.coeffs.len(),
            });
        }
        let w = (pd - lo.pd) / (hi.pd - lo.pd);
        let coeffs = lo.coeffs.iter().zip(&hi.coeffs).map(|(a, b)| std::array::from_fn(|m| a[m] + w * (b[m] - a[m]))).collect();
        Ok(FourierSet {
            name: format!("B4-70 at P/D {pd} (linear between {} and {})", lo.name, hi.name),
            blades: 4.0,
            ear: lo.ear,
            pd,
            coeffs,
            kt0_check: None,
            kq0_check: None,
            kt0_poly: None,
            kq0_poly: None,
        })
    }
}

fn parse_set(t: &toml::Table, path: &str, key: &str, s_t: f64, s_q: f64, n_expected: Option<usize>) -> Result<FourierSet> {
    let blades = tf::number(t, path, "blades")?;
    let ear = tf::number(t, path, "ear")?;
    let pd = tf::number(t, path, "pd")?;
    let k = tf::numbers(t, path, "k")?;
    if let Some(n) = n_expected
        && k.len() != n
    {
        return Err(PropellerError::LengthMismatch { field: tf::join(path, "k"), expected: n, found: k.len() });
    }
    if k.is_empty() {
        return Err(PropellerError::Invalid { field: tf::join(path, "k"), reason: "no harmonics".into() });
    }
    if let Some(i) = k.iter().enumerate().position(|(i, &x)| x != i as f64) {
        return Err(PropellerError::Invalid {
            field: format!("{}[{i}]", tf::join(path, "k")),
            reason: format!("harmonic numbers must be 0, 1, 2, ... (found {})", k[i]),
        });
    }
    let n = k.len();
    let scale = |v: Vec<f64>, s: f64| v.into_iter().map(|x| x * s).collect::<Vec<f64>>();
    let a_t = scale(tf::numbers_len(t, path, "a_t", n)?, s_t);
    let b_t = scale(tf::numbers_len(t, path, "b_t", n)?, s_t);
    let a_q = scale(tf::numbers_len(t, path, "a_q", n)?, s_q);
    let b_q = scale(tf::numbers_len(t, path, "b_q", n)?, s_q);
    let geometry = ScrewGeometry { blades, ear, pd };
    let mut set = FourierSet::from_coefficients(key, geometry, &a_t, &b_t, &a_q, &b_q)?;
    set.kt0_check = tf::optional_number(t, path, "kt0_check")?;
    set.kq0_check = tf::optional_number(t, path, "kq0_check")?;
    set.kt0_poly = tf::optional_number(t, path, "kt0_poly")?;
    set.kq0_poly = tf::optional_number(t, path, "kq0_poly")?;
    Ok(set)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const RODDY: &str = include_str!("../../../assets/propellers/bseries_4q_roddy.toml");

    fn table() -> RoddyTable {
        RoddyTable::from_toml_str(RODDY).unwrap()
    }

    /// Direct trigonometric sum, the reference for the recurrence.
    fn direct(set: &FourierSet, beta: f64) -> (f64, f64) {
        let (mut t, mut q) = (0.0, 0.0);
        for k in 0..=set.max_harmonic() {
            let h = set.harmonic(k).unwrap();
            let kb = k as f64 * beta;
            t += h[0] * kb.cos() + h[1] * kb.sin();
            q += h[2] * kb.cos() + h[3] * kb.sin();
        }
        (t, q)
    }

    #[test]
    fn parses_all_sets() {
        let t = table();
        assert_eq!(t.sets().len(), 15);
        for s in t.sets() {
            assert!(s.kt0_check().is_some(), "{}", s.name());
        }
        let fam: Vec<&str> = t.b4_70_family().iter().map(|s| s.name()).collect();
        assert_eq!(fam, ["B4_70_5", "B4_70_6", "B4_70_8", "B4_70_1", "B4_70_12", "B4_70_14"]);
        let s = t.get("B4_70_1").unwrap();
        assert_eq!(s.max_harmonic(), 30);
        // Scaling: 100 CT* and -1000 CQ* in the file.
        assert!((s.harmonic(0).unwrap()[0] - 0.026617).abs() < 1e-15);
        assert!((s.harmonic(1).unwrap()[3] - (-0.11038)).abs() < 1e-15);
        assert_eq!(t.get("MarPowSim_B4_70_PD1_inferred").unwrap().max_harmonic(), 20);
    }

    #[test]
    fn series_at_zero_reproduces_file_checks() {
        // kt0_check / kq0_check of every set (the B4-70 P/D 1.0 set among them).
        for s in table().sets() {
            let kt = s.kt0();
            let kq = s.kq0();
            let kt_ref = s.kt0_check().unwrap();
            let kq_ref = s.kq0_check().unwrap();
            assert!((kt - kt_ref).abs() < 5e-5, "{}: KT0 {kt} vs {kt_ref}", s.name());
            assert!((kq - kq_ref).abs() < 5e-6, "{}: KQ0 {kq} vs {kq_ref}", s.name());
        }
        let s = table().get("B4_70_1").cloned().unwrap();
        assert!((s.kt0() - 0.4499).abs() < 5e-5);
        assert!((s.kq0() - 0.06607).abs() < 5e-6);
    }

    #[test]
    fn recurrence_equals_direct_sum() {
        let t = table();
        let mut worst: f64 = 0.0;
        for s in t.sets() {
            for i in 0..=3600 {
                let beta = TAU * f64::from(i) / 3600.0 - 0.3;
                let (dt, dq) = direct(s, beta);
                let (ct, cq) = s.ct_cq(beta);
                worst = worst.max((ct - dt).abs()).max((cq - dq).abs()).max((s.ct(beta) - dt).abs()).max((s.cq(beta) - dq).abs());
            }
        }
        assert!(worst < 1e-12, "max |recurrence - direct| = {worst:e}");
    }

    #[test]
    fn table_matches_the_series() {
        let t = table();
        for s in t.sets() {
            let tab = FourierTable::new(s, DEFAULT_TABLE_INTERVALS).unwrap();
            assert_eq!(tab.len(), 1440);
            let (mut peak_t, mut peak_q, mut err_t, mut err_q): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
            for i in 0..=100_000 {
                let b = TAU * f64::from(i) / 100_000.0;
                let (ct, cq) = s.ct_cq(b);
                let (tt, tq) = tab.ct_cq(b);
                peak_t = peak_t.max(ct.abs());
                peak_q = peak_q.max(cq.abs());
                err_t = err_t.max((tt - ct).abs());
                err_q = err_q.max((tq - cq).abs());
            }
            assert!(err_t / peak_t < 5e-8, "{}: CT* {:e}", s.name(), err_t / peak_t);
            assert!(err_q / peak_q < 5e-8, "{}: CQ* {:e}", s.name(), err_q / peak_q);
            // Exact at the nodes, periodic, and NaN-safe.
            let b = 17.0 * TAU / 1440.0;
            assert!((tab.ct_cq(b).0 - s.ct(b)).abs() < 1e-14);
            assert!((tab.ct_cq(TAU).0 - s.ct(0.0)).abs() < 1e-14);
            assert!((tab.ct_cq(-1.0).1 - s.cq(-1.0)).abs() < 1e-8);
            assert!(tab.ct_cq(f64::NAN).0.is_nan());
        }
        assert!(FourierTable::new(t.get("B4_70_1").unwrap(), 8).is_err());
    }

    #[test]
    fn derivative_matches_finite_difference() {
        let s = table().get("B4_70_1").cloned().unwrap();
        let d = s.derivative();
        for deg in [0.0, 10.0, 95.0, 181.0, 300.0, 359.0] {
            let b = f64::to_radians(deg);
            let h = 1e-6;
            let fd_t = (s.ct(b + h) - s.ct(b - h)) / (2.0 * h);
            let fd_q = (s.cq(b + h) - s.cq(b - h)) / (2.0 * h);
            assert!((d.ct(b) - fd_t).abs() < 1e-7, "{deg}");
            assert!((d.cq(b) - fd_q).abs() < 1e-7, "{deg}");
        }
    }

    #[test]
    fn b4_70_thrust_and_torque_signs() {
        // Physically expected signs of the open B4-70 (P/D 1.0) in the four quadrants.
        let s = table().get("B4_70_1").cloned().unwrap();
        let at = |deg: f64| s.ct_cq(deg.to_radians());
        let all = |lo: i32, hi: i32, f: &dyn Fn(f64, f64) -> bool| {
            (lo..=hi).all(|d| {
                let (t, q) = at(f64::from(d));
                f(t, q)
            })
        };
        // Q1, bollard ahead (beta = 0, n > 0, V_a = 0) up to J_0 (~24 deg): thrust ahead,
        // positive absorbed torque.
        assert!(all(0, 24, &|t, q| t > 0.0 && q > 0.0));
        // Q1 beyond K_T = 0 and K_Q = 0 (large J, up to n = 0 at 90 deg): the screw is a
        // drag (T < 0) and the flow drives it ahead like a turbine (Q < 0).
        assert!(all(30, 90, &|t, q| t < 0.0 && q < 0.0));
        // Q2 (n < 0, V_a >= 0: crash stop) up to bollard astern (180 deg) and Q3 at small
        // astern inflow: astern thrust and astern torque.
        assert!(all(91, 195, &|t, q| t < 0.0 && q < 0.0));
        // Q3 at large astern inflow (beta > ~202 deg): the inflow from behind overruns the
        // astern-turning screw, giving T > 0 and Q > 0.
        assert!(all(205, 269, &|t, q| t > 0.0 && q > 0.0));
        // n = 0 with inflow from behind (270 deg) and all of Q4 (n > 0, V_a < 0, the escort
        // case): thrust ahead, torque against ahead rotation.
        assert!(all(270, 359, &|t, q| t > 0.0 && q > 0.0));
        let (t, q) = at(270.0);
        assert!(t > 0.5 && q > 0.05, "{t} {q}");
        // Continuity at 0 / 2π of the series itself.
        assert!((s.ct(TAU - 1e-12) - s.ct(0.0)).abs() < 1e-10);
        assert!((s.ct(PI) - s.ct(-PI)).abs() < 1e-12);
    }

    #[test]
    fn interpolation_in_pd() {
        let t = table();
        // At a tabulated P/D the interpolation returns that set.
        let s = t.b4_70_at_pd(1.0).unwrap();
        let r = t.get("B4_70_1").unwrap();
        for b in [0.0, 1.0, 2.0, 4.0] {
            assert!((s.ct(b) - r.ct(b)).abs() < 1e-15);
            assert!((s.cq(b) - r.cq(b)).abs() < 1e-15);
        }
        // Half way between 0.6 and 0.8: mean of the two.
        let m = t.b4_70_at_pd(0.7).unwrap();
        let (a, b) = (t.get("B4_70_6").unwrap(), t.get("B4_70_8").unwrap());
        for beta in [0.0, 0.7, 3.0, 5.5] {
            assert!((m.ct(beta) - 0.5 * (a.ct(beta) + b.ct(beta))).abs() < 1e-14);
        }
        // The ends of the table are accepted.
        assert!(t.b4_70_at_pd(0.5).is_ok());
        assert!(t.b4_70_at_pd(1.4).is_ok());
        for bad in [0.49, 1.41, f64::NAN] {
            let e = t.b4_70_at_pd(bad).unwrap_err();
            assert!(matches!(e, PropellerError::OutOfRange { .. }), "{bad}: {e}");
        }
        // KT0 grows with P/D.
        let kts: Vec<f64> = [0.5, 0.6, 0.721, 0.8, 1.0, 1.2, 1.4].iter().map(|&pd| t.b4_70_at_pd(pd).unwrap().kt0()).collect();
        assert!(kts.windows(2).all(|w| w[1] > w[0]), "{kts:?}");
    }

    #[test]
    fn bad_data_is_reported() {
        // Missing meta.
        let e = RoddyTable::from_toml_str("[propellers.X]\nblades = 4").unwrap_err();
        assert!(e.to_string().contains("meta"), "{e}");
        // Wrong array length names the field.
        let bad = RODDY.replacen("a_t = [2.6617, 17.802, ", "a_t = [17.802, ", 1);
        let e = RoddyTable::from_toml_str(&bad).unwrap_err();
        assert!(
            matches!(&e, PropellerError::LengthMismatch { field, expected: 31, found: 30 }
                if field == "propellers.B4_70_1.a_t"),
            "{e}"
        );
        // Missing key.
        let bad = RODDY.replacen("b_q = [0.0, 110.38,", "bq = [0.0, 110.38,", 1);
        let e = RoddyTable::from_toml_str(&bad).unwrap_err();
        assert!(e.to_string().contains("propellers.B4_70_1.b_q"), "{e}");
        // Non-finite entry.
        let bad = RODDY.replacen("a_q = [-2.2945,", "a_q = [nan,", 1);
        let e = RoddyTable::from_toml_str(&bad).unwrap_err();
        assert!(matches!(&e, PropellerError::NonFinite { field } if field == "propellers.B4_70_1.a_q[0]"), "{e}");
        // Wrong harmonic numbering.
        let bad = RODDY.replacen("k = [0, 1, 2,", "k = [0, 2, 2,", 1);
        let e = RoddyTable::from_toml_str(&bad).unwrap_err();
        assert!(e.to_string().contains(".k[1]"), "{e}");
        // Not TOML.
        assert!(matches!(RoddyTable::from_toml_str("[meta"), Err(PropellerError::Toml(_))));
        // Direct construction.
        let g = ScrewGeometry { blades: 4.0, ear: 0.7, pd: 1.0 };
        let e = FourierSet::from_coefficients("x", g, &[1.0], &[0.0, 1.0], &[1.0], &[0.0]).unwrap_err();
        assert!(e.to_string().contains("x.b_t"), "{e}");
    }

    #[test]
    fn interpolation_needs_two_sets() {
        let only = "[meta]\nscaling_thrust = 0.01\nscaling_torque = -0.001\nn_harmonics = 2\n\
                    [propellers.B4_70_1]\nblades = 4\near = 0.7\npd = 1.0\nk = [0, 1]\n\
                    a_t = [1.0, 2.0]\nb_t = [0.0, 1.0]\na_q = [1.0, 2.0]\nb_q = [0.0, 1.0]\nkt0_check = 0.1\n";
        let t = RoddyTable::from_toml_str(only).unwrap();
        assert!(t.b4_70_at_pd(1.0).is_err());
    }
}
