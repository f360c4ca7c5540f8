//! Small fixed-size linear algebra for the 6-DOF equations: 6-vectors, 6×6 matrices,
//! the skew-symmetric cross-product matrix S(a) of Fossen (2011) §2.
//!
//! 3-vectors use `glam::DVec3`; 6-vectors are `[f64; 6]` ordered `[x, y, z, φ/K, θ/M, ψ/N]`
//! (Fossen's η, ν and τ ordering).

use glam::{DMat3, DVec3};

/// A 6-vector (η, ν or τ in Fossen's ordering).
pub type Vec6 = [f64; 6];
/// A 6×6 matrix stored by rows: `m[row][col]`.
pub type Mat6 = [[f64; 6]; 6];

/// The zero 6×6 matrix.
pub const ZERO6: Mat6 = [[0.0; 6]; 6];

/// Skew-symmetric matrix S(a) with S(a)·b = a × b (Fossen 2011, eq. 2.10).
pub fn skew(a: DVec3) -> DMat3 {
    // glam matrices are column-major: from_cols(c0, c1, c2).
    DMat3::from_cols(DVec3::new(0.0, a.z, -a.y), DVec3::new(-a.z, 0.0, a.x), DVec3::new(a.y, -a.x, 0.0))
}

/// Element (row, col) of a glam 3×3 matrix.
pub fn at(m: &DMat3, row: usize, col: usize) -> f64 {
    m.col(col)[row]
}

/// Writes a 3×3 block into a 6×6 matrix at (row0, col0).
pub fn set_block(m: &mut Mat6, row0: usize, col0: usize, block: &DMat3) {
    for r in 0..3 {
        for c in 0..3 {
            m[row0 + r][col0 + c] = at(block, r, c);
        }
    }
}

/// Matrix–vector product.
pub fn mul_vec(m: &Mat6, v: &Vec6) -> Vec6 {
    let mut out = [0.0; 6];
    for (o, row) in out.iter_mut().zip(m.iter()) {
        *o = row.iter().zip(v.iter()).map(|(a, b)| a * b).sum();
    }
    out
}

/// Matrix sum.
pub fn add(a: &Mat6, b: &Mat6) -> Mat6 {
    let mut out = ZERO6;
    for r in 0..6 {
        for c in 0..6 {
            out[r][c] = a[r][c] + b[r][c];
        }
    }
    out
}

/// Splits a 6-vector into its linear and angular halves.
pub fn split(v: &Vec6) -> (DVec3, DVec3) {
    (DVec3::new(v[0], v[1], v[2]), DVec3::new(v[3], v[4], v[5]))
}

/// Joins linear and angular halves into a 6-vector.
pub fn join(lin: DVec3, ang: DVec3) -> Vec6 {
    [lin.x, lin.y, lin.z, ang.x, ang.y, ang.z]
}

/// Inverse of a 6×6 matrix by Gauss–Jordan elimination with partial pivoting.
/// Returns `None` when the matrix is singular to working precision.
pub fn inverse(m: &Mat6) -> Option<Mat6> {
    let mut a = *m;
    let mut inv = ZERO6;
    for (i, row) in inv.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    let scale = m.iter().flat_map(|r| r.iter()).fold(0.0_f64, |acc, x| acc.max(x.abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    for col in 0..6 {
        let pivot = (col..6).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() <= 1e-14 * scale {
            return None;
        }
        a.swap(col, pivot);
        inv.swap(col, pivot);
        let d = a[col][col];
        for c in 0..6 {
            a[col][c] /= d;
            inv[col][c] /= d;
        }
        for r in 0..6 {
            if r != col {
                let f = a[r][col];
                if f != 0.0 {
                    for c in 0..6 {
                        a[r][c] -= f * a[col][c];
                        inv[r][c] -= f * inv[col][c];
                    }
                }
            }
        }
    }
    Some(inv)
}

/// True when the matrix is symmetric (to a relative tolerance) and positive definite
/// (its Cholesky factorisation exists).
#[allow(clippy::needless_range_loop)] // the Cholesky recurrences read as written in index form
pub fn is_symmetric_positive_definite(m: &Mat6) -> bool {
    let scale = m.iter().flat_map(|r| r.iter()).fold(0.0_f64, |acc, x| acc.max(x.abs()));
    for r in 0..6 {
        for c in 0..6 {
            if (m[r][c] - m[c][r]).abs() > 1e-9 * scale {
                return false;
            }
        }
    }
    let mut l = ZERO6;
    for i in 0..6 {
        for j in 0..=i {
            let mut s = m[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if s <= 0.0 {
                    return false;
                }
                l[i][i] = s.sqrt();
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skew_is_cross_product() {
        let a = DVec3::new(1.0, -2.0, 3.5);
        let b = DVec3::new(-0.3, 0.7, 2.0);
        let d = skew(a) * b - a.cross(b);
        assert!(d.length() < 1e-14);
    }

    #[test]
    #[allow(clippy::needless_range_loop)] // matrix indices
    fn inverse_times_matrix_is_identity() {
        let mut m = ZERO6;
        for r in 0..6 {
            for c in 0..6 {
                m[r][c] = 1.0 / (1.0 + (r + c) as f64) + if r == c { 3.0 } else { 0.0 };
            }
        }
        let inv = inverse(&m).expect("regular");
        for r in 0..6 {
            for c in 0..6 {
                let s: f64 = (0..6).map(|k| m[r][k] * inv[k][c]).sum();
                let e = if r == c { 1.0 } else { 0.0 };
                assert!((s - e).abs() < 1e-12);
            }
        }
        assert!(is_symmetric_positive_definite(&m));
    }

    #[test]
    fn singular_matrix_has_no_inverse() {
        let mut m = ZERO6;
        m[0][0] = 1.0;
        assert!(inverse(&m).is_none());
        assert!(!is_symmetric_positive_definite(&m));
    }
}
