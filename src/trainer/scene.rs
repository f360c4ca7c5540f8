//! From a physics [`Snapshot`] to the renderer's [`SceneFrame`]: hulls at their poses, the
//! towline coloured by tension (fraction of MBL), force arrows, the tracks, and the camera.
//!
//! Arrows are drawn at [`ARROW_M_PER_TONNE`] metres per tonne-force: the towline's pull on the
//! ship at its tow point (amber), each ASD's thrust on the tug at the unit (cyan), the tug's
//! hull force at midships (magenta). Thrust and hull arrows are drawn horizontally, lifted to
//! just above the tug's main deck so they read over the hull.
//!
//! Cameras ([`CameraMode`], cycled with C or the pad's camera button):
//! * **Chase**: behind and above the tug, looking along the line towards the ship (or along the
//!   tug's heading when there is no line);
//! * **Wheelhouse**: from the tug's wheelhouse, looking at the ship's tow point;
//! * **Orbit**: around the tug, dragged with the mouse (azimuth, elevation) and zoomed with the
//!   scroll wheel;
//! * **Top-down**: a north-up plan over ship and tug, zoomed with the scroll wheel.
//!
//! Both tracks are drawn on the water in the orbit and plan views. Every towline is drawn (one
//! per tug made fast), and, in every view, the **ghost** of the trainee's tug: its waterline
//! outline where the equilibrium that delivers the pilot's present order would put it
//! ([`Snapshot::ghost`], from the escort capability).

use tugsim_render::{Arrow, Camera, HullKind, HullShape, Lighting, SceneFrame, SeaWave, Towline, Track, VesselInstance};
use tugsim_sim::units::TONNE_FORCE;
use tugsim_ui::PaletteKind;

use super::snapshot::{Snapshot, VesselKind, VesselSnap, body_to_ned};
use super::view::History;

/// Arrow length per tonne-force of force [m/t].
pub const ARROW_M_PER_TONNE: f64 = 0.3;
/// Forces below this are not drawn [t].
const ARROW_MIN_T: f64 = 0.5;
/// Tanker topsides colour (sRGB).
pub const TANKER_COLOUR: [f32; 3] = [0.42, 0.13, 0.11];
/// Tug topsides colour (sRGB).
pub const TUG_COLOUR: [f32; 3] = [0.92, 0.40, 0.08];
/// Colour of the line-force arrow.
pub const LINE_FORCE_COLOUR: [f32; 3] = [1.0, 0.78, 0.1];
/// Colour of the thrust arrows.
pub const THRUST_COLOUR: [f32; 3] = [0.1, 0.8, 1.0];
/// Colour of the ghost: where the trainee's tug would lie to deliver the order.
pub const GHOST_COLOUR: [f32; 3] = [0.85, 0.95, 1.0];
/// Colour of the hull-force arrow.
pub const HULL_FORCE_COLOUR: [f32; 3] = [0.9, 0.3, 0.9];

/// The cameras, in cycling order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CameraMode {
    /// Behind the tug, looking along the line.
    #[default]
    Chase,
    /// From the tug's wheelhouse at the ship.
    Wheelhouse,
    /// Around the tug, mouse-controlled.
    Orbit,
    /// Plan view, north up.
    TopDown,
}

impl CameraMode {
    /// All modes in cycling order.
    pub const ALL: [CameraMode; 4] = [CameraMode::Chase, CameraMode::Wheelhouse, CameraMode::Orbit, CameraMode::TopDown];

    /// The next mode.
    pub fn next(self) -> Self {
        let i = Self::ALL.iter().position(|m| *m == self).unwrap_or(0);
        Self::ALL[(i + 1) % Self::ALL.len()]
    }

    /// Name for the on-screen label.
    pub fn label(self) -> &'static str {
        match self {
            CameraMode::Chase => "CHASE",
            CameraMode::Wheelhouse => "WHEELHOUSE",
            CameraMode::Orbit => "ORBIT — drag to turn, scroll to zoom",
            CameraMode::TopDown => "PLAN — scroll to zoom",
        }
    }
}

/// The mouse-controlled camera parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitState {
    /// Bearing of the eye from the tug, relative to the tug's heading [rad].
    pub azimuth_rad: f64,
    /// Elevation of the eye [rad].
    pub elevation_rad: f64,
    /// Distance from the tug [m].
    pub distance_m: f64,
    /// Plan view zoom: ground span as a multiple of the automatic span.
    pub plan_zoom: f64,
}

impl Default for OrbitState {
    fn default() -> Self {
        Self { azimuth_rad: 135f64.to_radians(), elevation_rad: 0.35, distance_m: 120.0, plan_zoom: 1.0 }
    }
}

