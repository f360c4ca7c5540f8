//! Wageningen B-series first-quadrant open-water polynomials (Oosterveld & van Oossanen 1975).
//!
//! ```text
//! K_T = SUM_i C_i · J^s_i · (P/D)^t_i · (Ae/A0)^u_i · Z^v_i        (39 terms)
//! K_Q = SUM_i C_i · J^s_i · (P/D)^t_i · (Ae/A0)^u_i · Z^v_i        (47 terms)
//! ```
//!
//! * Source: M. W. C. Oosterveld & P. van Oossanen (1975), "Further computer-analyzed data of
//!   the Wageningen B-screw series", International Shipbuilding Progress 22(251); also
//!   Bernitsas, Ray & Kinley (1981), Univ. Michigan NAME report 237. Numbers as transcribed in
//!   the BasilioPV/ShipSIM repository (`ShipSIM/Functions.mo`, `WageningenB_Kt_Kq`),
//!   cross-checked against rfdavila/Optimizer-Marinen-Propeller
//!   (`core/biblioteca_coeficientes.py`); asset `assets/propellers/bseries_poly.toml`.
//! * The polynomials hold at Rn = 2·10⁶. The Reynolds-number correction of the same paper is
//!   **not** implemented here; the values are those at Rn = 2·10⁶.
//! * Validity (ShipSIM documentation): 2 ≤ Z ≤ 7, 0.30 ≤ Ae/A0 ≤ 1.05, 0.5 ≤ P/D ≤ 1.4, and
//!   0 ≤ J up to the zero of K_T. Geometry outside that range is an error.
//! * For a given screw the sums collapse to cubics in J ([`BSeriesScrew`]).

use super::error::{PropellerError, Result};
use super::numerics::{Polynomial, first_root};
use super::toml_fields as tf;

/// Blade number, blade-area ratio and pitch ratio of a screw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScrewGeometry {
    /// Number of blades Z [-].
    pub blades: f64,
    /// Expanded blade-area ratio Ae/A0 [-].
    pub ear: f64,
    /// Pitch ratio P/D at 0.7R [-].
    pub pd: f64,
}

/// Validity range of the B-series polynomials: Z.
pub const BLADES_RANGE: (f64, f64) = (2.0, 7.0);
/// Validity range of the B-series polynomials: Ae/A0.
pub const EAR_RANGE: (f64, f64) = (0.30, 1.05);
/// Validity range of the B-series polynomials: P/D.
pub const PD_RANGE: (f64, f64) = (0.5, 1.4);

/// One term `C · J^s · (P/D)^t · (Ae/A0)^u · Z^v`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Term {
    c: f64,
    s: u32,
    t: u32,
    u: u32,
    v: u32,
}

/// The B-series K_T and K_Q regression polynomials.
#[derive(Debug, Clone, PartialEq)]
pub struct BSeriesPoly {
    kt: Vec<Term>,
    kq: Vec<Term>,
}

impl BSeriesPoly {
    /// Parses `bseries_poly.toml` text: tables `[kt]` and `[kq]`, each with arrays `c`, `s`,
    /// `t`, `u`, `v` of equal length (exponents of J, P/D, Ae/A0 and Z, integers 0…10).
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let root = tf::parse_table(text)?;
        Ok(Self { kt: parse_terms(&root, "kt")?, kq: parse_terms(&root, "kq")? })
    }

    /// Number of terms of the K_T and K_Q polynomials.
    pub fn term_counts(&self) -> (usize, usize) {
        (self.kt.len(), self.kq.len())
    }

    /// The polynomials at one screw geometry, as cubics in J. Errors if the geometry is
    /// outside the validity range ([`BLADES_RANGE`], [`EAR_RANGE`], [`PD_RANGE`]).
    pub fn screw(&self, geometry: ScrewGeometry) -> Result<BSeriesScrew> {
        check_range("Z (B-series polynomial)", geometry.blades, BLADES_RANGE)?;
        check_range("Ae/A0 (B-series polynomial)", geometry.ear, EAR_RANGE)?;
        check_range("P/D (B-series polynomial)", geometry.pd, PD_RANGE)?;
        Ok(BSeriesScrew { geometry, kt: collapse(&self.kt, geometry), kq: collapse(&self.kq, geometry) })
    }

    /// K_T at advance ratio `j` for `geometry` (convenience for [`Self::screw`]).
    pub fn kt(&self, j: f64, geometry: ScrewGeometry) -> Result<f64> {
        Ok(self.screw(geometry)?.kt(j))
    }

    /// K_Q at advance ratio `j` for `geometry` (convenience for [`Self::screw`]).
    pub fn kq(&self, j: f64, geometry: ScrewGeometry) -> Result<f64> {
        Ok(self.screw(geometry)?.kq(j))
    }
}

