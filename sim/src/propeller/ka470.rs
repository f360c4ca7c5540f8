//! Ka 4-70 screw in nozzle 19A: first-quadrant open-water polynomials (models.md §5.4).
//!
//! ```text
//! K_T  (total: propeller + nozzle) = SUM A[x,y] · (P/D)^x · J^y     (8 terms)
//! K_Tn (nozzle only)               = SUM B[x,y] · (P/D)^x · J^y     (18 terms)
//! K_Q                              = SUM C[x,y] · (P/D)^x · J^y     (10 terms)
//! x = exponent of P/D, y = exponent of J
//! Validity: 0.6 ≤ P/D ≤ 1.4, Z = 4, Ae/A0 = 0.70, 0 ≤ J ≤ J_0(P/D)
//! ```
//!
//! * Source: M. W. C. Oosterveld (1970), "Wake adapted ducted propellers", NSMB Publication
//!   345, Wageningen; regression as re-published by G. Kuiper (1992), "The Wageningen Propeller
//!   Series", MARIN Publication 92-001 (also in Birk 2019 and Carlton). Numbers from the public
//!   transcription rfdavila/Optimizer-Marinen-Propeller (`core/biblioteca_coeficientes.py`,
//!   `COEF_KAPLAN_KA470_19A`) and a second independent one; they differ only in A\[6,1\]
//!   (asset `assets/propellers/ka470_19a_poly.toml`, which keeps both).
//! * The exponent order matters: x belongs to P/D and y to J. Swapping them makes K_T(0)
//!   negative.
//! * Blade thrust alone is K_T − K_Tn.
//! * At a fixed P/D the sums collapse to polynomials in J ([`Ka470Screw`]). J_0 (K_T = 0) and
//!   the J where K_Q = 0 are found with the bracketing root finder of
//!   [`super::numerics::first_root`].

use super::error::{PropellerError, Result};
use super::numerics::{Polynomial, first_root};
use super::toml_fields as tf;

/// Upper end [-] of the J range scanned for the zero crossings.
pub const J_SCAN_MAX: f64 = 3.0;

/// One term `coef · (P/D)^x · J^y`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Term {
    coef: f64,
    x: u32,
    y: u32,
}

/// The Ka 4-70/19A regression polynomials with their P/D validity range.
#[derive(Debug, Clone, PartialEq)]
pub struct Ka470Poly {
    kt_total: Vec<Term>,
    kt_nozzle: Vec<Term>,
    kq: Vec<Term>,
    pd_min: f64,
    pd_max: f64,
}

impl Ka470Poly {
    /// Parses `ka470_19a_poly.toml` text: `[meta]` with `pd_min`, `pd_max`, and tables
    /// `[kt_total]`, `[kt_nozzle]`, `[kq]`, each with arrays `x` (P/D exponent), `y`
    /// (J exponent) and `coef` of equal length.
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let root = tf::parse_table(text)?;
        let meta = tf::table(&root, "", "meta")?;
        let pd_min = tf::number(meta, "meta", "pd_min")?;
        let pd_max = tf::number(meta, "meta", "pd_max")?;
        if !(pd_min > 0.0 && pd_max > pd_min) {
            return Err(PropellerError::Invalid {
                field: "meta.pd_min / meta.pd_max".into(),
                reason: format!("need 0 < pd_min < pd_max, found {pd_min}, {pd_max}"),
            });
        }
        Ok(Self {
            kt_total: parse_terms(&root, "kt_total")?,
            kt_nozzle: parse_terms(&root, "kt_nozzle")?,
            kq: parse_terms(&root, "kq")?,
            pd_min,
            pd_max,
        })
    }

    /// Valid P/D range `(min, max)` of the regression (0.6, 1.4).
    pub fn pd_range(&self) -> (f64, f64) {
        (self.pd_min, self.pd_max)
    }

    /// The polynomials at pitch ratio `pd`, as polynomials in J. Errors if `pd` is outside
    /// the validity range, or if K_T or K_Q at J = 0 is not positive.
    pub fn at_pd(&self, pd: f64) -> Result<Ka470Screw> {
        if !(pd >= self.pd_min && pd <= self.pd_max) {
            return Err(PropellerError::OutOfRange {
                field: "P/D (Ka 4-70/19A polynomial)".into(),
                value: pd,
                min: self.pd_min,
                max: self.pd_max,
            });
        }
        let screw = Ka470Screw { pd, kt: collapse(&self.kt_total, pd), ktn: collapse(&self.kt_nozzle, pd), kq: collapse(&self.kq, pd) };
        for (name, v) in [("K_T", screw.kt(0.0)), ("K_Q", screw.kq(0.0))] {
            if v.is_nan() || v <= 0.0 {
                return Err(PropellerError::Invalid {
                    field: format!("{name}(J = 0) of Ka 4-70/19A at P/D {pd}"),
                    reason: format!("must be positive, found {v} (exponents swapped?)"),
                });
            }
        }
        Ok(screw)
    }
}

