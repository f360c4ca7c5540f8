//! A hull outline in the horizontal plane of the body frame: a polygon symmetric about the
//! centreplane, given by its half-breadth b(x) at ascending stations x (x forward, y to
//! starboard). The first and last stations may have a non-zero half-breadth: a transom or a flat
//! bow is then the straight end line between (x, −b) and (x, +b).
//!
//! The polygon is x-monotone, so a point is inside when x₀ ≤ x ≤ xₙ and |y| < b(x). For an inside
//! point the closest boundary point lies within the window |x' − x| ≤ b(x) − |y| of the
//! side chain, or on an end line, so the penetration depth costs a binary search and a few
//! segment distances rather than a pass over the whole polygon (the contact narrow phase,
//! `contact/mod.rs`).

use glam::DVec2;

/// A symmetric, x-monotone outline.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    x: Vec<f64>,
    b: Vec<f64>,
    radius: f64,
    /// Per starboard side segment i (station i to i + 1): its slope db/dx, 1/|segment|² and its
    /// outward unit normal, formed once so that the narrow phase divides and normalises nothing.
    segments: Vec<Segment>,
    /// The segment under the aft end of each of [`BUCKETS`] equal intervals of x: the segment
    /// under a point is found from there in a step or two instead of a binary search.
    buckets: Vec<usize>,
}

/// Intervals of the segment look-up.
const BUCKETS: usize = 256;

#[derive(Clone, Copy, Debug, PartialEq)]
struct Segment {
    slope: f64,
    inv_len2: f64,
    normal: DVec2,
}

fn buckets_of(x: &[f64]) -> Vec<usize> {
    let (x0, span) = (x[0], x[x.len() - 1] - x[0]);
    (0..BUCKETS)
        .map(|k| {
            let at = x0 + span * k as f64 / BUCKETS as f64;
            x.partition_point(|&xi| xi <= at).saturating_sub(1).min(x.len() - 2)
        })
        .collect()
}

fn segments_of(x: &[f64], b: &[f64]) -> Vec<Segment> {
    x.windows(2)
        .zip(b.windows(2))
        .map(|(x, b)| {
            let e = DVec2::new(x[1] - x[0], b[1] - b[0]);
            // Outward normal of the starboard chain (aft to forward): (−Δb, Δx).
            Segment { slope: e.y / e.x, inv_len2: 1.0 / e.length_squared(), normal: DVec2::new(-e.y, e.x).normalize_or(DVec2::Y) }
        })
        .collect()
}

/// Why an outline table is not acceptable.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OutlineError {
    /// Fewer than two stations or lengths differ.
    #[error("expected as many stations as half-breadths, at least two (got {0} and {1})")]
    Length(usize, usize),
    /// Stations not strictly ascending.
    #[error("stations must be strictly ascending (station {0} is not aft of station {1})")]
    NotAscending(usize, usize),
    /// A negative or non-finite value.
    #[error("half-breadth {0} must be a finite number ≥ 0")]
    Negative(usize),
    /// Nowhere wider than zero.
    #[error("the outline encloses no area (every half-breadth is zero)")]
    Empty,
}

/// Where a point is relative to an outline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Penetration {
    /// Distance from the point to the closest boundary point [m] (the point is inside).
    pub depth_m: f64,
    /// Outward unit normal of the boundary at the closest point (body frame, horizontal).
    pub normal: DVec2,
}

fn closest_on_segment(p: DVec2, a: DVec2, b: DVec2) -> DVec2 {
    let d = b - a;
    let len2 = d.length_squared();
    if len2 <= 0.0 {
        return a;
    }
    a + d * ((p - a).dot(d) / len2).clamp(0.0, 1.0)
}

