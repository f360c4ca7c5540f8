//! The tug's righting arm over the whole heel range, its stability angles (deck-edge immersion,
//! downflooding, maximum GZ, vanishing stability) and the capsize watch used in every run
//! (models.md §2.3, §4.5 and gap §9 item 7).
//!
//! **Sections.** Each hull strip of the force model (models.md §4, tables B(x), T(x)) gets a
//! transverse section, in body axes (y starboard, z down from the design waterline):
//!
//! ```text
//! keel (0, T(x)) ─ V bottom ─ chine (±B/2, T(x) − h(x)) ─ wall side ─ waterline (±B/2, 0)
//!   ─ flare ─ deck edge (±B_d/2, −f) ─ [bulwark (±B_d/2, −f − h_bw), only if counted buoyant]
//! f = D − T_h (freeboard, no sheer, flat deck)          [A]
//! B_d(x) = B(x)·B_moulded/B_WL (linear flare)             [A]
//! h(x) = 2 T(x) (1 − C_s), C_s = ∇ / Σ B T Δx             [A] so that Σ A_i Δx = ∇ exactly
//! ```
//!
//! The V bottom is the simplest section that carries the file's displacement with the file's
//! waterplane: every strip's section coefficient is the same C_s (below 0.5 the V cannot hold
//! it, and the file is rejected). The skeg's volume is neglected (under 1 % of ∇) as in the
//! rest of the hydrostatics [A]. The superstructure is not counted (conservative) [A].
//!
//! **Heeled equilibrium** (direct integration, the standard cross-curve method: e.g. Biran &
//! López-Pulido 2014, *Ship Hydrostatics and Stability* ch. 5; Rawson & Tupper 2001, *Basic
//! Ship Theory* §4): at heel φ a body point (y, z) lies at depth
//! `d = y sin φ + z cos φ + s` below the still water, s the sinkage of the body origin. Each
//! section polygon is clipped at d > 0 (Sutherland–Hodgman), and s is found by bisection so that
//! the immersed volume `Σ A_i(φ, s) Δx` equals ∇ (constant displacement). **Free trim is
//! neglected** [A]: the tables are nearly fore-aft symmetric about the centre of flotation and
//! the tug's LCG is at LCB; trim would shift the heeled waterline along the length, not the
//! transverse balance to first order. With the centroid (y_B, z_B) of the immersed volume and
//! G at (0, z_G):
//!
//! ```text
//! GZ_sections(φ) = y_B cos φ − (z_B − z_G) sin φ
//! ```
//!
//! **Upright consistency.** The section integration reproduces BM_T = ∫B³/12 dx / ∇ exactly, but
//! its upright KB differs from the hydrostatic KB (Morrish-type formula, models.md §4.5) by
//! δ = KB_hydro − KB_sections (a few centimetres). The curve carries the hydrostatic value, as a
//! vertical shift δ of the centre of buoyancy at every heel [A]:
//! `GZ(φ) = GZ_sections(φ) + δ·sin φ`, so that dGZ/dφ(0) = GM_T of the hydrostatics exactly.
//!
//! **Angles.** Deck edge: the first heel at which a deck edge (any strip) reaches the heeled
//! waterline. Downflooding: the first heel at which the named downflooding point (and its mirror
//! image for heel to port) reaches it. Vanishing stability: the first zero of GZ beyond upright.
//!
//! **Capsize** ([`StabilityWatch`]): heel beyond the downflooding angle, beyond the angle of
//! vanishing stability, or past the angle of maximum GZ while still heeling further with more
//! energy (roll kinetic energy plus the work of the present heeling moment) than the rest of the
//! curve up to the downflooding angle can absorb (dynamic stability, energy balance [A]).
//! Alarms at deck-edge immersion and at 80 % of the downflooding angle, once per crossing, with a
//! 1° hysteresis [A].

use std::f64::consts::PI;

use super::geometry::Strips;
use crate::hydrostatics::GzTable;

/// Heel step of the tabulated curve [rad] (0.5°).
pub const GZ_STEP_RAD: f64 = PI / 360.0;

