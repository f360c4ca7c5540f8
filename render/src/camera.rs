//! Camera math: eye placement for each [`Camera`] mode, the view and projection matrices, and
//! the projection of NED points to pixels.
//!
//! The view matrix is built in render axes (see [`crate::frames`]) relative to the eye, so the
//! matrices carry no large translations. Depth is reversed (1 at the near plane, 0 at infinity or
//! the far plane), which keeps f32 depth precise from the wheelhouse window to the horizon.
//! Perspective cameras use an infinite far plane; the top-down camera is orthographic.

use glam::{DMat4, DVec2, DVec3, DVec4};

use crate::frames::{ned_heading, render_from_ned};
use crate::scene::Camera;

/// Vertical field of view of the perspective cameras (degrees).
pub const PERSPECTIVE_FOV_Y_DEG: f64 = 50.0;

/// Near plane of the perspective cameras (m).
pub const NEAR_PLANE_M: f64 = 0.5;

/// Right-handed perspective projection (view looks down -z) with an infinite far plane and
/// reversed depth in wgpu's 0..=1 range: depth = near / distance. `tan_half_y` is the tangent of
/// half the vertical field of view.
fn perspective_infinite_reverse(tan_half_y: f64, aspect: f64, near: f64) -> DMat4 {
    let f = 1.0 / tan_half_y;
    DMat4::from_cols(
        DVec4::new(f / aspect, 0.0, 0.0, 0.0),
        DVec4::new(0.0, f, 0.0, 0.0),
        DVec4::new(0.0, 0.0, 0.0, -1.0),
        DVec4::new(0.0, 0.0, near, 0.0),
    )
}

/// Right-handed orthographic projection of a `2·half_x` × `2·half_y` box with reversed depth:
/// 1 at `near`, 0 at `far`.
fn orthographic_reverse(half_x: f64, half_y: f64, near: f64, far: f64) -> DMat4 {
    let r = 1.0 / (far - near);
    DMat4::from_cols(
        DVec4::new(1.0 / half_x, 0.0, 0.0, 0.0),
        DVec4::new(0.0, 1.0 / half_y, 0.0, 0.0),
        DVec4::new(0.0, 0.0, r, 0.0),
        DVec4::new(0.0, 0.0, far * r, 1.0),
    )
}

/// Everything the renderer needs to know about a camera for one frame at one viewport size.
#[derive(Clone, Debug)]
pub(crate) struct CameraRig {
    /// Eye position in NED (m).
    pub eye_ned: DVec3,
    /// Camera-relative render coordinates → clip space (reversed depth).
    pub view_proj: DMat4,
    /// Screen-right direction, render axes.
    pub right: DVec3,
    /// Screen-up direction, render axes.
    pub up: DVec3,
    /// Viewing direction, render axes.
    pub forward: DVec3,
    /// Orthographic projection (top-down view).
    pub ortho: bool,
    /// The eye may be inside a vessel (wheelhouse view): that vessel's superstructure is not
    /// drawn.
    pub interior: bool,
    /// Perspective: tangent of the half field of view horizontally; orthographic: half width (m).
    pub half_x: f64,
    /// Perspective: tangent of the half field of view vertically; orthographic: half height (m).
    pub half_y: f64,
    /// Size of one pixel: radians (perspective) or metres (orthographic).
    pub pixel_scale: f64,
    /// Viewport width in pixels.
    pub width: f64,
    /// Viewport height in pixels.
    pub height: f64,
}

impl CameraRig {
    /// The rig of `camera` for a `width` × `height` pixel viewport. A camera with non-finite or
    /// degenerate parameters falls back to [`Camera::default`].
    pub fn new(camera: &Camera, width: u32, height: u32) -> Self {
        let w = f64::from(width.max(1));
        let h = f64::from(height.max(1));
        match Self::try_new(camera, w, h) {
            Some(rig) => rig,
            None => Self::try_new(&Camera::default(), w, h).unwrap_or_else(|| Self::fallback(w, h)),
        }
    }

    fn fallback(w: f64, h: f64) -> Self {
        let half_y = (PERSPECTIVE_FOV_Y_DEG.to_radians() * 0.5).tan();
        Self {
            eye_ned: DVec3::new(0.0, 0.0, -10.0),
            view_proj: perspective_infinite_reverse(half_y, w / h, NEAR_PLANE_M),
            right: DVec3::X,
            up: DVec3::Y,
            forward: DVec3::NEG_Z,
            ortho: false,
            interior: false,
            half_x: half_y * w / h,
            half_y,
            pixel_scale: 2.0 * half_y / h,
            width: w,
            height: h,
        }
    }

