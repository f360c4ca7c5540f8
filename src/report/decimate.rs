//! Thinning long series to what a chart can show, so a two-hour run at 10 Hz gives a small
//! report: a time history keeps, per pixel column, its smallest and largest value (in the order
//! they occur), so every peak stays visible; a track keeps a point once it has moved a fraction
//! of a pixel from the last one kept. Non-finite samples are dropped.

/// The samples `(t, v)` with `t` inside `range`, reduced to the minimum and maximum of each of
/// `columns` equal intervals of `range` (one point for a column with a single sample).
pub fn min_max_columns(t: &[f64], v: &[f64], range: (f64, f64), columns: usize) -> Vec<(f64, f64)> {
    let span = range.1 - range.0;
    let columns = columns.max(1);
    let mut out = Vec::new();
    // The column being filled: its index and its extreme samples.
    type Column = (usize, (f64, f64), (f64, f64));
    let mut current: Option<Column> = None;
    let flush = |out: &mut Vec<(f64, f64)>, lo: (f64, f64), hi: (f64, f64)| {
        let (first, second) = if lo.0 <= hi.0 { (lo, hi) } else { (hi, lo) };
        out.push(first);
        if second != first {
            out.push(second);
        }
    };
    for (&t, &v) in t.iter().zip(v) {
        if !(t.is_finite() && v.is_finite()) || t < range.0 || t > range.1 {
            continue;
        }
        let k = if span > 0.0 { (((t - range.0) / span) * columns as f64) as usize } else { 0 };
        let k = k.min(columns - 1);
        match &mut current {
            Some((col, lo, hi)) if *col == k => {
                if v < lo.1 {
                    *lo = (t, v);
                }
                if v > hi.1 {
                    *hi = (t, v);
                }
            }
            _ => {
                if let Some((_, lo, hi)) = current {
                    flush(&mut out, lo, hi);
                }
                current = Some((k, (t, v), (t, v)));
            }
        }
    }
    if let Some((_, lo, hi)) = current {
        flush(&mut out, lo, hi);
    }
    out
}

/// The indices of the points of a track (already in pixels) to draw: the first, each one at
/// least `min_px` from the last kept, and the last.
pub fn thin_track(points: &[(f64, f64)], min_px: f64) -> Vec<usize> {
    let mut kept = Vec::new();
    let mut last: Option<(f64, f64)> = None;
    for (i, &(x, y)) in points.iter().enumerate() {
        if !(x.is_finite() && y.is_finite()) {
            continue;
        }
        if last.is_none_or(|(lx, ly)| (x - lx).hypot(y - ly) >= min_px) {
            kept.push(i);
            last = Some((x, y));
        }
    }
    let final_point = points.iter().rposition(|p| p.0.is_finite() && p.1.is_finite());
    if let Some(f) = final_point
        && kept.last() != Some(&f)
    {
        kept.push(f);
    }
    kept
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    #[test]
    fn keeps_every_peak_in_at_most_two_points_a_column() {
        // 72 000 samples (2 h at 10 Hz) of a fast oscillation with one spike.
        let t: Vec<f64> = (0..72_000).map(|i| f64::from(i) * 0.1).collect();
        let mut v: Vec<f64> = t.iter().map(|t| (t * 3.0).sin()).collect();
        v[40_000] = 9.0;
        v[100] = f64::NAN;
        let d = min_max_columns(&t, &v, (0.0, 7200.0), 800);
        assert!(d.len() <= 1600, "{}", d.len());
        assert!(d.iter().any(|p| p.1 == 9.0));
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0), "in time order");
        // Fewer samples than columns: all kept.
        assert_eq!(min_max_columns(&[0.0, 1.0, 2.0], &[1.0, 2.0, 3.0], (0.0, 2.0), 800).len(), 3);
    }

    #[test]
    fn a_track_keeps_its_ends_and_drops_points_closer_than_the_step() {
        let pts: Vec<(f64, f64)> = (0..1000).map(|i| (f64::from(i) * 0.01, 0.0)).collect();
        let k = thin_track(&pts, 1.0);
        assert_eq!(k.first(), Some(&0));
        assert_eq!(k.last(), Some(&999));
        assert!(k.len() <= 12, "{}", k.len());
    }
}