impl OrbitState {
    /// Applies a mouse drag [points] to azimuth and elevation.
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.azimuth_rad = (self.azimuth_rad - f64::from(dx) * 0.008).rem_euclid(std::f64::consts::TAU);
        self.elevation_rad = (self.elevation_rad + f64::from(dy) * 0.005).clamp(0.03, 1.45);
    }

    /// Applies a scroll [points] to the distance (orbit) or span (plan).
    pub fn zoom(&mut self, mode: CameraMode, scroll: f32) {
        let k = (-f64::from(scroll) * 0.003).exp();
        match mode {
            CameraMode::TopDown => self.plan_zoom = (self.plan_zoom * k).clamp(0.1, 20.0),
            _ => self.distance_m = (self.distance_m * k).clamp(25.0, 5000.0),
        }
    }
}

fn hull(v: &VesselSnap) -> HullShape {
    let [l, b, d, t] = v.dims_m;
    let (kind, fallback) = match v.kind {
        VesselKind::Tanker => (HullKind::Tanker, HullShape::kvlcc2()),
        VesselKind::Tug => (HullKind::Tug, HullShape::escort_tug()),
    };
    let shape = HullShape::new(kind, l, b, d, t);
    if shape.is_valid() { shape } else { fallback }
}

fn scaled(force_n: [f64; 3]) -> [f64; 3] {
    let k = ARROW_M_PER_TONNE / TONNE_FORCE;
    [force_n[0] * k, force_n[1] * k, force_n[2] * k]
}

fn big_enough(force_n: [f64; 3]) -> bool {
    force_n[0].hypot(force_n[1]).hypot(force_n[2]) >= ARROW_MIN_T * TONNE_FORCE
}

fn lifted(p: [f64; 3], z: f64) -> [f64; 3] {
    [p[0], p[1], z]
}

/// The scene's light for a console palette: the 3D view follows the instruments.
pub fn lighting(palette: PaletteKind) -> Lighting {
    match palette {
        PaletteKind::Day => Lighting::Day,
        PaletteKind::Dusk => Lighting::Dusk,
        PaletteKind::Night => Lighting::Night,
        PaletteKind::Bright => Lighting::Bright,
    }
}

/// The scene for a snapshot, lit as `lighting`.
pub fn scene_frame(s: &Snapshot, history: &History, mode: CameraMode, orbit: &OrbitState, lighting: Lighting) -> SceneFrame {
    let mut frame = SceneFrame { lighting, time_s: s.time_s, ..SceneFrame::default() };
    for v in &s.vessels {
        let colour = match v.kind {
            VesselKind::Tanker => TANKER_COLOUR,
            VesselKind::Tug => TUG_COLOUR,
        };
        frame.vessels.push(VesselInstance {
            shape: hull(v),
            position_ned_m: [v.eta[0], v.eta[1], v.eta[2]],
            euler_rad: [v.eta[3], v.eta[4], v.eta[5]],
            colour,
        });
    }
    for l in &s.lines {
        if !l.broken && l.shape_ned_m.len() >= 2 {
            let fraction = if l.mbl_n > 0.0 { (l.tension_max_n / l.mbl_n) as f32 } else { 0.0 };
            frame.towlines.push(Towline { points_ned_m: l.shape_ned_m.clone(), tension_fraction: fraction });
        }
        if l.a_vessel.is_some() && big_enough(l.force_a_ned_n) {
            frame.arrows.push(Arrow { origin_ned_m: l.a_ned_m, vector_ned_m: scaled(l.force_a_ned_n), colour: LINE_FORCE_COLOUR });
        }
    }
    if let (Some(t), Some(v)) = (&s.tug, s.tug_vessel()) {
        for u in &t.units {
            if big_enough(u.force_ned_n) {
                let f = scaled(u.force_ned_n);
                frame.arrows.push(Arrow {
                    origin_ned_m: lifted(u.position_ned_m, -0.6),
                    vector_ned_m: [f[0], f[1], 0.0],
                    colour: THRUST_COLOUR,
                });
            }
        }
        if big_enough(t.hull_force_ned_n) {
            let f = scaled(t.hull_force_ned_n);
            frame.arrows.push(Arrow {
                origin_ned_m: [v.eta[0], v.eta[1], -(v.dims_m[2] - v.dims_m[3]) - 1.0],
                vector_ned_m: [f[0], f[1], 0.0],
                colour: HULL_FORCE_COLOUR,
            });
        }
    }
    // Tracks help from above; from the low chase and wheelhouse eyes the tug's own wake line
    // would run under the camera and hide the water.
    let show_tracks = matches!(mode, CameraMode::Orbit | CameraMode::TopDown);
    for (track, colour) in [(&history.ship, [0.85, 0.55, 0.45]), (&history.tug, [1.0, 0.7, 0.3])] {
        if show_tracks && track.len() >= 2 {
            frame.tracks.push(Track { points_ned_m: track.points().map(|p| [p[0], p[1], 0.0]).collect(), colour });
        }
    }
    if let (Some(g), Some(v)) = (s.ghost, s.tug_vessel()) {
        frame.tracks.push(Track { points_ned_m: ghost_outline(g, v.dims_m[0], v.dims_m[1]), colour: GHOST_COLOUR });
    }
    frame.sea = s.environment.sea.iter().map(|w| SeaWave { k_ned: [w[0], w[1]], amplitude_m: w[2], phase_rad: w[3] }).collect();
    frame.camera = camera(s, mode, orbit);
    frame
}