    fn try_new(camera: &Camera, w: f64, h: f64) -> Option<Self> {
        let aspect = w / h;
        let (eye_ned, dir_ned, up_hint_ned, ortho) = match camera {
            Camera::Wheelhouse { eye_ned_m, look_at_ned_m } => {
                let eye = DVec3::from_array(*eye_ned_m);
                (eye, DVec3::from_array(*look_at_ned_m) - eye, None, None)
            }
            Camera::Chase { target_ned_m, heading_rad, distance_m, height_m } => {
                let target = DVec3::from_array(*target_ned_m);
                let eye = target - ned_heading(*heading_rad) * *distance_m + DVec3::new(0.0, 0.0, -height_m);
                (eye, target - eye, Some(ned_heading(*heading_rad)), None)
            }
            Camera::Orbit { target_ned_m, azimuth_rad, elevation_rad, distance_m } => {
                let target = DVec3::from_array(*target_ned_m);
                let (se, ce) = elevation_rad.sin_cos();
                let eye = target + DVec3::new(ce * azimuth_rad.cos(), ce * azimuth_rad.sin(), -se) * distance_m.abs().max(1e-3);
                (eye, target - eye, Some(-ned_heading(*azimuth_rad)), None)
            }
            Camera::TopDown { centre_ned_m, span_m, heading_up } => {
                let span = span_m.abs().max(1.0);
                let altitude = span + 500.0;
                let eye = DVec3::new(centre_ned_m[0], centre_ned_m[1], -altitude);
                let up = ned_heading(heading_up.unwrap_or(0.0));
                (eye, DVec3::Z, Some(up), Some((span, altitude)))
            }
        };
        if !eye_ned.is_finite() || !dir_ned.is_finite() || dir_ned.length() < 1e-9 {
            return None;
        }
        let forward = render_from_ned(dir_ned).normalize();
        let mut up_hint = DVec3::Y;
        if forward.dot(up_hint).abs() > 0.999_9 {
            up_hint = render_from_ned(up_hint_ned.unwrap_or(DVec3::X));
        }
        let right = forward.cross(up_hint).normalize();
        let up = right.cross(forward);
        if !right.is_finite() || !up.is_finite() {
            return None;
        }
        let view = DMat4::from_cols(
            DVec4::new(right.x, up.x, -forward.x, 0.0),
            DVec4::new(right.y, up.y, -forward.y, 0.0),
            DVec4::new(right.z, up.z, -forward.z, 0.0),
            DVec4::W,
        );
        let (proj, half_x, half_y) = match ortho {
            Some((span, altitude)) => {
                let (hx, hy) = if aspect >= 1.0 { (0.5 * span * aspect, 0.5 * span) } else { (0.5 * span, 0.5 * span / aspect) };
                // reversed depth: the far plane maps to 0, the near plane to 1
                (orthographic_reverse(hx, hy, 1.0, altitude + 200.0), hx, hy)
            }
            None => {
                let hy = (PERSPECTIVE_FOV_Y_DEG.to_radians() * 0.5).tan();
                (perspective_infinite_reverse(hy, aspect, NEAR_PLANE_M), hy * aspect, hy)
            }
        };
        Some(Self {
            eye_ned,
            view_proj: proj * view,
            right,
            up,
            forward,
            ortho: ortho.is_some(),
            interior: matches!(camera, Camera::Wheelhouse { .. }),
            half_x,
            half_y,
            pixel_scale: 2.0 * half_y / h,
            width: w,
            height: h,
        })
    }

    /// A NED point in camera-relative render coordinates.
    pub fn rel(&self, p_ned: DVec3) -> DVec3 {
        render_from_ned(p_ned - self.eye_ned)
    }

    /// Metres covered by one pixel at camera-relative render position `rel`.
    pub fn footprint_m(&self, rel: DVec3) -> f64 {
        if self.ortho { self.pixel_scale } else { rel.dot(self.forward).max(NEAR_PLANE_M) * self.pixel_scale }
    }

