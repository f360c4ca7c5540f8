//! Kinematics of a 6-DOF vessel: η̇ = J(Θ)·ν with zyx Euler angles (Fossen 2011 ch. 2;
//! models.md §2.1; cybergalactic/MSS `GNC/eulerang.m`).
//!
//! Attitude is represented by **zyx Euler angles** Θ = [φ, θ, ψ] (roll, pitch, yaw). The
//! Euler-rate matrix T(Θ) is singular at θ = ±90°, which a surface vessel never reaches;
//! the simulator checks |θ| < 80° and stops with an error if it is ever exceeded.
//! NED earth frame, body x forward, y starboard, z down.

use glam::{DMat3, DVec3};

use crate::linalg::Vec6;

/// Rotation matrix R(Θ) = Rz(ψ)·Ry(θ)·Rx(φ): maps body-frame vectors to the NED frame
/// (`v_world = world_from_body · v_body`).
pub fn world_from_body(phi: f64, theta: f64, psi: f64) -> DMat3 {
    let (sf, cf) = crate::trig::sin_cos(phi);
    let (st, ct) = crate::trig::sin_cos(theta);
    let (sp, cp) = crate::trig::sin_cos(psi);
    // Columns of R (glam is column-major).
    DMat3::from_cols(
        DVec3::new(cp * ct, sp * ct, -st),
        DVec3::new(-sp * cf + cp * st * sf, cp * cf + sf * st * sp, ct * sf),
        DVec3::new(sp * sf + cp * cf * st, -cp * sf + st * sp * cf, ct * cf),
    )
}

/// Euler-angle rate matrix T(Θ): Θ̇ = T(Θ)·[p, q, r].
pub fn euler_rates(phi: f64, theta: f64, pqr: DVec3) -> DVec3 {
    let (sf, cf) = crate::trig::sin_cos(phi);
    let (st, ct) = crate::trig::sin_cos(theta);
    let tt = st / ct;
    DVec3::new(pqr.x + sf * tt * pqr.y + cf * tt * pqr.z, cf * pqr.y - sf * pqr.z, (sf * pqr.y + cf * pqr.z) / ct)
}

/// η̇ = J(Θ)·ν (the trigonometric functions are evaluated once for both blocks).
pub fn eta_dot(eta: &Vec6, nu: &Vec6) -> Vec6 {
    let (sf, cf) = crate::trig::sin_cos(eta[3]);
    let (st, ct) = crate::trig::sin_cos(eta[4]);
    let (sp, cp) = crate::trig::sin_cos(eta[5]);
    let (u, v, w) = (nu[0], nu[1], nu[2]);
    let (p, q, r) = (nu[3], nu[4], nu[5]);
    let tt = st / ct;
    [
        cp * ct * u + (-sp * cf + cp * st * sf) * v + (sp * sf + cp * cf * st) * w,
        sp * ct * u + (cp * cf + sf * st * sp) * v + (-cp * sf + st * sp * cf) * w,
        -st * u + ct * sf * v + ct * cf * w,
        p + sf * tt * q + cf * tt * r,
        cf * q - sf * r,
        (sf * q + cf * r) / ct,
    ]
}

/// Zyx Euler angles of a rotation matrix (inverse of [`world_from_body`] for |θ| < 90°).
pub fn euler_from_rotation(r: &DMat3) -> DVec3 {
    let r31 = r.col(0).z;
    let r32 = r.col(1).z;
    let r33 = r.col(2).z;
    let r21 = r.col(0).y;
    let r11 = r.col(0).x;
    DVec3::new(r32.atan2(r33), (-r31).clamp(-1.0, 1.0).asin(), r21.atan2(r11))
}

/// Position of a body-fixed point in the NED frame.
pub fn point_in_world(eta: &Vec6, point_in_body: DVec3) -> DVec3 {
    DVec3::new(eta[0], eta[1], eta[2]) + world_from_body(eta[3], eta[4], eta[5]) * point_in_body
}

