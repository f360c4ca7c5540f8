//! Evaluation of an exercise's criteria over the recorded rows: the measured value in the
//! criterion's unit, the verdict, and the first time the criterion was breached.
//!
//! A criterion is either a *limit* (a peak at most, a station error at most, no contact) —
//! breached at the first row that breaks it — or an *achievement* (a steering force held for at
//! least 60 s, an arrest within 1 100 s) — breached when it can no longer be met: at the end of its
//! phase, or for a time limit at the phase's start plus that limit. Row times are the recorded
//! ones; a duration is measured between row times (1 s rows resolve 1 s).

use super::file::{Comparison, Criterion, Measure, Phase, Stat};
use super::series::Series;
use super::triggers::{holds, station_offset};

/// What a criterion came to.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// Measured value in the criterion's unit (`None`: its phase never came, or the condition
    /// it times was never met).
    pub value: Option<f64>,
    /// Met.
    pub passed: bool,
    /// First time it was breached [s].
    pub first_breach_s: Option<f64>,
    /// Close to its limit (amber on screen) without being broken.
    pub warning: bool,
}

/// The rows of a phase: index range and the phase's start time.
fn phase_rows(c: &Criterion, s: &Series, fired: &[Option<f64>], trigger_ids: &[&str]) -> Option<(std::ops::Range<usize>, f64)> {
    let n = s.t.len();
    let fire = |id: &str| trigger_ids.iter().position(|t| *t == id).and_then(|k| fired[k]);
    match &c.phase {
        Phase::Whole => (n > 0).then(|| (0..n, s.t[0])),
        Phase::Before(id) => {
            let end = fire(id).map_or(n, |t0| s.t.partition_point(|t| *t < t0));
            (end > 0).then(|| (0..end, s.t[0]))
        }
        Phase::After { trigger, for_s } => {
            let t0 = fire(trigger)?;
            let start = s.t.partition_point(|t| *t < t0);
            let end = for_s.map_or(n, |d| s.t.partition_point(|t| *t <= t0 + d));
            Some((start..end.max(start), t0))
        }
    }
}

fn ok(cmp: Comparison, value: f64, threshold: f64) -> bool {
    match cmp {
        Comparison::AtMost => value <= threshold,
        Comparison::AtLeast => value >= threshold,
    }
}

/// Running statistic of a sequence of samples; `limit` tells whether a breach can be dated at
/// the first sample that breaks it (the statistic only moves towards the threshold).
struct Running {
    stat: Stat,
    value: Option<f64>,
    sum_sq: f64,
    n: usize,
}

impl Running {
    fn new(stat: Stat) -> Self {
        Self { stat, value: None, sum_sq: 0.0, n: 0 }
    }

    fn push(&mut self, x: f64) {
        self.n += 1;
        self.sum_sq += x * x;
        self.value = Some(match (self.stat, self.value) {
            (_, None) if self.stat != Stat::Rms => {
                if self.stat == Stat::MaxAbs {
                    x.abs()
                } else {
                    x
                }
            }
            (Stat::Max, Some(v)) => v.max(x),
            (Stat::Min, Some(v)) => v.min(x),
            (Stat::MaxAbs, Some(v)) => v.max(x.abs()),
            _ => (self.sum_sq / self.n as f64).sqrt(),
        });
    }

    /// True when the statistic moves monotonically towards breaking `cmp` (max at most, min at
    /// least): its first breaking sample dates the breach.
    fn dates_breach(&self, cmp: Comparison) -> bool {
        matches!((self.stat, cmp), (Stat::Max | Stat::MaxAbs, Comparison::AtMost) | (Stat::Min, Comparison::AtLeast))
    }
}