/// Hysteresis of the heel alarms [rad] (1°) [A].
pub const ALARM_HYSTERESIS_RAD: f64 = PI / 180.0;

/// Fraction of the downflooding angle at which the heel alarm sounds [A].
pub const DOWNFLOODING_ALARM_FRACTION: f64 = 0.8;

/// An opening through which the hull floods when it reaches the waterline (mirrored to the
/// other side for heel the other way).
#[derive(Clone, Debug, PartialEq)]
pub struct DownfloodingPoint {
    /// What it is (e.g. "engine-room air intake").
    pub name: String,
    /// Position in body axes from CO [m] (x fwd, y stbd, z down; y is taken as |y|).
    pub position_m: glam::DVec3,
}

/// The inputs of the section model.
#[derive(Clone, Debug, PartialEq)]
pub struct SectionSpec {
    /// Depth to the main deck at the side, from the canoe keel [m].
    pub depth_m: f64,
    /// Canoe-body draught at midship T_h [m].
    pub canoe_draught_m: f64,
    /// Waterline beam B_WL [m].
    pub beam_wl_m: f64,
    /// Moulded beam at the deck (sponson) [m].
    pub deck_beam_m: f64,
    /// Bulwark height above the deck [m].
    pub bulwark_height_m: f64,
    /// True if the bulwark volume is counted as buoyant.
    pub bulwark_buoyant: bool,
    /// KG from the canoe keel [m].
    pub kg_m: f64,
    /// Displacement ∇ [m³].
    pub displacement_m3: f64,
    /// Hydrostatic GM_T [m] (the curve's slope at upright).
    pub gm_t_m: f64,
    /// Hydrostatic KB [m].
    pub kb_m: f64,
    /// The downflooding point.
    pub downflooding: DownfloodingPoint,
}

/// Why a curve cannot be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GzError {
    /// The V-bottom sections cannot carry the displacement with the file's tables.
    #[error(
        "the section coefficient ∇/ΣBTΔx = {0:.3} is outside [0.5, 1]: the V-bottom sections cannot carry the displacement with these B(x), T(x) tables"
    )]
    SectionCoefficient(f64),
    /// The whole closed hull displaces less than ∇.
    #[error("the closed hull up to the deck displaces {0:.1} m³, less than ∇ = {1:.1} m³")]
    Capacity(f64, f64),
    /// Bad input numbers.
    #[error("{0}")]
    Input(String),
}

/// The righting-arm curve of a tug and its angles.
#[derive(Clone, Debug, PartialEq)]
pub struct GzCurve {
    /// Heel angles of the table [rad], 0 to π in steps of [`GZ_STEP_RAD`].
    pub heel_rad: Vec<f64>,
    /// GZ at those heels [m] (hydrostatic KB carried, see the module doc).
    pub gz_m: Vec<f64>,
    /// Sinkage of CO at those heels [m] (+ down).
    pub sinkage_m: Vec<f64>,
    /// GM_T [m] (slope at upright).
    pub gm_t_m: f64,
    /// KB_hydro − KB_sections [m].
    pub kb_shift_m: f64,
    /// Deck-edge immersion angle [rad].
    pub deck_edge_rad: f64,
    /// Downflooding angle [rad].
    pub downflooding_rad: f64,
    /// What floods.
    pub downflooding_name: String,
    /// Angle of vanishing stability [rad] (π if GZ stays positive).
    pub vanishing_rad: f64,
    /// Largest GZ [m].
    pub max_gz_m: f64,
    /// Heel of the largest GZ [rad].
    pub angle_of_max_gz_rad: f64,
    /// The interpolated curve the dynamics use.
    pub table: std::sync::Arc<GzTable>,
}

/// One transverse section polygon (y, z) at a strip.
#[derive(Clone, Debug, PartialEq)]
struct Section {
    points: Vec<(f64, f64)>,
    deck_edge: (f64, f64),
}

