//! Hull contact between vessels: outlines in the horizontal plane at the height of contact,
//! fenders as line loads, normal and friction forces at the contact points, evaluated inside the
//! RK4 derivative so that both bodies' 6-DOF equations carry them (a penalty method, as in
//! ship-to-ship and tug–fender simulation: Hunt & Crossley (1975) for the normal law with a
//! viscous term, Coulomb friction regularised near zero slip).
//!
//! ```text
//! for each point k of vessel A (on the outer face of its fender belt, body position r_k):
//!   p = p_A + R_A r_k,   s = R_Bᵀ (p − p_B)                         (the point in B's body frame)
//!   δ = depth of s inside B's outline (if s.z lies within B's hull band), n = B's outward normal
//!   δ̇ = −(v_A(r_k) − v_B(s))·n                                     (closing speed, > 0 closing)
//!   F_n = max(0, q_el(δ) + c·δ̇)·ℓ_k                                (ℓ_k: fender length of the point)
//!   F_t = −μ F_n v_t / √(|v_t|² + ε²)                               (v_t: slip velocity)
//!   F_on_A = F_n n + F_t at r_k,   F_on_B = −F_on_A at s
//! ```
//! Broad phase: each outline has a bounding circle about its body origin; a pair whose circles
//! are apart costs one distance and is skipped. Each pair is tested one way: the fendered vessel's
//! points against the other's outline (for two fendered or two bare vessels, the lower index's
//! points against the other's outline; two tugs' fenders then act as one — an assumption [A]).
//! A vessel without fenders carries bare-hull points (steel on steel, [`bare_hull`]).
//!
//! The outline of a vessel is the envelope of its hull at the heights where other vessels can
//! touch it: the tanker's waterline with its stern and bow overhang above it, the tug's sheer
//! line with its fender belt. The vertical band [z_top, z_bottom] bounds where it can be touched.

pub mod fender;
pub mod monitor;
pub mod outline;
mod read;

pub use fender::Fender;
pub use outline::Outline;
pub use read::{HullDefaults, read_contact};

use glam::{DVec2, DVec3};

use crate::kinematics::world_from_body;
use crate::linalg::Vec6;

/// A point of a vessel's fender belt (or bare hull) that can touch another hull.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactPoint {
    /// Position on the outer face, body frame [m].
    pub position_m: DVec3,
    /// Length of fender the point stands for [m].
    pub length_m: f64,
    /// Index of its fender in [`ContactHull::fenders`].
    pub fender: usize,
}

/// What a vessel brings to contact: its outline, its vertical band and its fender points.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactHull {
    /// Outline others are tested against (outer face of the fenders for a tug).
    pub outline: Outline,
    /// Highest point of the hull side (deck or bulwark top), body z [m] (negative: above CO).
    pub z_top_m: f64,
    /// Lowest point, body z [m].
    pub z_bottom_m: f64,
    /// Fender types.
    pub fenders: Vec<Fender>,
    /// Points on the outer faces.
    pub points: Vec<ContactPoint>,
    /// True when the points are fenders (false: bare hull).
    pub fendered: bool,
    /// Runs of neighbouring points with their bounding sphere, so that a run far from the other
    /// hull is rejected with one transform instead of one per point.
    clusters: Vec<Cluster>,
}

/// A run of consecutive contact points and the sphere (body frame) that holds them.
#[derive(Clone, Debug, PartialEq)]
struct Cluster {
    center_m: DVec3,
    radius_m: f64,
    range: std::ops::Range<usize>,
}

/// Points per cluster (a belt run of about 4 m at the tugs' 1.0 m spacing).
const CLUSTER_POINTS: usize = 4;

/// The contact of one pair at one evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PairContact {
    /// Wrench on the vessel whose points were tested, about its CO in its body frame.
    pub on_points: Vec6,
    /// Wrench on the vessel whose outline was tested.
    pub on_outline: Vec6,
    /// Sum of the normal forces [N].
    pub normal_force_n: f64,
    /// Largest compression [m] (0 when not touching).
    pub max_compression_m: f64,
    /// Largest compression as a fraction of that point's fender limit.
    pub max_limit_fraction: f64,
    /// Largest closing speed over the touching points [m/s].
    pub closing_speed_m_s: f64,
    /// Points touching.
    pub points_touching: usize,
    /// Energy dissipation rate by damping and friction [W] (for the energy checks).
    pub dissipation_w: f64,
    /// Elastic energy stored in the fenders [J] (only from [`ContactHull::against_with_energy`]).
    pub elastic_energy_j: f64,
}