/// Evaluates a criterion. `fired`: each trigger's firing time (in the order of `trigger_ids`).
pub fn evaluate(c: &Criterion, s: &Series, fired: &[Option<f64>], trigger_ids: &[&str]) -> Outcome {
    let Some((rows, t0)) = phase_rows(c, s, fired, trigger_ids) else {
        return Outcome { value: None, passed: false, first_breach_s: None, warning: false };
    };
    let thr = c.threshold;
    let k = c.scale;
    let t_end = if rows.is_empty() { t0 } else { s.t[rows.end - 1] };
    let mut breach = None;
    let value: Option<f64> = match &c.measure {
        Measure::Peak { channel, stat } => {
            let x = s.channel(channel).unwrap_or(&[]);
            statistic(*stat, rows.clone().map(|i| (s.t[i], x[i] * k)), c.comparison, thr, &mut breach)
        }
        Measure::StationError { vessel, ship, station_m, stat } => {
            let samples = rows
                .clone()
                .filter_map(|i| station_offset(s, vessel, ship, i).map(|(x, y)| (s.t[i], (x - station_m[0]).hypot(y - station_m[1]) * k)));
            statistic(*stat, samples, c.comparison, thr, &mut breach)
        }
        Measure::HeadingDeviation { vessel, stat } => {
            let psi = s.channel(&format!("{vessel}_psi_deg")).unwrap_or(&[]);
            let psi0 = rows.clone().next().map(|i| psi[i]);
            let samples = rows
                .clone()
                .filter_map(|i| psi0.map(|p0| (s.t[i], tugsim_sim::units::wrap_to_pi((psi[i] - p0).to_radians()).to_degrees().abs() * k)));
            statistic(*stat, samples, c.comparison, thr, &mut breach)
        }
        Measure::Held { channel, above, level } => {
            let x = s.channel(channel).unwrap_or(&[]);
            let (mut best, mut since) = (0.0f64, None::<f64>);
            for i in rows.clone() {
                let on = if *above { x[i] >= *level } else { x[i] <= *level };
                if on {
                    let start = *since.get_or_insert(s.t[i]);
                    best = best.max((s.t[i] - start) * k);
                    if c.comparison == Comparison::AtMost && breach.is_none() && best > thr {
                        breach = Some(s.t[i]);
                    }
                } else {
                    since = None;
                }
            }
            Some(best)
        }
        Measure::TimeBeyond { channel, above, level } => {
            let x = s.channel(channel).unwrap_or(&[]);
            let mut total = 0.0;
            for i in rows.clone().skip(1) {
                let was = if *above { x[i - 1] > *level } else { x[i - 1] < *level };
                if was {
                    total += (s.t[i] - s.t[i - 1]) * k;
                    if c.comparison == Comparison::AtMost && breach.is_none() && total > thr {
                        breach = Some(s.t[i]);
                    }
                }
            }
            Some(total)
        }
        Measure::TimeTo { until } => {
            let met = rows.clone().find(|&i| holds(until, s, i)).map(|i| s.t[i]);
            let v = met.map(|t| (t - t0) * k);
            if c.comparison == Comparison::AtMost && !v.is_some_and(|v| v <= thr) {
                // Not met within the limit: breached when the limit ran out, or at the end if
                // the run stopped before it did.
                let deadline = t0 + thr / k;
                breach = Some(if t_end >= deadline || met.is_some() { deadline } else { t_end });
            }
            if c.comparison == Comparison::AtLeast && v.is_some_and(|v| v < thr) {
                breach = met;
            }
            v
        }
        Measure::DistanceTo { vessel, until } => {
            let (x, y) = (s.channel(&format!("{vessel}_x_m")).unwrap_or(&[]), s.channel(&format!("{vessel}_y_m")).unwrap_or(&[]));
            let start = rows.clone().next();
            let mut v = None;
            for i in rows.clone() {
                let Some(i0) = start else { break };
                let d = (x[i] - x[i0]).hypot(y[i] - y[i0]) * k;
                if c.comparison == Comparison::AtMost && breach.is_none() && d > thr {
                    breach = Some(s.t[i]);
                }
                if holds(until, s, i) {
                    v = Some(d);
                    break;
                }
            }
            v
        }
        Measure::Events { matches } => {
            let t1 = match &c.phase {
                Phase::After { for_s: Some(d), .. } => t0 + d,
                Phase::Before(_) if rows.end < s.t.len() => s.t[rows.end],
                _ => f64::INFINITY,
            };
            let mut n = 0.0;
            // Case does not matter: the log writes "TOWLINE PARTED", an instructor "parted".
            let wanted = matches.to_lowercase();
            for (t, m) in &s.events {
                if *t + 1e-9 >= t0 && *t <= t1 && m.to_lowercase().contains(&wanted) {
                    n += 1.0;
                    if c.comparison == Comparison::AtMost && breach.is_none() && n * k > thr {
                        breach = Some(*t);
                    }
                }
            }
            Some(n * k)
        }
    };
    let passed = value.is_some_and(|v| ok(c.comparison, v, thr));
    if !passed && breach.is_none() {
        // An achievement not reached: breached at the end of its phase.
        breach = Some(t_end);
    }
    let warning = passed && c.comparison == Comparison::AtMost && thr > 0.0 && value.is_some_and(|v| v >= c.warn_fraction * thr);
    Outcome { value, passed, first_breach_s: if passed { None } else { breach }, warning }
}

/// A statistic over (time, value) samples; dates the breach at the first sample that breaks a
/// limit.
fn statistic(stat: Stat, samples: impl Iterator<Item = (f64, f64)>, cmp: Comparison, thr: f64, breach: &mut Option<f64>) -> Option<f64> {
    let mut r = Running::new(stat);
    for (t, x) in samples {
        r.push(x);
        if breach.is_none() && r.dates_breach(cmp) && r.value.is_some_and(|v| !ok(cmp, v, thr)) {
            *breach = Some(t);
        }
    }
    r.value
}
