//! The plain description of what to draw in one frame.
//!
//! Everything here is data in the simulator's conventions: the NED earth frame (x north, y east,
//! z down, metres), zyx Euler angles for attitude, SI units, f64 for positions. The renderer turns
//! it into geometry each frame; nothing here holds GPU state.

/// The family a procedural hull is built from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum HullKind {
    /// A large crude carrier: long parallel midbody, full but fine-ended bow, flat deck,
    /// accommodation block and funnel aft, small forecastle.
    Tanker,
    /// An ASD escort tug: short and beamy, raised forecastle, wheelhouse forward of midships,
    /// black fender at the sheer, towing staple and winch on the foredeck.
    Tug,
}

/// Principal dimensions from which a hull is built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HullShape {
    /// Hull family.
    pub kind: HullKind,
    /// Overall length (m); the hull spans body x from `-length_m/2` (stern) to `+length_m/2` (bow).
    pub length_m: f64,
    /// Moulded beam at the deck (m).
    pub beam_m: f64,
    /// Moulded depth, keel to main deck at side (m).
    pub depth_m: f64,
    /// Draught of the hull body, keel to the design waterline (m). The body origin lies on the
    /// waterline, so the keel is at body z = `+draught_m` and the main deck at
    /// z = `-(depth_m - draught_m)`.
    pub draught_m: f64,
}

impl HullShape {
    /// A hull shape from its principal dimensions (m).
    pub const fn new(kind: HullKind, length_m: f64, beam_m: f64, depth_m: f64, draught_m: f64) -> Self {
        Self { kind, length_m, beam_m, depth_m, draught_m }
    }

    /// The KVLCC2 tanker's principal dimensions: 320 × 58 m, depth 30 m, draught 20.8 m.
    pub const fn kvlcc2() -> Self {
        Self::new(HullKind::Tanker, 320.0, 58.0, 30.0, 20.8)
    }

    /// The generic 32 m ASD escort tug: 32 × 12.8 m, depth 5.4 m, canoe-body draught 4.0 m.
    pub const fn escort_tug() -> Self {
        Self::new(HullKind::Tug, 32.0, 12.8, 5.4, 4.0)
    }

    /// Whether every dimension is finite and positive, and the draught below the depth.
    pub fn is_valid(&self) -> bool {
        let dims = [self.length_m, self.beam_m, self.depth_m, self.draught_m];
        dims.iter().all(|d| d.is_finite() && *d > 0.0) && self.draught_m < self.depth_m
    }
}

/// One vessel to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct VesselInstance {
    /// Hull built from these principal dimensions.
    pub shape: HullShape,
    /// Position of the body origin (midship, on the design waterline) in NED (m).
    pub position_ned_m: [f64; 3],
    /// Attitude as zyx Euler angles `[roll φ, pitch θ, yaw ψ]` (rad);
    /// `R = Rz(ψ)·Ry(θ)·Rx(φ)` maps body vectors to NED.
    pub euler_rad: [f64; 3],
    /// Topsides colour, sRGB components in 0..=1 (the hull above the waterline).
    pub colour: [f32; 3],
}

/// The towline, drawn as a tube along a polyline and coloured by its tension.
#[derive(Clone, Debug, PartialEq)]
pub struct Towline {
    /// Points along the line in NED (m), from one end to the other. Non-finite points are skipped.
    pub points_ned_m: Vec<[f64; 3]>,
    /// Tension as a fraction of the minimum breaking load: 0 = slack (green), 0.5 (amber),
    /// 1 = at MBL (red). Clamped to 0..=1.
    pub tension_fraction: f32,
}

/// A force arrow: a shaft with a conical head.
#[derive(Clone, Debug, PartialEq)]
pub struct Arrow {
    /// Tail of the arrow in NED (m).
    pub origin_ned_m: [f64; 3],
    /// The arrow itself, already scaled to metres, in NED. The head lies at `origin + vector`.
    pub vector_ned_m: [f64; 3],
    /// sRGB colour in 0..=1.
    pub colour: [f32; 3],
}