/// NED velocity of a body-fixed point: R·(ν₁ + ν₂ × r).
pub fn point_velocity_in_world(eta: &Vec6, nu: &Vec6, point_in_body: DVec3) -> DVec3 {
    let v_body = DVec3::new(nu[0], nu[1], nu[2]) + DVec3::new(nu[3], nu[4], nu[5]).cross(point_in_body);
    world_from_body(eta[3], eta[4], eta[5]) * v_body
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_is_orthonormal_with_unit_determinant() {
        for &(f, t, p) in &[(0.1, -0.2, 2.5), (-0.4, 0.3, -1.0), (0.0, 0.0, 0.0)] {
            let r = world_from_body(f, t, p);
            let i = r.transpose() * r;
            let e = i - DMat3::IDENTITY;
            assert!(e.to_cols_array().iter().all(|x| x.abs() < 1e-14));
            assert!((r.determinant() - 1.0).abs() < 1e-14);
        }
    }

    #[test]
    fn euler_angles_round_trip() {
        for &(f, t, p) in &[(0.1, -0.2, 2.5), (-0.4, 0.3, -1.0), (0.7, 1.2, 3.0)] {
            let e = euler_from_rotation(&world_from_body(f, t, p));
            assert!((e.x - f).abs() < 1e-12 && (e.y - t).abs() < 1e-12 && (e.z - p).abs() < 1e-12);
        }
    }

    #[test]
    fn eta_dot_equals_the_matrix_form() {
        let eta = [1.0, 2.0, 0.1, 0.2, -0.15, 2.2];
        let nu = [3.0, -0.5, 0.1, 0.02, -0.01, 0.05];
        let lin = world_from_body(eta[3], eta[4], eta[5]) * DVec3::new(nu[0], nu[1], nu[2]);
        let ang = euler_rates(eta[3], eta[4], DVec3::new(nu[3], nu[4], nu[5]));
        let d = eta_dot(&eta, &nu);
        let expected = [lin.x, lin.y, lin.z, ang.x, ang.y, ang.z];
        for i in 0..6 {
            assert!((d[i] - expected[i]).abs() < 1e-14, "{i}");
        }
    }

    #[test]
    fn body_world_round_trip_of_a_vector() {
        let r = world_from_body(0.3, -0.1, 1.9);
        let v = DVec3::new(3.0, -1.0, 0.5);
        assert!((r.transpose() * (r * v) - v).length() < 1e-14);
    }

    /// Integrating Θ̇ = T(Θ)ω with RK4 must give the same attitude as integrating the rotation
    /// matrix Ṙ = R·S(ω) directly (Appendix B: "J from integrating the attitude matches J(Θ)").
    #[test]
    fn integrated_euler_rates_match_rotation_matrix_integration() {
        let omega = |t: f64| DVec3::new(0.2 * (0.5 * t).sin(), 0.1 * (0.3 * t).cos(), 0.15);
        let dt = 1e-3;
        let mut theta = DVec3::new(0.05, -0.02, 0.3);
        let mut r = world_from_body(theta.x, theta.y, theta.z);
        let mut t = 0.0;
        for _ in 0..10_000 {
            let f = |th: DVec3, tt: f64| euler_rates(th.x, th.y, omega(tt));
            let k1 = f(theta, t);
            let k2 = f(theta + 0.5 * dt * k1, t + 0.5 * dt);
            let k3 = f(theta + 0.5 * dt * k2, t + 0.5 * dt);
            let k4 = f(theta + dt * k3, t + dt);
            theta += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            let g = |rr: DMat3, tt: f64| rr * crate::linalg::skew(omega(tt));
            let l1 = g(r, t);
            let l2 = g(r + l1 * (0.5 * dt), t + 0.5 * dt);
            let l3 = g(r + l2 * (0.5 * dt), t + 0.5 * dt);
            let l4 = g(r + l3 * dt, t + dt);
            r += (l1 + l2 * 2.0 + l3 * 2.0 + l4) * (dt / 6.0);
            t += dt;
        }
        let from_euler = world_from_body(theta.x, theta.y, theta.z);
        let e = from_euler - r;
        assert!(e.to_cols_array().iter().all(|x| x.abs() < 1e-8), "{e:?}");
    }
}