/// Steel-on-steel contact of a hull without fenders [A]: side plating and frames give way
/// elastically over a few centimetres before plastic damage; 2·10⁸ N/m per metre of contact
/// (a 20 mm shell on frames 0.8 m apart, order of magnitude of ship-collision side stiffness,
/// Pedersen & Zhang (1998)), a 0.15 m "height" beyond which the contact is a collision, damping
/// for a restitution of about 0.5, steel-on-steel friction 0.3.
pub fn bare_hull() -> Fender {
    Fender {
        name: "bare hull (steel)".into(),
        height_m: 0.15,
        compression: vec![0.0, 1.0],
        reaction_n_m: vec![0.0, 3.0e7],
        limit_fraction: 1.0,
        damping_n_s_m2: 2.0e6,
        friction: 0.3,
        hull_stiffness_n_m2: 2.0e8,
    }
}

impl ContactHull {
    /// A hull from its parts; the point clusters are formed here.
    pub fn new(outline: Outline, z_top_m: f64, z_bottom_m: f64, fenders: Vec<Fender>, points: Vec<ContactPoint>, fendered: bool) -> Self {
        let clusters = (0..points.len())
            .step_by(CLUSTER_POINTS)
            .map(|start| {
                let range = start..(start + CLUSTER_POINTS).min(points.len());
                let pts = &points[range.clone()];
                let center_m = pts.iter().map(|p| p.position_m).sum::<DVec3>() / pts.len() as f64;
                let radius_m = pts.iter().map(|p| (p.position_m - center_m).length()).fold(0.0, f64::max);
                Cluster { center_m, radius_m, range }
            })
            .collect();
        Self { outline, z_top_m, z_bottom_m, fenders, points, fendered, clusters }
    }

    /// Evaluates this hull's points (vessel state `xa`) against `other`'s outline (state `xb`).
    /// Inside the RK4 derivative: the rotations are formed once per call and each point costs
    /// one matrix–vector product unless it is inside the other's outline box.
    pub fn against(&self, xa: &[f64], other: &ContactHull, xb: &[f64]) -> PairContact {
        self.evaluate::<false>(xa, other, xb)
    }

    /// [`ContactHull::against`] with the elastic energy stored in the fenders filled in (for
    /// energy checks; it costs a pass over each touching fender's curve).
    pub fn against_with_energy(&self, xa: &[f64], other: &ContactHull, xb: &[f64]) -> PairContact {
        self.evaluate::<true>(xa, other, xb)
    }

    fn evaluate<const ENERGY: bool>(&self, xa: &[f64], other: &ContactHull, xb: &[f64]) -> PairContact {
        let mut out = PairContact::default();
        let (ra, rb) = (world_from_body(xa[3], xa[4], xa[5]), world_from_body(xb[3], xb[4], xb[5]));
        let (pa, pb) = (DVec3::new(xa[0], xa[1], xa[2]), DVec3::new(xb[0], xb[1], xb[2]));
        let (va, wa) = (DVec3::new(xa[6], xa[7], xa[8]), DVec3::new(xa[9], xa[10], xa[11]));
        let (vb, wb) = (DVec3::new(xb[6], xb[7], xb[8]), DVec3::new(xb[9], xb[10], xb[11]));
        // Everything per point is done in B's body frame: s = R_bᵀ (p_a + R_a r − p_b) = M r + c,
        // and the relative velocity of the two material points there is affine in s:
        //   v_A(s) − v_B(s) = M v_a + (M ω_a) × (s − c) − v_b − ω_b × s = v₀ + Ω × s.
        let m = rb.transpose() * ra;
        let c = rb.transpose() * (pa - pb);
        let wa_in_b = m * wa;
        let v0 = m * va - wa_in_b.cross(c) - vb;
        let omega = wa_in_b - wb;
        let (half_breadth, x_aft, x_fwd) = (other.outline.max_half_breadth(), other.outline.x_aft(), other.outline.x_fwd());
        // Sums in B's frame of the forces on A and of their moments about B's origin.
        let (mut sum_f, mut sum_m) = (DVec3::ZERO, DVec3::ZERO);
        let far = |s: DVec3, r: f64| {
            s.z < other.z_top_m - r || s.z > other.z_bottom_m + r || s.y.abs() >= half_breadth + r || s.x <= x_aft - r || s.x >= x_fwd + r
        };
        let near_points =
            self.clusters.iter().filter(|cl| !far(m * cl.center_m + c, cl.radius_m)).flat_map(|cl| &self.points[cl.range.clone()]);
        for k in near_points {
            let s = m * k.position_m + c;
            // Cheap rejects before the outline look-up: the band, then the outline's box.
            if far(s, 0.0) {
                continue;
            }
            let Some(pen) = other.outline.penetration(DVec2::new(s.x, s.y)) else { continue };
            let f = &self.fenders[k.fender];
            let n = DVec3::new(pen.normal.x, pen.normal.y, 0.0);
            let v_rel = v0 + omega.cross(s);
            let closing = -v_rel.dot(n);
            let elastic = f.elastic_n_m(pen.depth_m);
            let q = (elastic + f.damping_n_s_m2 * closing).max(0.0);
            let fn_ = q * k.length_m;
            let v_t = v_rel + n * closing;
            let slip = (v_t.length_squared() + fender::FRICTION_REGULARISATION_M_S.powi(2)).sqrt();
            let f_t = v_t * (-f.friction * fn_ / slip);
            // The force on A at the point (B's frame); B takes the opposite at the same place.
            let force = n * fn_ + f_t;
            sum_f += force;
            sum_m += s.cross(force);
            out.normal_force_n += fn_;
            out.max_compression_m = out.max_compression_m.max(pen.depth_m);
            if pen.depth_m > out.max_limit_fraction * f.limit_m() {
                out.max_limit_fraction = pen.depth_m / f.limit_m();
            }
            out.closing_speed_m_s = if out.points_touching == 0 { closing } else { out.closing_speed_m_s.max(closing) };
            out.points_touching += 1;
            out.dissipation_w += -f_t.dot(v_t) + (fn_ - elastic * k.length_m) * closing;
            if ENERGY {
                out.elastic_energy_j += f.energy_j_m(pen.depth_m) * k.length_m;
            }
        }
        // On A, in its own frame about its CO: Mᵀ Σ F and Mᵀ Σ (s − c) × F; on B the opposites.
        let m_t = m.transpose();
        let (fa, ma) = (m_t * sum_f, m_t * (sum_m - c.cross(sum_f)));
        let (fb, mb) = (-sum_f, -sum_m);
        out.on_points = [fa.x, fa.y, fa.z, ma.x, ma.y, ma.z];
        out.on_outline = [fb.x, fb.y, fb.z, mb.x, mb.y, mb.z];
        out
    }

