//! Frame conventions and conversions.
//!
//! * **NED** (the simulator's earth frame): x north, y east, z down, metres, f64.
//! * **Body** (per vessel): x forward, y starboard, z down; origin at midship on the waterline.
//!   `world_from_body = Rz(ψ)·Ry(θ)·Rx(φ)` with the zyx Euler angles `[φ, θ, ψ]`.
//! * **Render** (what the GPU sees): x east, y up, z south, right-handed, in f32 and relative to
//!   the camera eye, so that a vessel 10 km from the NED origin does not jitter. The conversion is
//!   the proper rotation `render = (ned.y, -ned.z, -ned.x)` (determinant +1), so it maps
//!   right-handed NED to right-handed render coordinates and turns normals the same way as points.

use glam::{DMat3, DVec3};

/// Converts a NED vector (north, east, down) to render axes (east, up, south).
pub fn render_from_ned(v: DVec3) -> DVec3 {
    DVec3::new(v.y, -v.z, -v.x)
}

/// Converts a render-axes vector (east, up, south) back to NED (north, east, down).
pub fn ned_from_render(v: DVec3) -> DVec3 {
    DVec3::new(-v.z, v.x, -v.y)
}

/// The body-to-NED rotation `Rz(ψ)·Ry(θ)·Rx(φ)` for zyx Euler angles `[φ, θ, ψ]` (rad).
pub fn ned_from_body(euler_rad: [f64; 3]) -> DMat3 {
    let [roll, pitch, yaw] = euler_rad;
    DMat3::from_rotation_z(yaw) * DMat3::from_rotation_y(pitch) * DMat3::from_rotation_x(roll)
}

/// Unit NED vector of a horizontal heading ψ (rad, clockwise from north).
pub fn ned_heading(heading_rad: f64) -> DVec3 {
    DVec3::new(heading_rad.cos(), heading_rad.sin(), 0.0)
}

/// Converts an sRGB component in 0..=1 to linear light.
pub fn srgb_to_linear(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.040_45 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// Converts an sRGB colour to linear light.
pub fn srgb3_to_linear(c: [f32; 3]) -> [f32; 3] {
    [srgb_to_linear(c[0]), srgb_to_linear(c[1]), srgb_to_linear(c[2])]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn render_axes_are_a_proper_rotation() {
        let m = DMat3::from_cols(render_from_ned(DVec3::X), render_from_ned(DVec3::Y), render_from_ned(DVec3::Z));
        assert!((m.determinant() - 1.0).abs() < 1e-12);
        // north is -z (into the screen of an unrotated camera), east is +x, down is -y
        assert_eq!(render_from_ned(DVec3::X), DVec3::new(0.0, 0.0, -1.0));
        assert_eq!(render_from_ned(DVec3::Y), DVec3::X);
        assert_eq!(render_from_ned(DVec3::Z), DVec3::new(0.0, -1.0, 0.0));
        let v = DVec3::new(1.5, -2.0, 3.25);
        assert_eq!(ned_from_render(render_from_ned(v)), v);
    }

    #[test]
    fn euler_yaw_turns_bow_east_and_roll_dips_starboard() {
        let r = ned_from_body([0.0, 0.0, std::f64::consts::FRAC_PI_2]);
        assert!((r * DVec3::X - DVec3::Y).length() < 1e-12);
        // positive roll: starboard side goes down (+z)
        let r = ned_from_body([0.3, 0.0, 0.0]);
        assert!((r * DVec3::Y).z > 0.0);
        // positive pitch: bow goes up (-z)
        let r = ned_from_body([0.0, 0.2, 0.0]);
        assert!((r * DVec3::X).z < 0.0);
    }
}
