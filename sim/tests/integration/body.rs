//! Closed forms of the 6-DOF rigid body: free-decay periods, energy conservation.

use glam::DVec3;
use tugsim_sim::body::Body6;
use tugsim_sim::hydrostatics::{Restoring, RollRestoring};
use tugsim_sim::integrator::{OdeSystem, Rk4};
use tugsim_sim::kinematics::eta_dot;
use tugsim_sim::linalg::{Mat6, ZERO6};
use tugsim_sim::rigid_body::{MassProperties, kirchhoff_coriolis};

/// A body with every coupling removed (G at CO, centre of flotation at CO): each DOF is a
/// single oscillator with period 2π√((M_ii + A_ii)/C_ii).
fn decoupled_body(damped: bool) -> Body6 {
    let mass = MassProperties { mass_kg: 9.0e5, cg_m: DVec3::ZERO, gyradius_m: DVec3::new(4.4, 7.6, 7.6) };
    let mut m_a = ZERO6;
    for (i, a) in [9.0e4, 8.4e5, 1.6e6, 5.1e6, 9.6e7, 4.4e7].into_iter().enumerate() {
        m_a[i][i] = a;
    }
    let restoring = Restoring {
        g33_n_m: 3.4e6,
        g35_n: 0.0,
        g55_nm: 2.1e8,
        displacement_weight_n: 1025.0 * 9.81 * 884.5,
        gm_t_m: 2.18,
        roll: RollRestoring::Linear,
    };
    let z = if damped { 0.2 } else { 0.0 };
    Body6::new(mass, m_a, restoring, z, z).expect("spd")
}

/// Free motion of a body: no forcing, added-mass Coriolis in full Kirchhoff form (ideal fluid).
struct FreeBody<'a> {
    body: &'a Body6,
}

impl OdeSystem for FreeBody<'_> {
    fn derivative(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) {
        let eta = [x[0], x[1], x[2], x[3], x[4], x[5]];
        let nu = [x[6], x[7], x[8], x[9], x[10], x[11]];
        let c_a = kirchhoff_coriolis(&self.body.m_a, &nu);
        let nu_dot = self.body.acceleration(&eta, &nu, &[0.0; 6], &c_a);
        dx[..6].copy_from_slice(&eta_dot(&eta, &nu));
        dx[6..].copy_from_slice(&nu_dot);
    }
}

/// Period of the oscillation of state `dof` from successive upward zero crossings.
fn measured_period(body: &Body6, dof: usize, amplitude: f64, dt: f64, duration: f64) -> f64 {
    let mut x = [0.0; 12];
    x[dof] = amplitude;
    let mut sys = FreeBody { body };
    let mut rk = Rk4::new(12);
    let mut crossings = Vec::new();
    let mut t = 0.0;
    let n = (duration / dt) as usize;
    for _ in 0..n {
        let before = x[dof];
        rk.step(&mut sys, t, dt, &mut x);
        t += dt;
        if before < 0.0 && x[dof] >= 0.0 {
            crossings.push(t - dt * x[dof] / (x[dof] - before));
        }
    }
    assert!(crossings.len() >= 3, "too few crossings for dof {dof}");
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

#[test]
fn free_decay_periods_match_closed_forms() {
    let body = decoupled_body(false);
    let m = body.total_mass_matrix();
    let g44 = body.restoring.g44_nm();
    for (dof, c, amp) in [(2, body.restoring.g33_n_m, 0.05), (3, g44, 0.01), (4, body.restoring.g55_nm, 0.002)] {
        let expected = std::f64::consts::TAU * (m[dof][dof] / c).sqrt();
        let got = measured_period(&body, dof, amp, 0.01, 10.0 * expected);
        assert!((got / expected - 1.0).abs() < 0.01, "dof {dof}: {got} s vs closed form {expected} s");
    }
}

/// With damping ratio ζ the damped period is T_n/√(1 − ζ²): the damping terms are assembled
/// as B = 2ζ√(C(M + A)).
#[test]
fn damped_heave_period_matches_the_damped_closed_form() {
    let body = decoupled_body(true);
    let m = body.total_mass_matrix();
    let tn = std::f64::consts::TAU * (m[2][2] / body.restoring.g33_n_m).sqrt();
    let td = tn / (1.0f64 - 0.04).sqrt();
    let got = measured_period(&body, 2, 0.05, 0.005, 3.0 * tn);
    assert!((got / td - 1.0).abs() < 0.01, "{got} vs {td}");
}

fn energy(body: &Body6, x: &[f64; 12]) -> f64 {
    let nu = [x[6], x[7], x[8], x[9], x[10], x[11]];
    body.kinetic_energy_j(&nu)
}

/// A body in an ideal fluid with no damping, forcing or restoring (Kirchhoff's equations)
/// conserves its kinetic energy exactly; RK4 keeps it to 1e-8 over 10⁴ steps.
#[test]
fn zero_damping_zero_forcing_conserves_energy() {
    let mut body = decoupled_body(false);
    body.restoring.g33_n_m = 0.0;
    body.restoring.g55_nm = 0.0;
    body.restoring.gm_t_m = 0.0;
    // Couple everything: G off the origin and a full added-mass matrix.
    body.mass.cg_m = DVec3::new(1.2, 0.0, -0.6);
    let mut m_a: Mat6 = body.m_a;
    m_a[1][5] = 2.0e6;
    m_a[5][1] = 2.0e6;
    m_a[1][3] = -1.6e6;
    m_a[3][1] = -1.6e6;
    let body = Body6::new(body.mass.clone(), m_a, body.restoring.clone(), 0.0, 0.0).expect("spd");
    let mut x = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.0, -1.0, 0.2, 0.05, -0.02, 0.08];
    let e0 = energy(&body, &x);
    let mut sys = FreeBody { body: &body };
    let mut rk = Rk4::new(12);
    for i in 0..10_000 {
        rk.step(&mut sys, i as f64 * 0.02, 0.02, &mut x);
    }
    let e1 = energy(&body, &x);
    assert!(((e1 - e0) / e0).abs() < 1e-8, "energy drift {}", (e1 - e0) / e0);
    // It moved: the test is not trivially satisfied by a body at rest.
    assert!(x[0].abs() > 100.0);
}