    /// Closest distance between this hull's outline and `other`'s in the horizontal plane at
    /// the current states [m] (negative when they overlap: the deepest vertex of either polygon
    /// inside the other), and the speed at which it shrinks at the closest pair of points [m/s].
    /// Exact; for outputs, not for the derivative.
    pub fn clearance_and_closing(&self, xa: &[f64], other: &ContactHull, xb: &[f64]) -> (f64, f64) {
        let mut best = (f64::INFINITY, 0.0);
        let mut consider = |from: &ContactHull, xf: &[f64], to: &ContactHull, xt: &[f64]| {
            for v in from.outline.polygon() {
                let p = frame_map(xf, xt, v);
                let (d, c) = to.outline.signed_distance_and_closest(p);
                if d < best.0 {
                    // Direction from the other hull's boundary to the vertex, in `to`'s frame.
                    let dir = (p - c).normalize_or_zero() * if d < 0.0 { -1.0 } else { 1.0 };
                    let v_from = planar_point_velocity(xf, v);
                    let v_to = planar_point_velocity(xt, c);
                    let (s, co) = xt[5].sin_cos();
                    let dir_world = DVec2::new(co * dir.x - s * dir.y, s * dir.x + co * dir.y);
                    best = (d, -(v_from - v_to).dot(dir_world));
                }
            }
        };
        consider(self, xa, other, xb);
        consider(other, xb, self, xa);
        best
    }
}

/// Horizontal velocity over the ground (NED x, y) of a body point given in the horizontal body
/// frame (planar: roll and pitch neglected).
fn planar_point_velocity(x: &[f64], p: DVec2) -> DVec2 {
    let (s, c) = x[5].sin_cos();
    let (u, v, r) = (x[6], x[7], x[11]);
    let body = DVec2::new(u - r * p.y, v + r * p.x);
    DVec2::new(c * body.x - s * body.y, s * body.x + c * body.y)
}

/// Maps a horizontal body point of vessel `from` (state) into the horizontal body frame of `to`
/// (yaw only: the outlines are planar).
fn frame_map(from: &[f64], to: &[f64], p: DVec2) -> DVec2 {
    let (s, c) = from[5].sin_cos();
    let world = DVec2::new(from[0] + c * p.x - s * p.y, from[1] + s * p.x + c * p.y);
    let d = world - DVec2::new(to[0], to[1]);
    let (s2, c2) = to[5].sin_cos();
    DVec2::new(c2 * d.x + s2 * d.y, -s2 * d.x + c2 * d.y)
}

/// True when two hulls' bounding circles overlap (or come within `margin_m`).
pub fn near(a: &ContactHull, xa: &[f64], b: &ContactHull, xb: &[f64], margin_m: f64) -> bool {
    let r = a.outline.radius_m() + b.outline.radius_m() + margin_m;
    let (dx, dy) = (xa[0] - xb[0], xa[1] - xb[1]);
    dx * dx + dy * dy <= r * r
}

/// Which hull's points are tested against which outline for the pair (i, j), i < j: returns
/// true when i's points go against j's outline.
pub fn points_of_first(a: &ContactHull, b: &ContactHull) -> bool {
    a.fendered || !b.fendered
}
