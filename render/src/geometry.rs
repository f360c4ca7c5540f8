//! Per-frame geometry: vessels placed from their cached body meshes, navigation lights, the
//! towline tube, tracks on the sea, and force arrows, all in camera-relative render axes.
//!
//! Thin things (towline, tracks, arrows, lights) get a minimum on-screen width of a pixel or
//! two, computed from the pixel footprint at their distance, so they stay visible when far away.

use std::ops::Range;

use glam::DVec3;

use crate::camera::CameraRig;
use crate::frames::{ned_from_body, render_from_ned};
use crate::hull::{BodyMesh, build_vessel};
use crate::mesh::{FrameMesh, Sink, add_cone, add_cylinder, add_octahedron, add_tube};
use crate::palette::{Palette, tension_colour};
use crate::scene::{Arrow, HullShape, SceneFrame, Towline, Track, VesselInstance};

/// Most hull shapes kept built at once.
const HULL_CACHE_SIZE: usize = 16;

/// Height of tracks above the surface (m), so they win the depth test against the sea.
const TRACK_LIFT_M: f64 = 0.05;

/// Cache of body meshes keyed by hull shape.
#[derive(Debug, Default)]
pub(crate) struct HullCache {
    entries: Vec<(HullShape, BodyMesh)>,
}

impl HullCache {
    fn get(&mut self, shape: &HullShape) -> &BodyMesh {
        let index = match self.entries.iter().position(|(s, _)| s == shape) {
            Some(i) => i,
            None => {
                if self.entries.len() >= HULL_CACHE_SIZE {
                    self.entries.remove(0);
                }
                self.entries.push((*shape, build_vessel(shape)));
                self.entries.len() - 1
            }
        };
        &self.entries[index].1
    }
}

/// Index ranges of the frame's geometry.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Ranges {
    /// All opaque geometry.
    pub opaque: Range<u32>,
    /// The arrows (a tail of `opaque`), drawn again faintly where hidden.
    pub arrows: Range<u32>,
}

fn index_count(mesh: &FrameMesh) -> u32 {
    u32::try_from(mesh.indices.len()).unwrap_or(u32::MAX)
}

/// Builds all geometry of `frame` into `mesh` (cleared first).
pub(crate) fn build_frame(mesh: &mut FrameMesh, hulls: &mut HullCache, frame: &SceneFrame, rig: &CameraRig, palette: &Palette) -> Ranges {
    mesh.clear();
    for vessel in &frame.vessels {
        add_vessel(mesh, hulls, vessel, rig, palette);
    }
    for line in &frame.towlines {
        add_towline(mesh, line, rig, palette);
    }
    for track in &frame.tracks {
        add_track(mesh, track, rig, palette);
    }
    let arrows_start = index_count(mesh);
    for arrow in &frame.arrows {
        add_arrow(mesh, arrow, rig, palette);
    }
    let end = index_count(mesh);
    Ranges { opaque: 0..end, arrows: arrows_start..end }
}