/// A track drawn as a thin line on the sea surface.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// Points in NED (m); their z is ignored (the line lies on the surface).
    pub points_ned_m: Vec<[f64; 3]>,
    /// sRGB colour in 0..=1.
    pub colour: [f32; 3],
}

/// Where the view is seen from.
///
/// The perspective cameras use a vertical field of view of [`crate::PERSPECTIVE_FOV_Y_DEG`].
#[derive(Clone, Debug, PartialEq)]
pub enum Camera {
    /// From a point (a wheelhouse window) towards another point.
    Wheelhouse {
        /// Eye position in NED (m).
        eye_ned_m: [f64; 3],
        /// Point looked at, in NED (m).
        look_at_ned_m: [f64; 3],
    },
    /// Behind and above a target, looking at it along a heading.
    Chase {
        /// Point looked at, in NED (m).
        target_ned_m: [f64; 3],
        /// Direction the camera looks in, clockwise from north (rad); the eye is `distance_m`
        /// behind the target along this heading.
        heading_rad: f64,
        /// Horizontal distance from the target to the eye (m).
        distance_m: f64,
        /// Height of the eye above the target (m).
        height_m: f64,
    },
    /// On a sphere around a target, looking at it.
    Orbit {
        /// Point looked at, in NED (m).
        target_ned_m: [f64; 3],
        /// Bearing from the target to the eye, clockwise from north (rad).
        azimuth_rad: f64,
        /// Elevation of the eye above the target's horizontal plane (rad).
        elevation_rad: f64,
        /// Distance from the target to the eye (m).
        distance_m: f64,
    },
    /// Straight down, orthographic (a plan view).
    TopDown {
        /// Point at the centre of the view, NED (m); its z is ignored.
        centre_ned_m: [f64; 3],
        /// Ground distance across the shorter side of the view (m).
        span_m: f64,
        /// `None`: north up. `Some(ψ)`: the heading ψ (rad, clockwise from north) points up.
        heading_up: Option<f64>,
    },
}

impl Default for Camera {
    fn default() -> Self {
        Camera::Orbit { target_ned_m: [0.0; 3], azimuth_rad: std::f64::consts::PI, elevation_rad: 0.3, distance_m: 200.0 }
    }
}

/// Everything drawn in one frame.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SceneFrame {
    /// Vessels to draw.
    pub vessels: Vec<VesselInstance>,
    /// The towlines that are connected (one per tug made fast).
    pub towlines: Vec<Towline>,
    /// Force arrows. Parts hidden behind or inside other geometry are drawn faintly through it.
    pub arrows: Vec<Arrow>,
    /// Tracks on the sea surface.
    pub tracks: Vec<Track>,
    /// Viewpoint.
    pub camera: Camera,
    /// The light: day, dusk, night (dark sea and sky, navigation lights, lit wheelhouse
    /// windows) or bright, after the console palette.
    pub lighting: crate::Lighting,
    /// Time (s) that animates the sea ripples; a fixed value gives a fixed picture.
    pub time_s: f64,
    /// The sea's largest wave components (at most [`MAX_SEA_WAVES`]), which shade the water
    /// with their slopes: the same sea the physics moves the vessels in.
    pub sea: Vec<SeaWave>,
}

/// The most sea components the renderer draws.
pub const MAX_SEA_WAVES: usize = 8;

/// One component of the sea: the elevation η(x) = a cos(φ − k·x) over the NED plane at the
/// frame's time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeaWave {
    /// Wave vector (k_north, k_east) [rad/m], along the direction of travel.
    pub k_ned: [f64; 2],
    /// Amplitude a [m].
    pub amplitude_m: f64,
    /// Phase φ at the NED origin at the frame's time [rad].
    pub phase_rad: f64,
}
