//! The escort capability on a speed grid: at each grid speed the direct polar (`polar.rs`,
//! models.md §7.1) reduced to its **usable** set-points — equilibria of the escort capability
//! that are dynamically stable, heeled at most a fraction of the tug's escort heel limit and
//! loading the line at most a fraction of its SWL — and the choice, for an ordered force, of
//! the set-point that delivers it: azimuth, rpm, the tug's heading and position relative to the
//! ship, with the heel and tension it holds. This is what a model-based escort controller
//! tracks, what a pilot's order is hinted with, and what the trainer's capability overlay draws.
//!
//! The polar sweeps azimuths 0–180° (thrust to starboard), which puts the tug on the ship's
//! **port** quarter (steering force to port, y < 0); the starboard side is its exact mirror
//! (azimuth, y, heading and steering change sign), which the escort tests check on the polar.
//! On an off-centre towing point (a quarter chock) the two sides differ: the starboard side is
//! then the mirror of the port side of the rig reflected in the centreline, computed as a table
//! of its own ([`CapabilityTable::with_starboard`]).
//!
//! Between grid speeds the table answers with the **highest grid speed at or below** the ship's
//! speed: the escort forces grow with speed (hull lift and drag ∝ U²), so the set-point of a
//! lower speed is one the tug can hold, with some margin; below the lowest grid speed there is
//! no indirect capability to offer. Choices [A]: a steering order is met by the usable point
//! whose |steering| is closest to the order, and among those within [`TOLERANCE_T`] of that one
//! the least heeled; a braking order by the usable point whose braking is closest, and among
//! those within [`TOLERANCE_T`] the one with the least steering (the ship kept on her heading);
//! an order beyond the usable envelope gets the edge point, flagged `at_edge`.

use super::point::EscortPoint;
use super::polar::{PolarSpec, direct_polar};
use super::rig::EscortRig;
use crate::units::{kn_to_m_s, n_to_tonnes};

/// How much further from the ordered force than the closest usable point a set-point may be
/// when it is chosen for a second quality (less heel, less steering) [t] [A]: about the force
/// step between neighbouring points of the default sweep (5° of azimuth).
pub const TOLERANCE_T: f64 = 2.0;

/// The fractions of the operating limits a usable set-point may use (1 = up to the limit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Margins {
    /// Of the tug's escort heel limit.
    pub heel_fraction: f64,
    /// Of the line's safe working load.
    pub tension_fraction: f64,
}

impl Default for Margins {
    fn default() -> Self {
        Self { heel_fraction: 1.0, tension_fraction: 1.0 }
    }
}

/// The side of the ship the tug works on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Port quarter (steers the ship's stern to port).
    Port,
    /// Starboard quarter.
    Starboard,
}

/// One usable steady state of the tug (for the side it was asked for).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetPoint {
    /// Azimuth of both units [deg] (+ thrust to starboard).
    pub azimuth_deg: f64,
    /// Propeller-speed set-point [rpm].
    pub propeller_rpm: f64,
    /// Tug heading relative to the ship [deg].
    pub heading_rel_deg: f64,
    /// Tug ahead of the ship's CO, ship axes [m].
    pub x_rel_m: f64,
    /// Tug to starboard of the ship's CO, ship axes [m].
    pub y_rel_m: f64,
    /// Steering force on the ship [t] (+ to starboard).
    pub steering_t: f64,
    /// Braking force on the ship [t] (+ aft).
    pub braking_t: f64,
    /// Tug heel [deg].
    pub heel_deg: f64,
    /// Largest line tension [t].
    pub tension_t: f64,
}

impl SetPoint {
    fn of(p: &EscortPoint) -> Self {
        Self {
            azimuth_deg: p.azimuth_deg,
            propeller_rpm: p.propeller_rpm_cmd,
            heading_rel_deg: p.heading_rel_deg,
            x_rel_m: p.x_rel_m,
            y_rel_m: p.y_rel_m,
            steering_t: p.steering_t,
            braking_t: p.braking_t,
            heel_deg: p.heel_deg,
            tension_t: p.tension_t,
        }
    }