/// The ghost's outline on the water: the tug's waterline footprint (a pointed bow, a square
/// transom) of `length` × `beam` [m] at `[north, east, heading]`, closed.
pub fn ghost_outline(g: [f64; 3], length: f64, beam: f64) -> Vec<[f64; 3]> {
    let (h, b) = (length / 2.0, beam / 2.0);
    let body = [[h, 0.0], [0.2 * h, b], [-h, 0.9 * b], [-h, -0.9 * b], [0.2 * h, -b], [h, 0.0]];
    let (sp, cp) = g[2].sin_cos();
    body.iter().map(|p| [g[0] + cp * p[0] - sp * p[1], g[1] + sp * p[0] + cp * p[1], 0.0]).collect()
}

/// The camera for a mode.
pub fn camera(s: &Snapshot, mode: CameraMode, orbit: &OrbitState) -> Camera {
    let tug = s.tug_vessel();
    let ship = s.tanker_vessel();
    let focus = tug.or(ship).or(s.vessels.first());
    let Some(focus) = focus else { return Camera::default() };
    let at = [focus.eta[0], focus.eta[1], -3.0];
    // Where the tug looks: the ship's tow point, else the ship, else ahead.
    let look = s
        .line
        .as_ref()
        .filter(|l| l.a_vessel.is_some() && tug.is_some())
        .map(|l| l.a_ned_m)
        .or_else(|| ship.filter(|_| tug.is_some()).map(|v| [v.eta[0], v.eta[1], -10.0]));
    match mode {
        CameraMode::Chase => {
            let heading = look.map_or(focus.eta[5], |p| (p[1] - at[1]).atan2(p[0] - at[0]));
            Camera::Chase { target_ned_m: at, heading_rad: heading, distance_m: 75.0, height_m: 24.0 }
        }
        CameraMode::Wheelhouse => {
            let eye = match (tug, &s.tug) {
                (Some(v), Some(t)) => body_to_ned(&v.eta, t.wheelhouse_in_body_m),
                _ => [at[0], at[1], -20.0],
            };
            let look_at = look.unwrap_or_else(|| {
                let (sp, cp) = focus.eta[5].sin_cos();
                [at[0] + 200.0 * cp, at[1] + 200.0 * sp, -5.0]
            });
            Camera::Wheelhouse { eye_ned_m: eye, look_at_ned_m: look_at }
        }
        CameraMode::Orbit => Camera::Orbit {
            target_ned_m: at,
            azimuth_rad: focus.eta[5] + orbit.azimuth_rad,
            elevation_rad: orbit.elevation_rad,
            distance_m: orbit.distance_m,
        },
        CameraMode::TopDown => {
            let (centre, span) = match (tug, ship) {
                (Some(a), Some(b)) if !std::ptr::eq(a, b) => {
                    let d = (a.eta[0] - b.eta[0]).hypot(a.eta[1] - b.eta[1]);
                    ([(a.eta[0] + b.eta[0]) / 2.0, (a.eta[1] + b.eta[1]) / 2.0, 0.0], (d + b.dims_m[0].max(a.dims_m[0])) * 1.3)
                }
                _ => ([at[0], at[1], 0.0], focus.dims_m[0] * 4.0),
            };
            Camera::TopDown { centre_ned_m: centre, span_m: (span.max(150.0) * orbit.plan_zoom).max(20.0), heading_up: None }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_cycle_visits_all() {
        let mut m = CameraMode::default();
        let mut seen = vec![m];
        for _ in 0..3 {
            m = m.next();
            seen.push(m);
        }
        assert_eq!(m.next(), CameraMode::Chase);
        assert_eq!(seen.len(), 4);
        assert!(CameraMode::ALL.iter().all(|c| seen.contains(c)));
    }

    #[test]
    fn arrows_scale_with_force() {
        let f = scaled([0.0, 100.0 * TONNE_FORCE, 0.0]);
        assert!((f[1] - 30.0).abs() < 1e-9);
        assert!(!big_enough([0.1 * TONNE_FORCE, 0.0, 0.0]));
    }
}