/// B-series K_T(J) and K_Q(J) of one screw (Rn = 2·10⁶).
#[derive(Debug, Clone, PartialEq)]
pub struct BSeriesScrew {
    geometry: ScrewGeometry,
    kt: Polynomial,
    kq: Polynomial,
}

impl BSeriesScrew {
    /// The screw geometry.
    pub fn geometry(&self) -> ScrewGeometry {
        self.geometry
    }

    /// Thrust coefficient K_T = T/(ρn²D⁴) at advance ratio `j` = V_a/(nD).
    pub fn kt(&self, j: f64) -> f64 {
        self.kt.value(j)
    }

    /// Torque coefficient K_Q = Q/(ρn²D⁵) at advance ratio `j`.
    pub fn kq(&self, j: f64) -> f64 {
        self.kq.value(j)
    }

    /// K_T as a polynomial in J.
    pub fn kt_polynomial(&self) -> &Polynomial {
        &self.kt
    }

    /// K_Q as a polynomial in J.
    pub fn kq_polynomial(&self) -> &Polynomial {
        &self.kq
    }

    /// Open-water efficiency η_0 = J·K_T/(2π·K_Q).
    pub fn efficiency(&self, j: f64) -> f64 {
        j * self.kt(j) / (2.0 * std::f64::consts::PI * self.kq(j))
    }

    /// J_0, the first advance ratio in [0, 3] where K_T = 0.
    pub fn j0(&self) -> Result<f64> {
        first_root(|j| self.kt(j), 0.0, 3.0, 0.005)
            .ok_or_else(|| PropellerError::NoRoot { what: "K_T(J) of the B-series polynomial".into(), j_max: 3.0 })
    }
}

fn check_range(field: &str, value: f64, (min, max): (f64, f64)) -> Result<()> {
    if value >= min && value <= max { Ok(()) } else { Err(PropellerError::OutOfRange { field: field.to_owned(), value, min, max }) }
}

fn collapse(terms: &[Term], g: ScrewGeometry) -> Polynomial {
    let degree = terms.iter().map(|t| t.s).max().unwrap_or(0) as usize;
    let mut c = vec![0.0; degree + 1];
    for t in terms {
        // Exponents are at most 10 (checked when parsing), so the i32 casts are exact.
        c[t.s as usize] += t.c * g.pd.powi(t.t as i32) * g.ear.powi(t.u as i32) * g.blades.powi(t.v as i32);
    }
    Polynomial::new(&c)
}