fn finite3(v: &[f64; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn add_vessel(mesh: &mut FrameMesh, hulls: &mut HullCache, vessel: &VesselInstance, rig: &CameraRig, palette: &Palette) {
    if !finite3(&vessel.position_ned_m) || !finite3(&vessel.euler_rad) {
        return;
    }
    let body = hulls.get(&vessel.shape);
    let rot = ned_from_body(vessel.euler_rad);
    let offset = DVec3::from_array(vessel.position_ned_m) - rig.eye_ned;
    // seen from its own wheelhouse, a vessel is drawn without its superstructure
    let own = rig.interior && {
        let eye = rot.transpose() * -offset;
        let s = &vessel.shape;
        eye.x.abs() < 0.5 * s.length_m && eye.y.abs() < 0.5 * s.beam_m && eye.z > -(s.depth_m - s.draught_m) - 0.25 * s.length_m - 10.0
    };
    let base = u32::try_from(mesh.vertices.len()).unwrap_or(u32::MAX);
    let mut last_role = None;
    for ((p, n), role) in body.positions.iter().zip(&body.normals).zip(&body.roles) {
        if last_role != Some(*role) {
            mesh.colour = palette.role_colour(*role, vessel.colour);
            last_role = Some(*role);
        }
        let rel = render_from_ned(offset + rot * *p);
        mesh.vertex(rel, render_from_ned(rot * *n));
    }
    for tri in body.indices.chunks_exact(3) {
        if own && body.roles.get(tri[0] as usize).is_some_and(|r| r.is_superstructure()) {
            continue;
        }
        mesh.indices.extend(tri.iter().map(|i| base + i));
    }
    if palette.night && !own {
        for (p, kind) in &body.lights {
            let rel = render_from_ned(offset + rot * *p);
            mesh.colour = palette.light_colour(*kind);
            add_octahedron(mesh, rel, (3.0 * rig.footprint_m(rel)).max(0.25));
        }
    }
}

fn add_towline(mesh: &mut FrameMesh, line: &Towline, rig: &CameraRig, palette: &Palette) {
    let points: Vec<DVec3> = line.points_ned_m.iter().filter(|p| finite3(p)).map(|p| rig.rel(DVec3::from_array(*p))).collect();
    let radii: Vec<f64> = points.iter().map(|p| (1.3 * rig.footprint_m(*p)).max(0.06)).collect();
    mesh.colour = palette.overlay_colour(tension_colour(line.tension_fraction), 0.3);
    add_tube(mesh, &points, &radii, 8);
}

fn add_track(mesh: &mut FrameMesh, track: &Track, rig: &CameraRig, palette: &Palette) {
    let mut points: Vec<DVec3> = Vec::with_capacity(track.points_ned_m.len());
    for p in track.points_ned_m.iter().filter(|p| finite3(p)) {
        let q = rig.rel(DVec3::new(p[0], p[1], -TRACK_LIFT_M));
        if points.last().is_none_or(|l: &DVec3| (*l - q).length() > 1e-3) {
            points.push(q);
        }
    }
    if points.len() < 2 {
        return;
    }
    mesh.colour = palette.overlay_colour(track.colour, 0.8);
    let base = u32::try_from(mesh.vertices.len()).unwrap_or(u32::MAX);
    for i in 0..points.len() {
        let prev = points[i.saturating_sub(1)];
        let next = points[(i + 1).min(points.len() - 1)];
        let d = DVec3::new(next.x - prev.x, 0.0, next.z - prev.z);
        let side = d.cross(DVec3::Y).try_normalize().unwrap_or(DVec3::X);
        let half = (1.0 * rig.footprint_m(points[i])).max(0.3);
        mesh.vertex(points[i] - side * half, DVec3::Y);
        mesh.vertex(points[i] + side * half, DVec3::Y);
    }
    for i in 0..(u32::try_from(points.len()).unwrap_or(u32::MAX) - 1) {
        let (a, b, c, d) = (base + 2 * i, base + 2 * i + 1, base + 2 * i + 2, base + 2 * i + 3);
        mesh.triangle(a, c, d);
        mesh.triangle(a, d, b);
    }
}

fn add_arrow(mesh: &mut FrameMesh, arrow: &Arrow, rig: &CameraRig, palette: &Palette) {
    if !finite3(&arrow.origin_ned_m) || !finite3(&arrow.vector_ned_m) {
        return;
    }
    let origin = rig.rel(DVec3::from_array(arrow.origin_ned_m));
    let v = render_from_ned(DVec3::from_array(arrow.vector_ned_m));
    let len = v.length();
    if !crate::mesh::above(len, 1e-6) {
        return;
    }
    let dir = v / len;
    let radius = (0.015 * len).max(1.5 * rig.footprint_m(origin + v * 0.5));
    let head_len = (0.22 * len).max(5.0 * radius).min(0.45 * len);
    let neck = origin + dir * (len - head_len);
    mesh.colour = palette.overlay_colour(arrow.colour, 0.3);
    add_cylinder(mesh, origin, neck, radius, 8, true);
    add_cone(mesh, neck, origin + v, 2.4 * radius, 10);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Camera, HullShape};

    #[test]
    fn frame_geometry_ranges_and_night_lights() {
        let frame = SceneFrame {
            vessels: vec![VesselInstance {
                shape: HullShape::escort_tug(),
                position_ned_m: [10.0, 0.0, 0.0],
                euler_rad: [0.0, 0.0, 0.3],
                colour: [0.8, 0.1, 0.1],
            }],
            towlines: vec![Towline { points_ned_m: vec![[0.0; 3], [5.0, 0.0, 1.0], [10.0, 0.0, 0.0]], tension_fraction: 0.5 }],
            arrows: vec![Arrow { origin_ned_m: [0.0; 3], vector_ned_m: [0.0, 20.0, 0.0], colour: [1.0, 1.0, 0.0] }],
            tracks: vec![Track { points_ned_m: vec![[0.0; 3], [1.0, 0.0, 0.0], [2.0, 1.0, 0.0]], colour: [1.0, 1.0, 1.0] }],
            camera: Camera::default(),
            lighting: crate::Lighting::Day,
            time_s: 0.0,
            sea: vec![],
        };
        let rig = CameraRig::new(&frame.camera, 320, 240);
        let mut mesh = FrameMesh::default();
        let mut cache = HullCache::default();
        let day = build_frame(&mut mesh, &mut cache, &frame, &rig, &Palette::new(crate::Lighting::Day));
        assert!(day.arrows.start > 0 && day.arrows.end == day.opaque.end && day.arrows.end > day.arrows.start);
        let n = mesh.vertices.len() as u32;
        assert!(mesh.indices.iter().all(|&i| i < n));
        let day_vertices = mesh.vertices.len();
        let night = SceneFrame { lighting: crate::Lighting::Night, ..frame };
        build_frame(&mut mesh, &mut cache, &night, &rig, &Palette::new(crate::Lighting::Night));
        assert!(mesh.vertices.len() > day_vertices, "night adds navigation lights");
    }
}