/// The closed hull as sections.
#[derive(Clone, Debug, PartialEq)]
pub struct SectionHull {
    sections: Vec<Section>,
    dx: f64,
    displacement_m3: f64,
    z_g_m: f64,
}

/// Area and first moments (∫y dA, ∫z dA) of the part of a polygon with `depth(y, z) > 0`.
fn clipped_moments(points: &[(f64, f64)], sin: f64, cos: f64, s: f64) -> (f64, f64, f64) {
    let depth = |p: (f64, f64)| p.0 * sin + p.1 * cos + s;
    let n = points.len();
    let mut clipped: [(f64, f64); 24] = [(0.0, 0.0); 24];
    let mut m = 0;
    for k in 0..n {
        let p = points[k];
        let q = points[(k + 1) % n];
        let (dp, dq) = (depth(p), depth(q));
        if dp > 0.0 && m < clipped.len() {
            clipped[m] = p;
            m += 1;
        }
        if (dp > 0.0) != (dq > 0.0) && m < clipped.len() {
            let t = dp / (dp - dq);
            clipped[m] = (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1));
            m += 1;
        }
    }
    let (mut a2, mut sy, mut sz) = (0.0, 0.0, 0.0);
    for k in 0..m {
        let (y0, z0) = clipped[k];
        let (y1, z1) = clipped[(k + 1) % m];
        let c = y0 * z1 - y1 * z0;
        a2 += c;
        sy += (y0 + y1) * c;
        sz += (z0 + z1) * c;
    }
    // Signed: the orientation cancels in the centroid; return with the area's sign made positive.
    let sign = if a2 < 0.0 { -1.0 } else { 1.0 };
    (sign * 0.5 * a2, sign * sy / 6.0, sign * sz / 6.0)
}

impl SectionHull {
    /// Builds the sections from the strips of the force model.
    pub fn new(strips: &Strips, spec: &SectionSpec) -> Result<Self, GzError> {
        let finite =
            [spec.depth_m, spec.canoe_draught_m, spec.beam_wl_m, spec.deck_beam_m, spec.bulwark_height_m, spec.kg_m, spec.displacement_m3];
        if finite.iter().any(|v| !v.is_finite() || *v < 0.0) || spec.depth_m <= spec.canoe_draught_m || spec.beam_wl_m <= 0.0 {
            return Err(GzError::Input(format!(
                "section model needs finite positive dimensions with depth above the draught, got {spec:?}"
            )));
        }
        let bt: f64 = strips.beam.iter().zip(&strips.draught).map(|(b, t)| b * t * strips.dx).sum();
        let cs = spec.displacement_m3 / bt;
        if !(0.5..=1.0).contains(&cs) {
            return Err(GzError::SectionCoefficient(cs));
        }
        let f = spec.depth_m - spec.canoe_draught_m;
        let flare = spec.deck_beam_m / spec.beam_wl_m;
        let top = if spec.bulwark_buoyant { -f - spec.bulwark_height_m } else { -f };
        let sections = strips
            .beam
            .iter()
            .zip(&strips.draught)
            .map(|(&b, &t)| {
                let (hb, hd) = (0.5 * b, 0.5 * b * flare);
                let chine = t - 2.0 * t * (1.0 - cs);
                let mut pts = vec![(0.0, t), (hb, chine), (hb, 0.0), (hd, -f)];
                if top < -f {
                    pts.extend([(hd, top), (-hd, top)]);
                }
                pts.extend([(-hd, -f), (-hb, 0.0), (-hb, chine)]);
                Section { points: pts, deck_edge: (hd, -f) }
            })
            .collect();
        let hull = Self { sections, dx: strips.dx, displacement_m3: spec.displacement_m3, z_g_m: spec.canoe_draught_m - spec.kg_m };
        let capacity = hull.volume_and_centroid(0.0, 1e3).0;
        if capacity < spec.displacement_m3 {
            return Err(GzError::Capacity(capacity, spec.displacement_m3));
        }
        Ok(hull)
    }