fn parse_terms(root: &toml::Table, key: &str) -> Result<Vec<Term>> {
    let t = tf::table(root, "", key)?;
    let c = tf::numbers(t, key, "c")?;
    let n = c.len();
    if n == 0 {
        return Err(PropellerError::Invalid { field: format!("{key}.c"), reason: "no terms".into() });
    }
    let s = tf::exponents(t, key, "s", n, 10)?;
    let tt = tf::exponents(t, key, "t", n, 10)?;
    let u = tf::exponents(t, key, "u", n, 10)?;
    let v = tf::exponents(t, key, "v", n, 10)?;
    Ok((0..n).map(|i| Term { c: c[i], s: s[i], t: tt[i], u: u[i], v: v[i] }).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    const POLY: &str = include_str!("../../../assets/propellers/bseries_poly.toml");
    const RODDY: &str = include_str!("../../../assets/propellers/bseries_4q_roddy.toml");

    fn poly() -> BSeriesPoly {
        BSeriesPoly::from_toml_str(POLY).unwrap()
    }

    fn g(blades: f64, ear: f64, pd: f64) -> ScrewGeometry {
        ScrewGeometry { blades, ear, pd }
    }

    /// Direct evaluation of the sum, term by term, as a cross-check of the collapse to J.
    fn direct(terms: &[Term], j: f64, g: ScrewGeometry) -> f64 {
        terms.iter().map(|t| t.c * j.powi(t.s as i32) * g.pd.powi(t.t as i32) * g.ear.powi(t.u as i32) * g.blades.powi(t.v as i32)).sum()
    }

    #[test]
    fn term_counts() {
        assert_eq!(poly().term_counts(), (39, 47));
    }

    #[test]
    // 0.4343 is the file's 10 K_Q(0.5) check value, not log10(e).
    #[allow(clippy::approx_constant)]
    fn header_check_values_b4_70() {
        let s = poly().screw(g(4.0, 0.70, 1.0)).unwrap();
        assert!((s.kt(0.0) - 0.4547).abs() < 5e-5, "{}", s.kt(0.0));
        assert!((10.0 * s.kq(0.0) - 0.6754).abs() < 5e-5, "{}", s.kq(0.0));
        assert!((s.kt(0.5) - 0.2710).abs() < 5e-5, "{}", s.kt(0.5));
        assert!((10.0 * s.kq(0.5) - 0.4343).abs() < 5e-5, "{}", s.kq(0.5));
        let p = poly();
        for j in [0.0, 0.3, 0.8] {
            assert!((s.kt(j) - direct(&p.kt, j, s.geometry())).abs() < 1e-14);
            assert!((s.kq(j) - direct(&p.kq, j, s.geometry())).abs() < 1e-14);
        }
    }

    #[test]
    fn kvlcc2_equivalent_b4_43() {
        // models.md 3.6: Z 4, Ae/A0 0.431, P/D 0.721 -> KQ(0) = 0.0312, KT(0) = 0.2923.
        // The polynomial gives KQ(0) = 0.031146 (0.0311 to 4 decimals): within 0.2 % of the
        // quoted 0.0312, which is a rounding in the reference, not a different formula (the
        // file's kq0_poly values of all 14 screws are reproduced to 5 decimals below).
        let s = poly().screw(g(4.0, 0.431, 0.721)).unwrap();
        assert!((s.kq(0.0) - 0.031146).abs() < 1e-6, "{}", s.kq(0.0));
        assert!((s.kq(0.0) / 0.0312 - 1.0).abs() < 0.002, "{}", s.kq(0.0));
        assert!((s.kt(0.0) - 0.2923).abs() < 5e-5, "{}", s.kt(0.0));
        let j0 = s.j0().unwrap();
        assert!(s.kt(j0).abs() < 1e-12 && j0 > 0.6 && j0 < 0.9, "{j0}");
        // Efficiency is positive and below 1 between 0 and J_0.
        let eta = s.efficiency(0.5);
        assert!(eta > 0.3 && eta < 0.8, "{eta}");
    }

    #[test]
    fn matches_kt0_poly_of_the_roddy_file() {
        // The Roddy file lists the B-series polynomial at J = 0 for each of its 14 screws.
        let t: toml::Table = RODDY.parse().unwrap();
        let props = t["propellers"].as_table().unwrap();
        let p = poly();
        let mut n = 0;
        for (name, v) in props {
            let v = v.as_table().unwrap();
            let num = |k: &str| tf::value_as_f64(&v[k], k).unwrap();
            let s = p.screw(g(num("blades"), num("ear"), num("pd"))).unwrap();
            assert!((s.kt(0.0) - num("kt0_poly")).abs() < 5e-5, "{name} KT0 {}", s.kt(0.0));
            assert!((s.kq(0.0) - num("kq0_poly")).abs() < 5e-6, "{name} KQ0 {}", s.kq(0.0));
            n += 1;
        }
        assert_eq!(n, 14);
    }

    #[test]
    fn out_of_range_geometry_is_an_error() {
        let p = poly();
        for (geo, field) in [
            (g(4.0, 0.7, 1.5), "P/D"),
            (g(4.0, 0.7, 0.45), "P/D"),
            (g(8.0, 0.7, 1.0), "Z"),
            (g(4.0, 0.2, 1.0), "Ae/A0"),
            (g(4.0, f64::NAN, 1.0), "Ae/A0"),
        ] {
            let e = p.screw(geo).unwrap_err();
            assert!(matches!(&e, PropellerError::OutOfRange { field: f, .. } if f.contains(field)), "{e}");
        }
        assert!(p.kt(0.0, g(4.0, 0.7, 1.41)).is_err());
    }

    #[test]
    fn bad_data_is_reported() {
        let e = BSeriesPoly::from_toml_str("[kt]\nc = [1.0]\ns = [0]\nt = [0]\nu = [0]\nv = [0]").unwrap_err();
        assert!(e.to_string().contains("kq"), "{e}");
        let bad = POLY.replacen("s = [0, 1, 0, 0, 2,", "s = [1, 0, 0, 2,", 1);
        let e = BSeriesPoly::from_toml_str(&bad).unwrap_err();
        assert!(matches!(&e, PropellerError::LengthMismatch { field, expected: 39, found: 38 } if field == "kt.s"), "{e}");
        let bad = POLY.replacen("c = [0.00880496,", "c = [inf,", 1);
        let e = BSeriesPoly::from_toml_str(&bad).unwrap_err();
        assert!(e.to_string().contains("kt.c[0]"), "{e}");
        let bad = POLY.replacen("t = [0, 0, 1, 2,", "t = [0, 0, 1.5, 2,", 1);
        let e = BSeriesPoly::from_toml_str(&bad).unwrap_err();
        assert!(e.to_string().contains("kt.t[2]"), "{e}");
    }
}