/// Ka 4-70/19A K_T(J), K_Tn(J), K_Q(J) at one P/D.
#[derive(Debug, Clone, PartialEq)]
pub struct Ka470Screw {
    pd: f64,
    kt: Polynomial,
    ktn: Polynomial,
    kq: Polynomial,
}

impl Ka470Screw {
    /// Pitch ratio P/D [-].
    pub fn pd(&self) -> f64 {
        self.pd
    }

    /// Total thrust coefficient K_T = T/(ρn²D⁴) (propeller + nozzle) at `j` = V_a/(nD).
    pub fn kt(&self, j: f64) -> f64 {
        self.kt.value(j)
    }

    /// Nozzle thrust coefficient K_Tn at `j`.
    pub fn ktn(&self, j: f64) -> f64 {
        self.ktn.value(j)
    }

    /// Torque coefficient K_Q = Q/(ρn²D⁵) at `j`.
    pub fn kq(&self, j: f64) -> f64 {
        self.kq.value(j)
    }

    /// Open-water efficiency η_0 = J·K_T/(2π·K_Q).
    pub fn efficiency(&self, j: f64) -> f64 {
        j * self.kt(j) / (2.0 * std::f64::consts::PI * self.kq(j))
    }

    /// K_T (total) as a polynomial in J.
    pub fn kt_polynomial(&self) -> &Polynomial {
        &self.kt
    }

    /// K_Q as a polynomial in J.
    pub fn kq_polynomial(&self) -> &Polynomial {
        &self.kq
    }

    /// J_0: the first J in [0, [`J_SCAN_MAX`]] where the total K_T = 0.
    pub fn j0_thrust(&self) -> Result<f64> {
        first_root(|j| self.kt(j), 0.0, J_SCAN_MAX, 0.005)
            .ok_or_else(|| PropellerError::NoRoot { what: format!("K_T(J) of Ka 4-70/19A at P/D {}", self.pd), j_max: J_SCAN_MAX })
    }

    /// The first J in [0, [`J_SCAN_MAX`]] where K_Q = 0.
    pub fn j0_torque(&self) -> Result<f64> {
        first_root(|j| self.kq(j), 0.0, J_SCAN_MAX, 0.005)
            .ok_or_else(|| PropellerError::NoRoot { what: format!("K_Q(J) of Ka 4-70/19A at P/D {}", self.pd), j_max: J_SCAN_MAX })
    }
}

fn collapse(terms: &[Term], pd: f64) -> Polynomial {
    let degree = terms.iter().map(|t| t.y).max().unwrap_or(0) as usize;
    let mut c = vec![0.0; degree + 1];
    for t in terms {
        // x is the P/D exponent, y the J exponent (at most 10, checked when parsing).
        c[t.y as usize] += t.coef * pd.powi(t.x as i32);
    }
    Polynomial::new(&c)
}

fn parse_terms(root: &toml::Table, key: &str) -> Result<Vec<Term>> {
    let t = tf::table(root, "", key)?;
    let coef = tf::numbers(t, key, "coef")?;
    let n = coef.len();
    if n == 0 {
        return Err(PropellerError::Invalid { field: format!("{key}.coef"), reason: "no terms".into() });
    }
    let x = tf::exponents(t, key, "x", n, 10)?;
    let y = tf::exponents(t, key, "y", n, 10)?;
    Ok((0..n).map(|i| Term { coef: coef[i], x: x[i], y: y[i] }).collect())
}

#[cfg(test)]
mod tests {
    use super::super::open_water::beta_from_j;
    use super::*;

    const KA: &str = include_str!("../../../assets/propellers/ka470_19a_poly.toml");

    fn poly() -> Ka470Poly {
        Ka470Poly::from_toml_str(KA).unwrap()
    }

    #[test]
    fn term_counts_and_range() {
        let p = poly();
        assert_eq!((p.kt_total.len(), p.kt_nozzle.len(), p.kq.len()), (8, 18, 10));
        assert_eq!(p.pd_range(), (0.6, 1.4));
    }

    #[test]
    fn reproduces_the_checks_table() {
        let root: toml::Table = KA.parse().unwrap();
        let checks = root["checks"].as_table().unwrap();
        let p = poly();
        let mut n = 0;
        for (key, v) in checks {
            // Keys pdXX_jYY; P/D = XX/10, J = YY/10.
            let Some(rest) = key.strip_prefix("pd") else {
                continue;
            };
            let Some((pd_s, j_s)) = rest.split_once("_j") else {
                continue;
            };
            let pd: f64 = pd_s.parse::<f64>().unwrap() / 10.0;
            let j: f64 = j_s.parse::<f64>().unwrap() / 10.0;
            let v = v.as_table().unwrap();
            let get = |k: &str| tf::value_as_f64(&v[k], k).unwrap();
            let s = p.at_pd(pd).unwrap();
            assert!((s.kt(j) - get("kt")).abs() <= 5e-5, "{key} kt {}", s.kt(j));
            assert!((s.ktn(j) - get("ktn")).abs() <= 5e-5, "{key} ktn {}", s.ktn(j));
            // K_Q is listed to 5 decimals (10 K_Q to 4).
            assert!((s.kq(j) - get("kq")).abs() <= 5e-6, "{key} kq {}", s.kq(j));
            n += 1;
        }
        assert_eq!(n, 10);
        // P/D 1.0, J = 0 (models.md 5.4): K_T = 0.5257, 10 K_Q = 0.4424.
        let s = p.at_pd(1.0).unwrap();
        assert!((s.kt(0.0) - 0.5257).abs() < 5e-5);
        assert!((10.0 * s.kq(0.0) - 0.4424).abs() < 5e-5);
    }