    /// Immersed volume [m³] and centroid (y, z) in body axes at heel φ and sinkage s.
    pub fn volume_and_centroid(&self, phi: f64, s: f64) -> (f64, f64, f64) {
        let (sin, cos) = phi.sin_cos();
        let (mut v, mut my, mut mz) = (0.0, 0.0, 0.0);
        for sec in &self.sections {
            let (a, sy, sz) = clipped_moments(&sec.points, sin, cos, s);
            v += a * self.dx;
            my += sy * self.dx;
            mz += sz * self.dx;
        }
        if v > 0.0 { (v, my / v, mz / v) } else { (0.0, 0.0, 0.0) }
    }

    /// Sinkage s [m] at which the immersed volume at heel φ equals ∇ (bisection).
    pub fn sinkage_m(&self, phi: f64) -> f64 {
        let (mut lo, mut hi) = (-100.0, 100.0);
        for _ in 0..64 {
            let mid = 0.5 * (lo + hi);
            if self.volume_and_centroid(phi, mid).0 < self.displacement_m3 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// GZ from the sections alone at heel φ [m] and the sinkage.
    pub fn gz_sections_m(&self, phi: f64) -> (f64, f64) {
        let s = self.sinkage_m(phi);
        let (_, yb, zb) = self.volume_and_centroid(phi, s);
        (yb * phi.cos() - (zb - self.z_g_m) * phi.sin(), s)
    }

    /// Height of the highest deck edge above the heeled waterline at heel φ (≤ 0 once immersed) [m].
    fn deck_edge_freeboard(&self, phi: f64, s: f64) -> f64 {
        let (sin, cos) = phi.sin_cos();
        -self.sections.iter().map(|sec| sec.deck_edge.0 * sin + sec.deck_edge.1 * cos + s).fold(f64::NEG_INFINITY, f64::max)
    }
}

/// First root of `g` on the grid `x` (values `gv` already evaluated), refined by bisection.
fn first_crossing(x: &[f64], gv: &[f64], g: &dyn Fn(f64) -> f64) -> Option<f64> {
    let k = (1..x.len()).find(|&k| gv[k - 1] > 0.0 && gv[k] <= 0.0)?;
    let (mut lo, mut hi) = (x[k - 1], x[k]);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

impl GzCurve {
    /// [`GzCurve::compute`], once per process for each hull and loading: a scenario with two
    /// tugs of one file (or a sweep, a debrief, a retake) reads the same curve again, and the
    /// curve costs about 50 ms. The cache is keyed by every input, written out exactly (`{:?}`
    /// of f64 round-trips), so a hit returns the very curve a computation would.
    pub fn compute_cached(strips: &Strips, spec: &SectionSpec) -> Result<Self, GzError> {
        use std::sync::{Mutex, OnceLock};
        type Cache = Mutex<Vec<(String, GzCurve)>>;
        static CACHE: OnceLock<Cache> = OnceLock::new();
        let key = format!("{strips:?}|{spec:?}");
        let cache = CACHE.get_or_init(|| Mutex::new(Vec::new()));
        if let Some(hit) = cache.lock().ok().and_then(|c| c.iter().find(|(k, _)| *k == key).map(|(_, g)| g.clone())) {
            return Ok(hit);
        }
        let curve = Self::compute(strips, spec)?;
        if let Ok(mut c) = cache.lock() {
            c.push((key, curve.clone()));
        }
        Ok(curve)
    }

    /// Computes the curve from the strips of the force model: GZ every `GZ_STEP_RAD` from
    /// upright to upside down, the deck-edge, downflooding and vanishing angles, the largest GZ.
    pub fn compute(strips: &Strips, spec: &SectionSpec) -> Result<Self, GzError> {
        let hull = SectionHull::new(strips, spec)?;
        let p = spec.downflooding.position_m;
        let (y_df, z_df) = (p.y.abs(), p.z);
        if z_df >= 0.0 {
            return Err(GzError::Input(format!("the downflooding point is at or below the waterline (z = {z_df} m, z is down)")));
        }
        // Upright KB of the sections and the shift to the hydrostatic one.
        let (_, _, zb0) = hull.volume_and_centroid(0.0, hull.sinkage_m(0.0));
        let kb_sections = spec.canoe_draught_m - zb0;
        let kb_shift = spec.kb_m - kb_sections;
        let n = (PI / GZ_STEP_RAD).round() as usize;
        let heel: Vec<f64> = (0..=n).map(|k| k as f64 * GZ_STEP_RAD).collect();
        let (mut gz, mut sink) = (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1));
        for &phi in &heel {
            let (g, s) = hull.gz_sections_m(phi);
            gz.push(g + kb_shift * phi.sin());
            sink.push(s);
        }
        gz[n] = 0.0; // upside down: symmetric, no lever
        let gz_at = |phi: f64| hull.gz_sections_m(phi).0 + kb_shift * phi.sin();
        // Deck edge.
        let de: Vec<f64> = heel.iter().zip(&sink).map(|(&phi, &s)| hull.deck_edge_freeboard(phi, s)).collect();
        let deck_edge = first_crossing(&heel, &de, &|phi| hull.deck_edge_freeboard(phi, hull.sinkage_m(phi))).unwrap_or(PI);
        // Downflooding.
        let df_clear = |phi: f64, s: f64| -(y_df * phi.sin() + z_df * phi.cos() + s);
        let dfv: Vec<f64> = heel.iter().zip(&sink).map(|(&phi, &s)| df_clear(phi, s)).collect();
        let downflooding = first_crossing(&heel, &dfv, &|phi| df_clear(phi, hull.sinkage_m(phi))).unwrap_or(PI);
        // Vanishing stability: first zero after the positive range.
        let vanishing = first_crossing(&heel[1..], &gz[1..], &gz_at).unwrap_or(PI);
        // Largest GZ up to vanishing, refined by a parabola through the three grid points.
        let last = heel.iter().position(|&h| h > vanishing).unwrap_or(n);
        let k = (1..last.max(2)).max_by(|&a, &b| gz[a].total_cmp(&gz[b])).unwrap_or(1);
        let (mut angle_max, mut max_gz) = (heel[k], gz[k]);
        if k < n {
            let (a, b, c) = (gz[k - 1], gz[k], gz[k + 1]);
            let den = a - 2.0 * b + c;
            if den < 0.0 {
                let off = 0.5 * (a - c) / den;
                angle_max = heel[k] + off * GZ_STEP_RAD;
                max_gz = b - 0.25 * (a - c) * off;
            }
        }
        let table = std::sync::Arc::new(GzTable::new(GZ_STEP_RAD, gz.clone(), spec.gm_t_m));
        Ok(Self {
            table,
            heel_rad: heel,
            gz_m: gz,
            sinkage_m: sink,
            gm_t_m: spec.gm_t_m,
            kb_shift_m: kb_shift,
            deck_edge_rad: deck_edge,
            downflooding_rad: downflooding,
            downflooding_name: spec.downflooding.name.clone(),
            vanishing_rad: vanishing,
            max_gz_m: max_gz,
            angle_of_max_gz_rad: angle_max,
        })
    }

    /// The interpolated, odd curve the dynamics use (slope GM_T at upright).
    pub fn table(&self) -> GzTable {
        (*self.table).clone()
    }
}

/// Why a tug capsized.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CapsizeCause {
    /// Heel beyond the downflooding angle.
    Downflooding,
    /// Heel beyond the angle of vanishing stability.
    Vanishing,
    /// Past the angle of maximum GZ, still heeling further, with more energy than the rest of the
    /// curve can absorb.
    PastMaxGz,
}

/// Alarm and capsize state of one tug (part of the tug, so a world clone carries it).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StabilityWatch {
    deck_edge_alarm: bool,
    downflooding_alarm: bool,
    /// Simulated time of the capsize [s], if it happened.
    pub capsized_at_s: Option<f64>,
}

