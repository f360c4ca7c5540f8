//! Fixed-step classical Runge–Kutta (RK4) integration of a flat state vector
//! (models.md §2.4: RK4, dt = 0.02 s by default).
//!
//! The integrator owns its stage buffers, so a step allocates nothing. It is deterministic: the
//! same state, system and step give bit-identical results.

/// A system of first-order ODEs ẋ = f(t, x). `derivative` may update internal caches (for example
/// the catenary warm start) but must be a deterministic function of its inputs and those caches.
pub trait OdeSystem {
    /// Writes ẋ = f(t, x) into `dx` (same length as `x`).
    fn derivative(&mut self, t: f64, x: &[f64], dx: &mut [f64]);
}

/// RK4 stage buffers for a state of fixed dimension.
#[derive(Clone, Debug, Default)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    tmp: Vec<f64>,
}

impl Rk4 {
    /// Buffers for an `n`-dimensional state.
    pub fn new(n: usize) -> Self {
        Self { k1: vec![0.0; n], k2: vec![0.0; n], k3: vec![0.0; n], k4: vec![0.0; n], tmp: vec![0.0; n] }
    }

    /// Dimension of the state the buffers were sized for.
    pub fn dimension(&self) -> usize {
        self.k1.len()
    }

    /// Advances `x` from `t` to `t + dt` in place.
    pub fn step<S: OdeSystem + ?Sized>(&mut self, system: &mut S, t: f64, dt: f64, x: &mut [f64]) {
        let n = x.len();
        if self.k1.len() != n {
            *self = Self::new(n);
        }
        let stage = |tmp: &mut [f64], x: &[f64], k: &[f64], h: f64| {
            for ((t, xi), ki) in tmp.iter_mut().zip(x).zip(k) {
                *t = xi + h * ki;
            }
        };
        system.derivative(t, x, &mut self.k1);
        stage(&mut self.tmp, x, &self.k1, 0.5 * dt);
        system.derivative(t + 0.5 * dt, &self.tmp, &mut self.k2);
        stage(&mut self.tmp, x, &self.k2, 0.5 * dt);
        system.derivative(t + 0.5 * dt, &self.tmp, &mut self.k3);
        stage(&mut self.tmp, x, &self.k3, dt);
        system.derivative(t + dt, &self.tmp, &mut self.k4);
        for (i, xi) in x.iter_mut().enumerate() {
            *xi += dt / 6.0 * (self.k1[i] + 2.0 * self.k2[i] + 2.0 * self.k3[i] + self.k4[i]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Oscillator {
        omega: f64,
    }

    impl OdeSystem for Oscillator {
        fn derivative(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) {
            dx[0] = x[1];
            dx[1] = -self.omega * self.omega * x[0];
        }
    }

    /// RK4 is fourth order: halving dt divides the global error by about 16.
    #[test]
    fn fourth_order_convergence() {
        let err = |dt: f64| {
            let mut s = Oscillator { omega: 1.3 };
            let mut rk = Rk4::new(2);
            let mut x = [1.0, 0.0];
            let n = (10.0 / dt).round() as usize;
            for i in 0..n {
                rk.step(&mut s, i as f64 * dt, dt, &mut x);
            }
            (x[0] - (1.3f64 * 10.0).cos()).abs()
        };
        let ratio = err(0.02) / err(0.01);
        assert!((ratio - 16.0).abs() < 1.5, "ratio {ratio}");
    }
}