impl Outline {
    /// An outline from stations x [m] (ascending) and half-breadths b [m].
    pub fn new(x: Vec<f64>, b: Vec<f64>) -> Result<Self, OutlineError> {
        if x.len() != b.len() || x.len() < 2 {
            return Err(OutlineError::Length(x.len(), b.len()));
        }
        if let Some(i) = (1..x.len()).find(|&i| x[i].partial_cmp(&x[i - 1]) != Some(std::cmp::Ordering::Greater)) {
            return Err(OutlineError::NotAscending(i, i - 1));
        }
        if let Some(i) = b.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err(OutlineError::Negative(i));
        }
        if b.iter().all(|v| *v == 0.0) {
            return Err(OutlineError::Empty);
        }
        let radius = x.iter().zip(&b).map(|(x, b)| x.hypot(*b)).fold(0.0, f64::max);
        let (segments, buckets) = (segments_of(&x, &b), buckets_of(&x));
        Ok(Self { x, b, radius, segments, buckets })
    }

    /// The same outline grown outwards by `offset(x)` [m] along the station-wise normal (a
    /// fender belt of that thickness round a hull line). Ends grow by their offset in x.
    pub fn grown(&self, offset: impl Fn(f64) -> f64) -> Self {
        let n = self.x.len();
        let mut x = self.x.clone();
        let mut b = self.b.clone();
        for (i, bi) in b.iter_mut().enumerate() {
            let slope = self.slope_at(i);
            // Offsetting a line y = b(x) by d along its normal raises it by d·√(1 + b'²).
            *bi = self.b[i] + offset(self.x[i]) * (1.0 + slope * slope).sqrt().min(4.0);
        }
        x[0] -= offset(self.x[0]);
        x[n - 1] += offset(self.x[n - 1]);
        let radius = x.iter().zip(&b).map(|(x, b)| x.hypot(*b)).fold(0.0, f64::max);
        let (segments, buckets) = (segments_of(&x, &b), buckets_of(&x));
        Self { x, b, radius, segments, buckets }
    }

    fn slope_at(&self, i: usize) -> f64 {
        let n = self.x.len();
        let (a, c) = (i.saturating_sub(1), (i + 1).min(n - 1));
        if c == a { 0.0 } else { (self.b[c] - self.b[a]) / (self.x[c] - self.x[a]) }
    }

    /// Aftmost station [m].
    pub fn x_aft(&self) -> f64 {
        self.x[0]
    }

    /// Foremost station [m].
    pub fn x_fwd(&self) -> f64 {
        self.x[self.x.len() - 1]
    }

    /// Largest half-breadth [m].
    pub fn max_half_breadth(&self) -> f64 {
        self.b.iter().copied().fold(0.0, f64::max)
    }

    /// Radius of the circle about the body origin that holds the outline [m] (broad phase).
    pub fn radius_m(&self) -> f64 {
        self.radius
    }

    /// Half-breadth b(x) by linear interpolation; 0 outside the outline.
    pub fn half_breadth(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x < self.x[0] || x > self.x[n - 1] {
            return 0.0;
        }
        let i = self.x.partition_point(|&xi| xi <= x).saturating_sub(1).min(n - 2);
        let (x0, x1) = (self.x[i], self.x[i + 1]);
        self.b[i] + (self.b[i + 1] - self.b[i]) * (x - x0) / (x1 - x0)
    }

    /// Area enclosed [m²] (2 ∫ b dx).
    pub fn area_m2(&self) -> f64 {
        self.x.windows(2).zip(self.b.windows(2)).map(|(x, b)| (x[1] - x[0]) * (b[0] + b[1])).sum()
    }

    /// Vertices of the closed polygon, starboard side aft to forward then port side back.
    pub fn polygon(&self) -> Vec<DVec2> {
        let stbd = self.x.iter().zip(&self.b).map(|(&x, &b)| DVec2::new(x, b));
        let port = self.x.iter().zip(&self.b).rev().map(|(&x, &b)| DVec2::new(x, -b));
        stbd.chain(port).collect()
    }

    /// Index of the segment whose stations bracket `x` (x₀ < x < xₙ): x[i] ≤ x < x[i + 1].
    fn segment_under(&self, x: f64) -> usize {
        let n = self.x.len();
        let k = ((x - self.x[0]) / (self.x[n - 1] - self.x[0]) * BUCKETS as f64) as usize;
        let mut i = self.buckets[k.min(BUCKETS - 1)];
        while i + 2 < n && self.x[i + 1] <= x {
            i += 1;
        }
        while i > 0 && self.x[i] > x {
            i -= 1;
        }
        i
    }

    /// Penetration of a point (body frame) into the outline; `None` when outside or on it.
    pub fn penetration(&self, p: DVec2) -> Option<Penetration> {
        let n = self.x.len();
        let q = DVec2::new(p.x, p.y.abs());
        if q.x <= self.x[0] || q.x >= self.x[n - 1] {
            return None;
        }
        // The segment under the point (one look-up serves the half-breadth and the window).
        let at = self.segment_under(q.x);
        let hb = self.b[at] + self.segments[at].slope * (q.x - self.x[at]);
        if q.y >= hb {
            return None;
        }
        let side = if p.y < 0.0 { -1.0 } else { 1.0 };
        // End lines (transom aft, flat bow forward) when they have a breadth.
        let mut best_d = f64::INFINITY;
        let mut best_n = DVec2::X;
        if self.b[0] > 0.0 {
            best_d = q.x - self.x[0];
            best_n = DVec2::NEG_X;
        }
        if self.b[n - 1] > 0.0 && self.x[n - 1] - q.x < best_d {
            best_d = self.x[n - 1] - q.x;
            best_n = DVec2::X;
        }
        // Side chain inside the window |x' − x| ≤ min(b(x) − |y|, best so far): walk out from the
        // segment under the point.
        let window = (hb - q.y).min(best_d);
        let mut lo = at;
        while lo > 0 && self.x[lo] >= q.x - window {
            lo -= 1;
        }
        let mut hi = at + 1;
        while hi < n - 1 && self.x[hi] <= q.x + window {
            hi += 1;
        }
        for i in lo..hi {
            let a = DVec2::new(self.x[i], self.b[i]);
            let seg = &self.segments[i];
            let e = DVec2::new(self.x[i + 1] - self.x[i], self.b[i + 1] - self.b[i]);
            let c = a + e * ((q - a).dot(e) * seg.inv_len2).clamp(0.0, 1.0);
            let d2 = (q - c).length_squared();
            if d2 < best_d * best_d {
                best_d = d2.sqrt();
                best_n = seg.normal;
            }
        }
        Some(Penetration { depth_m: best_d, normal: DVec2::new(best_n.x, best_n.y * side) })
    }

    /// Signed distance of a point (body frame) to the outline [m]: positive outside, negative
    /// inside. Exact; costs a pass over the polygon (for outputs, not for the derivative).
    pub fn signed_distance(&self, p: DVec2) -> f64 {
        self.signed_distance_and_closest(p).0
    }

    /// [`Outline::signed_distance`] with the closest boundary point.
    pub fn signed_distance_and_closest(&self, p: DVec2) -> (f64, DVec2) {
        let poly = self.polygon();
        let m = poly.len();
        let mut best = (f64::INFINITY, p);
        for i in 0..m {
            let c = closest_on_segment(p, poly[i], poly[(i + 1) % m]);
            let d = (p - c).length();
            if d < best.0 {
                best = (d, c);
            }
        }
        if self.penetration(p).is_some() { (-best.0, best.1) } else { best }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn boxy() -> Outline {
        // 20 m long, 8 m wide box with a pointed 4 m bow.
        Outline::new(vec![-10.0, 6.0, 10.0], vec![4.0, 4.0, 0.0]).expect("outline")
    }

    #[test]
    fn inside_points_get_depth_and_outward_normal() {
        let o = boxy();
        let p = o.penetration(DVec2::new(0.0, 3.5)).expect("inside");
        assert!((p.depth_m - 0.5).abs() < 1e-12);
        assert!((p.normal - DVec2::Y).length() < 1e-12);
        let q = o.penetration(DVec2::new(0.0, -3.0)).expect("inside");
        assert!((q.depth_m - 1.0).abs() < 1e-12);
        assert!((q.normal - DVec2::NEG_Y).length() < 1e-12);
        let t = o.penetration(DVec2::new(-9.7, 0.5)).expect("near the transom");
        assert!((t.depth_m - 0.3).abs() < 1e-12);
        assert_eq!(t.normal, DVec2::NEG_X);
        assert!(o.penetration(DVec2::new(0.0, 4.2)).is_none());
        assert!(o.penetration(DVec2::new(10.5, 0.0)).is_none());
    }

    #[test]
    fn the_segment_look_up_finds_the_stations_that_bracket_a_point() {
        // Uneven stations, crowded at the ends as on a ship's outline.
        let x: Vec<f64> = (0..40).map(|i| -100.0 * (f64::from(i) / 39.0 * std::f64::consts::PI).cos()).collect();
        let b: Vec<f64> = x.iter().map(|x| 20.0 * (1.0 - (x / 100.0).powi(8)) + 1.0).collect();
        let o = Outline::new(x.clone(), b).expect("outline");
        for k in 1..20_000 {
            let p = -100.0 + 200.0 * f64::from(k) / 20_000.0;
            let i = o.segment_under(p);
            assert!(x[i] <= p && p < x[i + 1] || (i == x.len() - 2 && p <= x[i + 1]), "{p}: segment {i} [{}, {}]", x[i], x[i + 1]);
        }
    }

    #[test]
    fn depth_is_the_distance_to_the_closest_boundary_point() {
        // Against the brute-force polygon distance on a grid of inside points.
        let o = boxy();
        let poly = o.polygon();
        for i in 0..40 {
            for j in 0..16 {
                let p = DVec2::new(-9.9 + 0.5 * f64::from(i), -3.9 + 0.5 * f64::from(j));
                let Some(pen) = o.penetration(p) else { continue };
                let brute = (0..poly.len())
                    .map(|k| (p - closest_on_segment(p, poly[k], poly[(k + 1) % poly.len()])).length())
                    .fold(f64::INFINITY, f64::min);
                assert!((pen.depth_m - brute).abs() < 1e-9, "{p:?}: {} vs {brute}", pen.depth_m);
                assert!((o.signed_distance(p) + brute).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn growing_offsets_the_sides() {
        let flat = Outline::new(vec![-10.0, 0.0, 6.0, 10.0], vec![4.0, 4.0, 4.0, 0.0]).expect("outline");
        let o = flat.grown(|_| 0.5);
        // Where the side is straight the offset is the fender height exactly.
        assert!((o.half_breadth(-5.0) - 4.5).abs() < 1e-12);
        assert!((o.x_aft() + 10.5).abs() < 1e-12);
        assert!((boxy().area_m2() - (16.0 * 8.0 + 4.0 * 4.0)).abs() < 1e-9);
        assert!(Outline::new(vec![0.0, 0.0], vec![1.0, 1.0]).is_err());
        assert!(Outline::new(vec![0.0, 1.0], vec![0.0, 0.0]).is_err());
    }
}