    #[test]
    fn peak_efficiency_at_pd_1() {
        // [checks] pd10_eta_max = { j = 0.566, eta = 0.578 }: golden-section search.
        let s = poly().at_pd(1.0).unwrap();
        let (mut a, mut b) = (0.2, 0.8);
        let r = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..100 {
            let (c, d) = (b - r * (b - a), a + r * (b - a));
            if s.efficiency(c) > s.efficiency(d) {
                b = d;
            } else {
                a = c;
            }
        }
        let j = 0.5 * (a + b);
        assert!((j - 0.566).abs() < 5e-4, "{j}");
        assert!((s.efficiency(j) - 0.578).abs() < 5e-4, "{}", s.efficiency(j));
    }

    #[test]
    fn zero_crossings_at_pd_1() {
        // models.md 5.4: K_T = 0 at J_0 = 0.832 (beta 20.7 deg); K_Q = 0 at J = 1.025 (25.0 deg).
        // The polynomial's K_Q zero is at J = 1.0241 (beta 24.97 deg); the quoted 1.025 is
        // rounded, so it is checked to 1e-3.
        let s = poly().at_pd(1.0).unwrap();
        let j0 = s.j0_thrust().unwrap();
        let jq = s.j0_torque().unwrap();
        assert!((j0 - 0.832).abs() < 5e-4, "{j0}");
        assert!((jq - 1.025).abs() < 1e-3, "{jq}");
        assert!((jq - 1.02406).abs() < 1e-5, "{jq}");
        assert!(s.kt(j0).abs() < 1e-13 && s.kq(jq).abs() < 1e-13);
        assert!((beta_from_j(j0).to_degrees() - 20.7).abs() < 0.05);
        assert!((beta_from_j(jq).to_degrees() - 25.0).abs() < 0.05);
        // K_T decreases monotonically up to J_0 (first crossing).
        assert!((0..100).all(|i| {
            let j = j0 * f64::from(i) / 100.0;
            s.kt(j + 0.01 * j0) < s.kt(j)
        }));
    }

    #[test]
    fn zero_crossings_over_the_range() {
        let p = poly();
        for pd in [0.6, 0.8, 1.2, 1.4] {
            let s = p.at_pd(pd).unwrap();
            let (j0, jq) = (s.j0_thrust().unwrap(), s.j0_torque().unwrap());
            assert!(j0 > 0.3 && jq > j0, "P/D {pd}: J0 {j0}, JQ {jq}");
        }
    }

    #[test]
    fn swapped_exponents_would_be_detected() {
        // Swapping x and y of K_T makes K_T(0) negative; at_pd refuses it.
        let swapped = KA.replacen(
            "x = [0, 0, 0, 1, 2, 2, 3, 6]\ny = [0, 1, 3, 1, 0, 2, 0, 1]",
            "x = [0, 1, 3, 1, 0, 2, 0, 1]\ny = [0, 0, 0, 1, 2, 2, 3, 6]",
            1,
        );
        assert_ne!(swapped, KA);
        let p = Ka470Poly::from_toml_str(&swapped).unwrap();
        let kt0 = p.at_pd(1.0).map(|s| s.kt(0.0));
        assert!(kt0.is_err(), "{kt0:?}");
    }

    #[test]
    fn out_of_range_and_bad_data() {
        let p = poly();
        for pd in [0.59, 1.41, f64::NAN] {
            let e = p.at_pd(pd).unwrap_err();
            assert!(matches!(e, PropellerError::OutOfRange { .. }), "{e}");
            assert!(e.to_string().contains("P/D"));
        }
        assert!(p.at_pd(0.6).is_ok() && p.at_pd(1.4).is_ok());
        let bad = KA.replacen("coef = [0.03055, -0.148687,", "coef = [-0.148687,", 1);
        let e = Ka470Poly::from_toml_str(&bad).unwrap_err();
        assert!(matches!(&e, PropellerError::LengthMismatch { field, .. } if field == "kt_total.x"), "{e}");
        let bad = KA.replacen("[kq]", "[kq_renamed]", 1);
        let e = Ka470Poly::from_toml_str(&bad).unwrap_err();
        assert!(matches!(&e, PropellerError::MissingField { field } if field == "kq"), "{e}");
        let bad = KA.replacen("pd_max = 1.4", "pd_max = 0.5", 1);
        assert!(Ka470Poly::from_toml_str(&bad).is_err());
        let bad = KA.replacen("pd_min = 0.6\n", "", 1);
        let e = Ka470Poly::from_toml_str(&bad).unwrap_err();
        assert!(e.to_string().contains("meta.pd_min"), "{e}");
    }
}
