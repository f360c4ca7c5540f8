//! When an exercise's triggers fire. A fixed time is rounded to the step its commands apply at;
//! a time "at random in a window" is drawn from a ChaCha8 stream seeded by the file's `seed`
//! (the same seed gives the same time on every machine and every run, so a retake meets the
//! same failure); a condition ("when the tug has held station for 60 s") is tested on the
//! recorded rows, so that the assessment of a run folder finds the same moment the live run did.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use super::file::{Exercise, Fire, Test};
use super::series::Series;

/// The drawn time of a window trigger [s], before rounding to a step.
pub fn window_time(from_s: f64, to_s: f64, seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // 53 random bits: uniform in [0, 1).
    let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    from_s + u * (to_s - from_s)
}

/// A fixed or drawn time at the step it applies at [s].
fn on_step(t: f64, dt: f64) -> f64 {
    (t / dt).round() * dt
}

/// The value of a test at row `i` of a series: true when it holds.
pub fn holds(test: &Test, s: &Series, i: usize) -> bool {
    match test {
        Test::Level { channel, above, level } => {
            let Some(v) = s.channel(channel).map(|c| c[i]) else { return false };
            if *above { v > *level } else { v < *level }
        }
        Test::Station { vessel, ship, station_m, within_m } => {
            station_offset(s, vessel, ship, i).is_some_and(|(x, y)| (x - station_m[0]).hypot(y - station_m[1]) <= *within_m)
        }
    }
}

/// A vessel's position in another's horizontal body frame at row `i` (x forward, y to
/// starboard, about its origin) [m].
pub fn station_offset(s: &Series, vessel: &str, ship: &str, i: usize) -> Option<(f64, f64)> {
    let get = |v: &str, c: &str| s.channel(&format!("{v}_{c}")).map(|x| x[i]);
    let (dx, dy) = (get(vessel, "x_m")? - get(ship, "x_m")?, get(vessel, "y_m")? - get(ship, "y_m")?);
    let (sin, cos) = get(ship, "psi_deg")?.to_radians().sin_cos();
    Some((cos * dx + sin * dy, -sin * dx + cos * dy))
}

/// The triggers of a run as they fire.
#[derive(Clone, Debug)]
pub struct TriggerClock {
    /// Time each trigger fires (or fired) [s]: known from the start for fixed and window
    /// triggers, set when the condition holds for the others.
    planned: Vec<Option<f64>>,
    conditional: Vec<bool>,
    holding_since: Vec<Option<f64>>,
}

impl TriggerClock {
    /// The clock of an exercise run stepping at `dt_s`.
    pub fn new(ex: &Exercise, dt_s: f64) -> Self {
        let planned = ex
            .triggers
            .iter()
            .map(|t| match &t.fire {
                Fire::At(at) => Some(on_step(*at, dt_s)),
                Fire::Window { from_s, to_s, seed } => Some(on_step(window_time(*from_s, *to_s, *seed), dt_s)),
                Fire::When(_) => None,
            })
            .collect();
        let conditional = ex.triggers.iter().map(|t| matches!(t.fire, Fire::When(_))).collect();
        Self { planned, conditional, holding_since: vec![None; ex.triggers.len()] }
    }

    /// Tests the conditions on the series' newest row; returns the triggers that fire there.
    pub fn on_row(&mut self, ex: &Exercise, s: &Series) -> Vec<usize> {
        let Some(i) = s.t.len().checked_sub(1) else { return Vec::new() };
        let t = s.t[i];
        let mut fired = Vec::new();
        for (k, trig) in ex.triggers.iter().enumerate() {
            let Fire::When(c) = &trig.fire else { continue };
            if self.planned[k].is_some() {
                continue;
            }
            if holds(&c.test, s, i) {
                let since = *self.holding_since[k].get_or_insert(t);
                if t - since >= c.for_s {
                    self.planned[k] = Some(t);
                    fired.push(k);
                }
            } else {
                self.holding_since[k] = None;
            }
        }
        fired
    }

    /// When each trigger fired, as of time `now_s` (a planned time still ahead has not).
    pub fn fired_by(&self, now_s: f64) -> Vec<Option<f64>> {
        self.planned.iter().map(|p| p.filter(|t| *t <= now_s + 1e-9)).collect()
    }

    /// Planned times of the fixed and window triggers (for scheduling their commands at start).
    pub fn planned(&self, k: usize) -> Option<f64> {
        if self.conditional[k] { None } else { self.planned[k] }
    }

    /// Replays the conditions over a whole recorded series (the assessment of a folder).
    pub fn over(ex: &Exercise, dt_s: f64, s: &Series) -> Self {
        let mut clock = Self::new(ex, dt_s);
        let mut prefix =
            Series { channels: s.channels.clone(), t: Vec::new(), values: vec![Vec::new(); s.channels.len()], events: Vec::new() };
        for i in 0..s.t.len() {
            prefix.t.push(s.t[i]);
            for (k, col) in s.values.iter().enumerate() {
                prefix.values[k].push(col[i]);
            }
            clock.on_row(ex, &prefix);
        }
        clock
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_window_time_is_reproducible_and_inside_its_window() {
        let a = window_time(60.0, 240.0, 7);
        assert_eq!(a.to_bits(), window_time(60.0, 240.0, 7).to_bits());
        assert!((60.0..240.0).contains(&a));
        let draws: Vec<f64> = (0..2000).map(|s| window_time(0.0, 1.0, s)).collect();
        assert!(draws.iter().all(|u| (0.0..1.0).contains(u)));
        // Uniform: the mean of 2000 draws within 3 standard errors of 1/2.
        let mean = draws.iter().sum::<f64>() / draws.len() as f64;
        assert!((mean - 0.5).abs() < 3.0 * (1.0 / 12.0f64 / 2000.0).sqrt(), "mean {mean}");
        assert_ne!(window_time(60.0, 240.0, 8).to_bits(), a.to_bits());
    }
}