    /// The same state on the other side of the ship.
    pub fn mirrored(&self) -> Self {
        Self {
            azimuth_deg: -self.azimuth_deg,
            heading_rel_deg: -self.heading_rel_deg,
            y_rel_m: -self.y_rel_m,
            steering_t: -self.steering_t,
            heel_deg: -self.heel_deg,
            ..*self
        }
    }
}

/// An ordered force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Demand {
    /// Steering force of this magnitude [t] (`None`: the most the tug can give).
    Steer(Option<f64>),
    /// Braking force [t] (`None`: the most the tug can give).
    Brake(Option<f64>),
}

/// The set-point chosen for a demand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Choice {
    /// The set-point.
    pub point: SetPoint,
    /// True when the order is beyond the usable envelope: the point is its edge.
    pub at_edge: bool,
    /// The grid speed whose capability answered [kn].
    pub grid_speed_kn: f64,
}

/// The usable set-points on a speed grid (computed for the port side).
#[derive(Clone, Debug, PartialEq)]
pub struct CapabilityTable {
    speeds_kn: Vec<f64>,
    usable: Vec<Vec<SetPoint>>,
    /// Every point of the escort capability at each speed, for the envelope display.
    envelope: Vec<Vec<EnvelopePoint>>,
    /// The heel a usable point may have [deg].
    pub heel_limit_deg: f64,
    /// The tension a usable point may have [t].
    pub tension_limit_t: f64,
    /// The line's safe working load [t].
    pub swl_t: f64,
    /// The ship's length between perpendiculars [m].
    pub ship_lpp_m: f64,
    /// The starboard side's own table when a towing point is off the centreline (a quarter
    /// chock): the port-side table of the rig reflected in the centreline, whose mirror image
    /// the starboard side is. `None`: the starboard side is this table's mirror image.
    starboard: Option<Box<CapabilityTable>>,
}

/// A point of the escort capability (an equilibrium abaft the ship on a taut line, statically
/// stable and above the downflooding angle), as the envelope display draws it (port side).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvelopePoint {
    /// Steering force on the ship [t] (+ to starboard).
    pub steering_t: f64,
    /// Braking force on the ship [t] (+ aft).
    pub braking_t: f64,
    /// Dynamically stable.
    pub stable: bool,
    /// Heeled beyond the table's heel limit.
    pub heel_limited: bool,
    /// Loading the line beyond the table's tension limit.
    pub line_limited: bool,
}

/// A usable point of a polar: in the capability, dynamically stable, inside the limits.
pub fn is_usable(p: &EscortPoint, heel_limit_deg: f64, tension_limit_t: f64) -> bool {
    p.in_capability() && p.dynamically_stable && p.heel_deg.abs() <= heel_limit_deg && p.tension_t <= tension_limit_t
}

impl CapabilityTable {
    /// Solves the polar `spec` at every speed of `speeds_kn` (any order; the rig's own speed is
    /// ignored) and keeps the usable points. About 0.1–0.4 s per speed: build it off the
    /// physics thread, or once before a run.
    pub fn compute(rig: &EscortRig, spec: &PolarSpec, speeds_kn: &[f64], margins: Margins) -> Self {
        let mut speeds: Vec<f64> = speeds_kn.iter().copied().filter(|v| v.is_finite() && *v > 0.0).collect();
        speeds.sort_by(f64::total_cmp);
        speeds.dedup();
        let heel_limit_deg = margins.heel_fraction * rig.tug.particulars.heel_limit_rad.to_degrees();
        let tension_limit_t = margins.tension_fraction * n_to_tonnes(rig.line.swl_n);
        let (usable, envelope) = speeds
            .iter()
            .map(|&v| {
                let mut at = rig.clone();
                at.speed_m_s = kn_to_m_s(v);
                let points = direct_polar(&at, spec, &mut |_, _| {});
                let usable = points.iter().filter(|p| is_usable(p, heel_limit_deg, tension_limit_t)).map(SetPoint::of).collect();
                let envelope = points
                    .iter()
                    .filter(|p| p.in_capability())
                    .map(|p| EnvelopePoint {
                        steering_t: p.steering_t,
                        braking_t: p.braking_t,
                        stable: p.dynamically_stable,
                        heel_limited: p.heel_deg.abs() > heel_limit_deg,
                        line_limited: p.tension_t > tension_limit_t,
                    })
                    .collect();
                (usable, envelope)
            })
            .unzip();
        Self {
            speeds_kn: speeds,
            usable,
            envelope,
            heel_limit_deg,
            tension_limit_t,
            swl_t: n_to_tonnes(rig.line.swl_n),
            ship_lpp_m: rig.ship_lpp_m,
            starboard: None,
        }
    }