/// What one check found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WatchReport {
    /// Event messages (alarms, capsize).
    pub messages: Vec<String>,
    /// True on the step the tug capsized.
    pub capsized_now: bool,
}

impl StabilityWatch {
    /// Checks heel φ [rad], roll rate p [rad/s] and roll acceleration ṗ [rad/s²] at time `t_s`,
    /// for a tug of roll inertia I₄₄ (rigid body + added) [kg·m²] and weight ρ g ∇ [N].
    ///
    /// Past the angle of maximum GZ and still heeling further, the tug capsizes when its energy
    /// balance reaches the downflooding (or vanishing) angle φ_lim with the heeling moment of the
    /// moment held constant (dynamic stability, Moseley; e.g. Rawson & Tupper §4): with
    /// M_h = I₄₄ ṗ + ρ g ∇ GZ(φ) (damping lumped into M_h [A]),
    /// `½ I₄₄ p² + M_h (φ_lim − φ) − ρ g ∇ ∫_φ^φ_lim GZ dφ > 0` (all in the sense of the heel).
    #[allow(clippy::too_many_arguments)] // the state and the two constants of the energy balance
    pub fn check(&mut self, curve: &GzCurve, t_s: f64, phi: f64, p: f64, p_dot: f64, inertia_kg_m2: f64, weight_n: f64) -> WatchReport {
        let mut r = WatchReport::default();
        if self.capsized_at_s.is_some() {
            return r;
        }
        let a = phi.abs();
        let deg = |x: f64| x.to_degrees();
        let heeling_further = phi * p > 0.0;
        let sign = phi.signum();
        let lim = curve.downflooding_rad.min(curve.vanishing_rad);
        let energy_surplus = || {
            let (pa, pdot_a) = (sign * p, sign * p_dot);
            let m_h = inertia_kg_m2 * pdot_a + weight_n * curve.table.gz_m(a);
            0.5 * inertia_kg_m2 * pa * pa + m_h * (lim - a) - weight_n * (curve.table.integral_m_rad(lim) - curve.table.integral_m_rad(a))
        };
        let cause = if a >= curve.downflooding_rad {
            Some(CapsizeCause::Downflooding)
        } else if a >= curve.vanishing_rad {
            Some(CapsizeCause::Vanishing)
        } else if a > curve.angle_of_max_gz_rad && heeling_further && energy_surplus() > 0.0 {
            Some(CapsizeCause::PastMaxGz)
        } else {
            None
        };
        if let Some(c) = cause {
            let why = match c {
                CapsizeCause::Downflooding => format!("downflooding {:.1}°, {}", deg(curve.downflooding_rad), curve.downflooding_name),
                CapsizeCause::Vanishing => format!("beyond the angle of vanishing stability {:.1}°", deg(curve.vanishing_rad)),
                CapsizeCause::PastMaxGz => format!(
                    "past the angle of maximum GZ {:.1}° and still heeling, more energy than the curve can absorb",
                    deg(curve.angle_of_max_gz_rad)
                ),
            };
            r.messages.push(format!("TUG CAPSIZED at {:.1}° heel ({why}); towlines released, engines stopped", deg(a)));
            self.capsized_at_s = Some(t_s);
            r.capsized_now = true;
            return r;
        }
        if a > curve.deck_edge_rad && !self.deck_edge_alarm {
            self.deck_edge_alarm = true;
            r.messages.push(format!("heel {:.1}°: deck edge immersed (deck-edge angle {:.1}°)", deg(a), deg(curve.deck_edge_rad)));
        } else if a < curve.deck_edge_rad - ALARM_HYSTERESIS_RAD {
            self.deck_edge_alarm = false;
        }
        let df_alarm = DOWNFLOODING_ALARM_FRACTION * curve.downflooding_rad;
        if a > df_alarm && !self.downflooding_alarm {
            self.downflooding_alarm = true;
            r.messages.push(format!(
                "heel {:.1}°: past 80 % of the downflooding angle ({:.1}°, {})",
                deg(a),
                deg(curve.downflooding_rad),
                curve.downflooding_name
            ));
        } else if a < df_alarm - ALARM_HYSTERESIS_RAD {
            self.downflooding_alarm = false;
        }
        r
    }
}
