//! Parametric tug hull geometry: piecewise-linear tables of canoe-body draught T(x), waterline
//! beam B(x) and skeg depth h_s(x) along the waterline length, the lateral-plane draught
//! T_lat(x) = T(x) + h_s(x), and the strip discretisation used by every hull-force integral
//! (models.md §4 and the default tables of §8.2; all hull-form values are assumptions [A]).
//!
//! x is measured from midship, positive forward, over [−L/2, L/2]. Strips are uniform with
//! their centres at x_i = −L/2 + (i + ½)·L/N.

/// A piecewise-linear function given by breakpoints (x ascending). Outside the table the end
/// values are held. Repeated x values make a step (the value to the right is used at the step).
#[derive(Clone, Debug, PartialEq)]
pub struct Table1d {
    x: Vec<f64>,
    y: Vec<f64>,
}

/// Why a table is not acceptable.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TableError {
    /// Lengths differ or fewer than two points.
    #[error("expected as many x as y values, at least two (got {0} and {1})")]
    Length(usize, usize),
    /// x not ascending.
    #[error("x values must be ascending (x[{0}] < x[{1}])")]
    NotAscending(usize, usize),
}

impl Table1d {
    /// A table from breakpoints.
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self, TableError> {
        if x.len() != y.len() || x.len() < 2 {
            return Err(TableError::Length(x.len(), y.len()));
        }
        if let Some(i) = (1..x.len()).find(|&i| x[i] < x[i - 1]) {
            return Err(TableError::NotAscending(i, i - 1));
        }
        Ok(Self { x, y })
    }

    /// Value at `x` (linear interpolation, end values held).
    pub fn at(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return self.y[0];
        }
        if x >= self.x[n - 1] {
            return self.y[n - 1];
        }
        let i = self.x.partition_point(|&xi| xi <= x).saturating_sub(1).min(n - 2);
        let (x0, x1) = (self.x[i], self.x[i + 1]);
        if x1 <= x0 {
            return self.y[i + 1];
        }
        self.y[i] + (self.y[i + 1] - self.y[i]) * (x - x0) / (x1 - x0)
    }

    /// Largest y.
    pub fn max(&self) -> f64 {
        self.y.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Hull geometry of a tug.
#[derive(Clone, Debug, PartialEq)]
pub struct HullGeometry {
    /// Waterline length L [m].
    pub length_m: f64,
    /// Canoe-body draught T(x) [m].
    pub draught: Table1d,
    /// Waterline beam B(x) [m].
    pub beam: Table1d,
    /// Skeg depth below the canoe body h_s(x) [m].
    pub skeg: Table1d,
    /// Number of strips.
    pub strips: usize,
}

/// The geometry sampled at the strip centres.
#[derive(Clone, Debug, PartialEq)]
pub struct Strips {
    /// Strip width [m].
    pub dx: f64,
    /// Strip centres x_i [m].
    pub x: Vec<f64>,
    /// Canoe-body draught T(x_i) [m].
    pub draught: Vec<f64>,
    /// Waterline beam B(x_i) [m].
    pub beam: Vec<f64>,
    /// Lateral-plane draught T_lat(x_i) = T + h_s [m].
    pub lateral_draught: Vec<f64>,
}

impl HullGeometry {
    /// Samples the tables at the strip centres.
    pub fn strips(&self) -> Strips {
        let n = self.strips.max(1);
        let dx = self.length_m / n as f64;
        let x: Vec<f64> = (0..n).map(|i| -0.5 * self.length_m + (i as f64 + 0.5) * dx).collect();
        let draught: Vec<f64> = x.iter().map(|&xi| self.draught.at(xi)).collect();
        let beam: Vec<f64> = x.iter().map(|&xi| self.beam.at(xi)).collect();
        let lateral_draught = x.iter().zip(&draught).map(|(&xi, &t)| t + self.skeg.at(xi)).collect();
        Strips { dx, x, draught, beam, lateral_draught }
    }

    /// Deepest point of the lateral plane (bottom of the skeg) [m].
    pub fn max_lateral_draught_m(&self) -> f64 {
        let s = self.strips();
        s.lateral_draught.iter().copied().fold(0.0, f64::max).max(self.draught.max())
    }
}

/// Hydrostatic particulars integrated from the waterline-beam table (models.md §4.5; KB by the
/// Morrish-type formula of cybergalactic/MSS `osv.m`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hydrostatics {
    /// Waterplane area A_wp = ∫B dx [m²].
    pub waterplane_area_m2: f64,
    /// Longitudinal centre of flotation x_F [m] (+ fwd).
    pub lcf_m: f64,
    /// Vertical centre of buoyancy above the canoe keel KB = (1/3)(2.5 T − ∇/A_wp) [m].
    pub kb_m: f64,
    /// Transverse metacentric radius BM_T = (∫B³/12 dx)/∇ [m].
    pub bm_t_m: f64,
    /// Longitudinal metacentric radius BM_L = (∫x²B dx − A_wp x_F²)/∇ [m].
    pub bm_l_m: f64,
}

impl Hydrostatics {
    /// Integrates the waterplane over the strips for displacement ∇ and midship draught T.
    pub fn from_strips(s: &Strips, displacement_m3: f64, draught_m: f64) -> Self {
        let awp: f64 = s.beam.iter().map(|b| b * s.dx).sum();
        let lcf = s.beam.iter().zip(&s.x).map(|(b, x)| b * x * s.dx).sum::<f64>() / awp;
        let it: f64 = s.beam.iter().map(|b| b.powi(3) / 12.0 * s.dx).sum();
        let il: f64 = s.beam.iter().zip(&s.x).map(|(b, x)| x * x * b * s.dx).sum::<f64>() - awp * lcf * lcf;
        Self {
            waterplane_area_m2: awp,
            lcf_m: lcf,
            kb_m: (2.5 * draught_m - displacement_m3 / awp) / 3.0,
            bm_t_m: it / displacement_m3,
            bm_l_m: il / displacement_m3,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_interpolates_holds_ends_and_steps() {
        let t = Table1d::new(vec![0.0, 2.0, 2.0, 4.0], vec![0.0, 0.0, 1.8, 1.8]).expect("table");
        assert_eq!(t.at(-1.0), 0.0);
        assert_eq!(t.at(1.999), 0.0);
        assert_eq!(t.at(2.001), 1.8);
        assert_eq!(t.at(9.0), 1.8);
        let u = Table1d::new(vec![0.0, 1.0], vec![2.0, 4.0]).expect("table");
        assert!((u.at(0.25) - 2.5).abs() < 1e-15);
        assert!(Table1d::new(vec![1.0, 0.0], vec![0.0, 0.0]).is_err());
    }
}