    /// This table (computed for a rig's port side) with `twin`, the port-side table of the
    /// same rig reflected in the centreline ([`EscortRig::mirrored`]), answering for the
    /// starboard side: the capability of a tug on an off-centre chock, both sides right.
    pub fn with_starboard(mut self, twin: CapabilityTable) -> Self {
        self.starboard = Some(Box::new(twin));
        self
    }

    /// The table whose port-side rows, mirrored for the starboard side, answer for `side`.
    fn rows_for(&self, side: Side) -> &Self {
        match (side, &self.starboard) {
            (Side::Starboard, Some(twin)) => twin,
            _ => self,
        }
    }

    /// A table with no speed (no usable set-point anywhere).
    pub fn empty() -> Self {
        Self::merge(Vec::new())
    }

    /// One table of the speeds of `parts` (tables of the same rig and margins computed
    /// separately, e.g. in parallel); a speed in several parts is kept once.
    pub fn merge(parts: Vec<CapabilityTable>) -> Self {
        type Row = (f64, (Vec<SetPoint>, Vec<EnvelopePoint>));
        let mut rows: Vec<Row> = Vec::new();
        let (mut heel_limit_deg, mut tension_limit_t, mut swl_t, mut ship_lpp_m) = (0.0, 0.0, 0.0, 0.0);
        for p in parts {
            (heel_limit_deg, tension_limit_t, swl_t, ship_lpp_m) = (p.heel_limit_deg, p.tension_limit_t, p.swl_t, p.ship_lpp_m);
            rows.extend(p.speeds_kn.into_iter().zip(p.usable.into_iter().zip(p.envelope)));
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        rows.dedup_by(|a, b| a.0 == b.0);
        let (speeds_kn, both): (Vec<f64>, Vec<_>) = rows.into_iter().unzip();
        let (usable, envelope) = both.into_iter().unzip();
        Self { speeds_kn, usable, envelope, heel_limit_deg, tension_limit_t, swl_t, ship_lpp_m, starboard: None }
    }

    /// The grid speeds [kn], ascending.
    pub fn speeds_kn(&self) -> &[f64] {
        &self.speeds_kn
    }

    /// The usable set-points answering for `speed_kn` (those of the highest grid speed at or
    /// below it) on `side`, with that grid speed; `None` below the grid.
    pub fn usable_at(&self, speed_kn: f64, side: Side) -> Option<(f64, Vec<SetPoint>)> {
        let t = self.rows_for(side);
        let k = t.speeds_kn.iter().rposition(|v| *v <= speed_kn)?;
        let points = t.usable[k].iter().map(|p| if side == Side::Port { *p } else { p.mirrored() }).collect();
        Some((t.speeds_kn[k], points))
    }

    /// Every point of the escort capability answering for `speed_kn` on `side` (the envelope a
    /// display draws, with its unstable, heel-limited and line-limited points), with the grid
    /// speed; `None` below the grid.
    pub fn envelope_at(&self, speed_kn: f64, side: Side) -> Option<(f64, Vec<EnvelopePoint>)> {
        let t = self.rows_for(side);
        let k = t.speeds_kn.iter().rposition(|v| *v <= speed_kn)?;
        let flip = if side == Side::Port { 1.0 } else { -1.0 };
        Some((t.speeds_kn[k], t.envelope[k].iter().map(|p| EnvelopePoint { steering_t: flip * p.steering_t, ..*p }).collect()))
    }

    /// The largest usable steering (magnitude) and braking forces at `speed_kn` [t].
    pub fn envelope(&self, speed_kn: f64) -> Option<(f64, f64)> {
        let (_, points) = self.usable_at(speed_kn, Side::Port)?;
        let max = |f: fn(&SetPoint) -> f64| points.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
        (!points.is_empty()).then(|| (max(|p| p.steering_t.abs()), max(|p| p.braking_t)))
    }

    /// The set-point that delivers `demand` at `speed_kn` on `side` (see the module doc for
    /// the rule); `None` when there is no usable point at this speed.
    pub fn choose(&self, speed_kn: f64, side: Side, demand: Demand) -> Option<Choice> {
        let (grid_speed_kn, points) = self.usable_at(speed_kn, side)?;
        let by = |cost: &dyn Fn(&SetPoint) -> f64| -> Option<SetPoint> {
            points.iter().copied().filter(|p| cost(p).is_finite()).min_by(|a, b| cost(a).total_cmp(&cost(b)))
        };
        let (point, at_edge) = match demand {
            Demand::Steer(force) => {
                let edge = by(&|p| -p.steering_t.abs())?;
                match force {
                    Some(f) if f < edge.steering_t.abs() => {
                        let nearest = by(&|p| (p.steering_t.abs() - f).abs())?;
                        let gap = (nearest.steering_t.abs() - f).abs();
                        let calm =
                            by(&|p| if (p.steering_t.abs() - f).abs() <= gap + TOLERANCE_T { p.heel_deg.abs() } else { f64::INFINITY })?;
                        (calm, false)
                    }
                    Some(f) => (edge, f > edge.steering_t.abs()),
                    None => (edge, false),
                }
            }
            Demand::Brake(force) => {
                let edge = by(&|p| -p.braking_t)?;
                match force {
                    Some(f) if f < edge.braking_t => {
                        let nearest = by(&|p| (p.braking_t - f).abs())?;
                        let gap = (nearest.braking_t - f).abs();
                        let straight =
                            by(&|p| if (p.braking_t - f).abs() <= gap + TOLERANCE_T { p.steering_t.abs() } else { f64::INFINITY })?;
                        (straight, false)
                    }
                    Some(f) => (edge, f > edge.braking_t),
                    None => (edge, false),
                }
            }
        };
        Some(Choice { point, at_edge, grid_speed_kn })
    }

    /// The usable set-point nearest (in the force plane) to `braking_t`, `steering_t` at
    /// `speed_kn` on `side`: the neighbouring equilibrium a controller moves to when it walks
    /// its demand from one force to another.
    pub fn nearest(&self, speed_kn: f64, side: Side, braking_t: f64, steering_t: f64) -> Option<SetPoint> {
        let (_, points) = self.usable_at(speed_kn, side)?;
        let d = |p: &SetPoint| (p.braking_t - braking_t).hypot(p.steering_t - steering_t);
        points.into_iter().min_by(|a, b| d(a).total_cmp(&d(b)))
    }

    /// As [`Self::nearest`], among the points whose azimuth is within `max_step_deg` of
    /// `azimuth_deg` (the next step of a walk changes the units' azimuth by at most that much);
    /// with none so close, the point of the nearest azimuth.
    pub fn nearest_step(
        &self,
        speed_kn: f64,
        side: Side,
        braking_t: f64,
        steering_t: f64,
        azimuth_deg: f64,
        max_step_deg: f64,
    ) -> Option<SetPoint> {
        let (_, points) = self.usable_at(speed_kn, side)?;
        let turn = |p: &SetPoint| crate::units::wrap_to_pi((p.azimuth_deg - azimuth_deg).to_radians()).abs().to_degrees();
        let d = |p: &SetPoint| (p.braking_t - braking_t).hypot(p.steering_t - steering_t);
        let near = points.iter().filter(|p| turn(p) <= max_step_deg).min_by(|a, b| d(a).total_cmp(&d(b)));
        near.copied().or_else(|| points.iter().copied().min_by(|a, b| turn(a).total_cmp(&turn(b))))
    }

    /// The most braking the tug can give at `speed_kn` on `side` with a steering force within
    /// `band_t` of `steering_t` (the ship kept on her heading while she is stopped); when no
    /// usable point steers that way, the point whose steering is closest.
    pub fn brake_steering(&self, speed_kn: f64, side: Side, steering_t: f64, band_t: f64) -> Option<SetPoint> {
        let (_, points) = self.usable_at(speed_kn, side)?;
        let off = |p: &SetPoint| (p.steering_t - steering_t).abs();
        let within = points.iter().filter(|p| off(p) <= band_t).max_by(|a, b| a.braking_t.total_cmp(&b.braking_t));
        within.copied().or_else(|| points.iter().copied().min_by(|a, b| off(a).total_cmp(&off(b))))
    }

    /// The slope ∂ψ_eq/∂δ of the equilibrium heading against azimuth at `point` (both in the
    /// table at `speed_kn` on `side`), from its neighbour at the same rpm and the nearest
    /// azimuth [rad/rad]; `None` when the point has no usable neighbour.
    pub fn heading_slope(&self, speed_kn: f64, side: Side, point: &SetPoint) -> Option<f64> {
        let (_, points) = self.usable_at(speed_kn, side)?;
        let gap = |p: &SetPoint| (p.azimuth_deg - point.azimuth_deg).abs();
        let n =
            points.iter().filter(|p| p.propeller_rpm == point.propeller_rpm && gap(p) > 1e-9).min_by(|a, b| gap(a).total_cmp(&gap(b)))?;
        Some((n.heading_rel_deg - point.heading_rel_deg) / (n.azimuth_deg - point.azimuth_deg))
    }

    /// A path of usable set-points from `from` to `to` at `speed_kn` on `side`: the usable points
    /// nearest (in the force plane) to `steps` evenly spaced forces on the straight segment
    /// between the two, without repeats. Each step is a small change of azimuth and rpm between
    /// neighbouring stable equilibria, so the line stays loaded on the way (a direct jump from an
    /// indirect steering attitude to a braking one swings the tug through the slack side and
    /// snatches the line).
    pub fn path(&self, speed_kn: f64, side: Side, from: &SetPoint, to: &SetPoint, steps: usize) -> Vec<SetPoint> {
        let Some((_, points)) = self.usable_at(speed_kn, side) else { return Vec::new() };
        let mut out: Vec<SetPoint> = Vec::new();
        for k in 1..=steps.max(1) {
            let f = k as f64 / steps.max(1) as f64;
            let (b, st) = (from.braking_t + f * (to.braking_t - from.braking_t), from.steering_t + f * (to.steering_t - from.steering_t));
            let nearest = if k == steps.max(1) {
                Some(*to)
            } else {
                points.iter().copied().min_by(|x, y| {
                    let d = |p: &SetPoint| (p.braking_t - b).hypot(p.steering_t - st);
                    d(x).total_cmp(&d(y))
                })
            };
            if let Some(p) = nearest
                && out.last() != Some(&p)
                && p != *from
            {
                out.push(p);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::escort::polar::summarize;
    use std::path::Path;
    use std::sync::OnceLock;

    fn asset(rel: &str) -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets").join(rel)
    }

    fn rig(speed_kn: f64) -> EscortRig {
        crate::escort::rig_from_files(
            &asset("vessels/kvlcc2.toml"),
            &asset("vessels/tugs/rastar_3200w.toml"),
            &asset("towlines/hmpe_80mm.toml"),
            speed_kn,
            None,
        )
        .expect("rig")
    }

    fn spec(r: &EscortRig) -> PolarSpec {
        let (lo, hi) = (r.idle_propeller_rpm(), r.max_propeller_rpm());
        PolarSpec {
            azimuths_deg: (0..=36).map(|i| f64::from(i) * 5.0).collect(),
            propeller_rpms: (0..8).map(|i| lo + (hi - lo) * f64::from(i) / 7.0).collect(),
        }
    }

    /// The table at 8 and 10 kn (shared by the tests: each speed is a polar).
    fn table() -> &'static CapabilityTable {
        static T: OnceLock<CapabilityTable> = OnceLock::new();
        T.get_or_init(|| {
            let r = rig(10.0);
            CapabilityTable::compute(&r, &spec(&r), &[10.0, 8.0], Margins::default())
        })
    }

    #[test]
    fn the_table_is_the_polar_reduced_to_its_usable_points() {
        let r = rig(10.0);
        let points = direct_polar(&r, &spec(&r), &mut |_, _| {});
        let t = table();
        let (v, usable) = t.usable_at(10.0, Side::Port).expect("10 kn");
        assert_eq!(v, 10.0);
        let expected: Vec<SetPoint> =
            points.iter().filter(|p| is_usable(p, t.heel_limit_deg, t.tension_limit_t)).map(SetPoint::of).collect();
        assert_eq!(usable, expected);
        // Every usable point inside the limits; the envelope within the capability's.
        assert!(usable.iter().all(|p| p.heel_deg.abs() <= 15.0 + 1e-9 && p.tension_t <= t.tension_limit_t));
        let s = summarize(&r, &points);
        let (steer, brake) = t.envelope(10.0).expect("envelope");
        assert!(steer <= s.max_steering_force_t && brake <= s.max_braking_force_t);
        assert!(steer > 0.5 * s.max_steering_force_t && brake > 0.5 * s.max_braking_force_t, "{steer} {brake}");
    }

    /// The envelope a display draws at 10 kn is the escort polar's at 10 kn: the same largest
    /// steering and braking forces, to the last digit.
    #[test]
    fn the_envelope_at_a_grid_speed_is_the_escort_polar_there() {
        let r = rig(10.0);
        let s = summarize(&r, &direct_polar(&r, &spec(&r), &mut |_, _| {}));
        let (v, points) = table().envelope_at(10.0, Side::Port).expect("10 kn");
        assert_eq!(v, 10.0);
        let steer = points.iter().map(|p| p.steering_t.abs()).fold(0.0, f64::max);
        let brake = points.iter().map(|p| p.braking_t).fold(0.0, f64::max);
        assert_eq!((steer, brake), (s.max_steering_force_t, s.max_braking_force_t));
        assert!(points.iter().any(|p| !p.stable), "the unstable points are kept and marked");
        let (_, stbd) = table().envelope_at(10.0, Side::Starboard).expect("10 kn");
        assert!(stbd.iter().zip(&points).all(|(a, b)| a.steering_t == -b.steering_t && a.braking_t == b.braking_t));
    }

    #[test]
    fn between_grid_speeds_the_lower_speed_answers_and_below_the_grid_nothing() {
        let t = table();
        assert_eq!(t.speeds_kn(), &[8.0, 10.0]);
        assert_eq!(t.usable_at(9.7, Side::Port).map(|u| u.0), Some(8.0));
        assert_eq!(t.usable_at(12.0, Side::Port).map(|u| u.0), Some(10.0));
        assert!(t.usable_at(7.9, Side::Port).is_none());
        assert!(t.choose(5.0, Side::Port, Demand::Steer(Some(30.0))).is_none());
        // The capability grows with speed: the conservative answer is never more than at 10 kn.
        let (s8, b8) = t.envelope(8.0).expect("8 kn");
        let (s10, b10) = t.envelope(10.0).expect("10 kn");
        assert!(s8 < s10 && b8 < b10, "{s8} {s10} {b8} {b10}");
    }

    #[test]
    fn an_order_is_met_by_the_nearest_usable_point_and_beyond_the_envelope_by_its_edge() {
        let t = table();
        let c = t.choose(10.0, Side::Port, Demand::Steer(Some(60.0))).expect("steer 60");
        assert!(!c.at_edge);
        assert!((c.point.steering_t.abs() - 60.0).abs() < 5.0, "{:?}", c.point);
        assert!(c.point.steering_t < 0.0 && c.point.y_rel_m < 0.0, "a port tug steers the stern to port");
        let (steer, brake) = t.envelope(10.0).expect("envelope");
        let edge = t.choose(10.0, Side::Port, Demand::Steer(Some(500.0))).expect("steer 500");
        assert!(edge.at_edge && (edge.point.steering_t.abs() - steer).abs() < 1e-12);
        let max = t.choose(10.0, Side::Port, Demand::Steer(None)).expect("steer max");
        assert!(!max.at_edge && max.point == edge.point);
        let b = t.choose(10.0, Side::Port, Demand::Brake(Some(80.0))).expect("brake 80");
        assert!(!b.at_edge && (b.point.braking_t - 80.0).abs() < 10.0, "{:?}", b.point);
        let b_edge = t.choose(10.0, Side::Port, Demand::Brake(Some(1000.0))).expect("brake 1000");
        assert!(b_edge.at_edge && (b_edge.point.braking_t - brake).abs() < 1e-12);
    }

    #[test]
    fn the_starboard_side_is_the_exact_mirror_of_the_port_side() {
        let t = table();
        for d in [Demand::Steer(Some(60.0)), Demand::Steer(None), Demand::Brake(Some(80.0)), Demand::Brake(None)] {
            let p = t.choose(10.0, Side::Port, d).expect("port");
            let s = t.choose(10.0, Side::Starboard, d).expect("starboard");
            assert_eq!(s.point, p.point.mirrored(), "{d:?}");
            assert_eq!(s.point.steering_t, -p.point.steering_t);
            assert_eq!(s.point.braking_t, p.point.braking_t);
            assert_eq!(s.point.tension_t, p.point.tension_t);
        }
    }

    #[test]
    fn tighter_margins_keep_fewer_points_all_inside_the_tighter_limits() {
        let r = rig(10.0);
        let tight = CapabilityTable::compute(&r, &spec(&r), &[10.0], Margins { heel_fraction: 0.6, tension_fraction: 0.6 });
        let (_, loose) = table().usable_at(10.0, Side::Port).expect("loose");
        let (_, kept) = tight.usable_at(10.0, Side::Port).expect("tight");
        assert!(kept.len() < loose.len() && !kept.is_empty());
        assert!(kept.iter().all(|p| p.heel_deg.abs() <= 9.0 + 1e-9 && p.tension_t <= 0.6 * 165.0 + 1e-9));
        assert!(kept.iter().all(|p| loose.contains(p)), "a tighter table is a subset");
    }

    /// The usable set-points are stable equilibria with fixed commands: a tug given the chosen
    /// set-point's azimuth and rpm (ramped over 30 s, no trim loop) settles on it in the time
    /// domain — from stand-by to "steer 60 t", then on to "brake 80 t" — so an AI tug can carry an
    /// order out by tracking the table's set-point.
    #[test]
    fn the_chosen_set_points_are_reached_in_the_time_domain_with_fixed_commands() {
        use crate::escort::marching::{MarchOptions, Marcher};
        use crate::escort::rig::MimicCommand;
        let r = rig(10.0);
        let t = table();
        let mut m = Marcher::new(&r, MarchOptions::default());
        let mut at: Option<SetPoint> = None;
        for (demand, ordered) in [(Demand::Steer(Some(60.0)), 60.0), (Demand::Brake(Some(80.0)), 80.0)] {
            let c = t.choose(10.0, Side::Port, demand).expect("a set-point");
            // From stand-by straight to the first set-point; from there along a path of usable
            // set-points (the line kept loaded).
            let way = match &at {
                None => vec![c.point],
                Some(from) => t.path(10.0, Side::Port, from, &c.point, 8),
            };
            assert_eq!(way.last(), Some(&c.point));
            let mut p = None;
            for sp in &way {
                let cmd = MimicCommand { azimuth_rad: sp.azimuth_deg.to_radians(), propeller_rpm: sp.propeller_rpm };
                let q = m.point(&cmd, None).expect("march");
                assert!(q.converged && q.line_taut, "{demand:?}: no steady state at {sp:?} on the way: {q:?}");
                p = Some(q);
            }
            at = Some(c.point);
            let p = p.expect("a point");
            assert!(p.converged, "{demand:?}: no steady state: {p:?} for {:?}", c.point);
            let (got, want) = match demand {
                Demand::Steer(_) => (p.steering_t.abs(), c.point.steering_t.abs()),
                Demand::Brake(_) => (p.braking_t, c.point.braking_t),
            };
            assert!((got - want).abs() < 1.0, "{demand:?}: {got} t in the time domain against the set-point's {want} t");
            assert!((got - ordered).abs() < 5.0, "{demand:?}: {got} t for {ordered} t ordered");
            assert!(p.heel_deg.abs() <= t.heel_limit_deg && p.tension_t <= t.tension_limit_t);
        }
    }
}