    /// Pixel coordinates (x right, y down, the top-left pixel's centre at (0.5, 0.5)) of a NED
    /// point, or `None` if it lies behind the eye.
    pub fn project(&self, p_ned: DVec3) -> Option<DVec2> {
        let clip = self.view_proj * self.rel(p_ned).extend(1.0);
        if !crate::mesh::above(clip.w, 1e-9) {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        Some(DVec2::new((ndc.x + 1.0) * 0.5 * self.width, (1.0 - ndc.y) * 0.5 * self.height))
    }
}

impl Camera {
    /// Eye position of this camera in NED (m).
    pub fn eye_ned_m(&self) -> [f64; 3] {
        CameraRig::new(self, 1, 1).eye_ned.to_array()
    }
}

/// Projects a NED point (m) to pixel coordinates of a `width` × `height` view seen through
/// `camera`: x to the right and y down, with the top-left pixel's centre at (0.5, 0.5).
/// Returns `None` for a point behind the eye. This is the projection the renderer uses.
pub fn project_to_pixel(camera: &Camera, width: u32, height: u32, point_ned_m: [f64; 3]) -> Option<[f64; 2]> {
    CameraRig::new(camera, width, height).project(DVec3::from_array(point_ned_m)).map(|p| p.to_array())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn top_down_north_up_puts_north_at_top_and_east_at_right() {
        let cam = Camera::TopDown { centre_ned_m: [1000.0, 2000.0, 0.0], span_m: 100.0, heading_up: None };
        let c = project_to_pixel(&cam, 200, 100, [1000.0, 2000.0, 0.0]).unwrap();
        assert!((c[0] - 100.0).abs() < 1e-9 && (c[1] - 50.0).abs() < 1e-9);
        // 100 m across the 100 px height: 1 m per pixel
        let n = project_to_pixel(&cam, 200, 100, [1010.0, 2000.0, 0.0]).unwrap();
        assert!((n[0] - 100.0).abs() < 1e-9 && (n[1] - 40.0).abs() < 1e-9);
        let e = project_to_pixel(&cam, 200, 100, [1000.0, 2020.0, 0.0]).unwrap();
        assert!((e[0] - 120.0).abs() < 1e-9 && (e[1] - 50.0).abs() < 1e-9);
    }

    #[test]
    fn top_down_heading_up_rotates_the_view() {
        // heading east up: east points to the top, south to the right
        let cam = Camera::TopDown { centre_ned_m: [0.0, 0.0, 0.0], span_m: 100.0, heading_up: Some(std::f64::consts::FRAC_PI_2) };
        let e = project_to_pixel(&cam, 100, 100, [0.0, 10.0, 0.0]).unwrap();
        assert!((e[0] - 50.0).abs() < 1e-9 && (e[1] - 40.0).abs() < 1e-9);
        let s = project_to_pixel(&cam, 100, 100, [-10.0, 0.0, 0.0]).unwrap();
        assert!((s[0] - 60.0).abs() < 1e-9 && (s[1] - 50.0).abs() < 1e-9);
    }

    #[test]
    fn chase_camera_sees_its_target_at_the_centre_and_the_point_behind_it_is_hidden() {
        let cam = Camera::Chase { target_ned_m: [5000.0, -3000.0, 0.0], heading_rad: 0.7, distance_m: 120.0, height_m: 40.0 };
        let p = project_to_pixel(&cam, 640, 480, [5000.0, -3000.0, 0.0]).unwrap();
        assert!((p[0] - 320.0).abs() < 1e-6 && (p[1] - 240.0).abs() < 1e-6);
        let eye = DVec3::from_array(cam.eye_ned_m());
        let behind = eye - ned_heading(0.7) * 10.0;
        assert!(project_to_pixel(&cam, 640, 480, behind.to_array()).is_none());
        // starboard of the heading appears on the right
        let stbd = DVec3::new(5000.0, -3000.0, 0.0) + ned_heading(0.7 + std::f64::consts::FRAC_PI_2) * 10.0;
        assert!(project_to_pixel(&cam, 640, 480, stbd.to_array()).unwrap()[0] > 320.0);
    }

    #[test]
    fn depth_is_reversed_one_at_near_zero_at_infinity() {
        let cam = Camera::Wheelhouse { eye_ned_m: [0.0, 0.0, -10.0], look_at_ned_m: [100.0, 0.0, -10.0] };
        let rig = CameraRig::new(&cam, 100, 100);
        let depth = |ahead: f64| {
            let c = rig.view_proj * rig.rel(DVec3::new(ahead, 0.0, -10.0)).extend(1.0);
            c.z / c.w
        };
        assert!((depth(NEAR_PLANE_M) - 1.0).abs() < 1e-12);
        assert!(depth(10.0) > depth(100.0) && depth(100.0) > depth(10_000.0) && depth(1e9) < 1e-9);
        let top = Camera::TopDown { centre_ned_m: [0.0; 3], span_m: 100.0, heading_up: None };
        let rig = CameraRig::new(&top, 100, 100);
        let d = |z: f64| {
            let c = rig.view_proj * rig.rel(DVec3::new(0.0, 0.0, z)).extend(1.0);
            c.z / c.w
        };
        // a mast top (above water) is nearer than the sea surface, which lies inside the range
        assert!(d(-50.0) > d(0.0) && d(0.0) > 0.0 && d(0.0) < 1.0);
    }

    #[test]
    fn degenerate_camera_falls_back() {
        let cam = Camera::Wheelhouse { eye_ned_m: [0.0, f64::NAN, 0.0], look_at_ned_m: [1.0, 0.0, 0.0] };
        let rig = CameraRig::new(&cam, 100, 100);
        assert!(rig.eye_ned.is_finite());
        // straight down from a wheelhouse works too (no NaN basis)
        let cam = Camera::Wheelhouse { eye_ned_m: [0.0, 0.0, -10.0], look_at_ned_m: [0.0, 0.0, 0.0] };
        assert!(CameraRig::new(&cam, 100, 100).right.is_finite());
    }
}
