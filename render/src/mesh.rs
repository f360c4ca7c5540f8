//! Triangle-mesh building blocks: the GPU vertex format, a vertex/index sink, and primitive
//! shapes (quads, boxes, cylinders, cones, tubes, octahedra) written into any sink.
//!
//! Primitives take positions and directions in whatever right-handed frame the sink is in (body
//! NED for hull meshes, camera-relative render axes for per-frame geometry). Normals point out of
//! the solid. Back faces are not culled, so winding order does not matter.

use bytemuck::{Pod, Zeroable};
use glam::DVec3;

/// One GPU vertex: camera-relative position (render axes, m), normal, and linear colour whose
/// alpha is the emissive fraction (0 = fully lit, 1 = unlit, shown at full colour).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub(crate) struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub colour: [f32; 4],
}

/// Something triangles can be written into; the sink supplies the colour or material itself.
pub(crate) trait Sink {
    /// Adds a vertex and returns its index.
    fn vertex(&mut self, p: DVec3, n: DVec3) -> u32;
    /// Adds a triangle by vertex indices.
    fn triangle(&mut self, a: u32, b: u32, c: u32);

    /// Adds a quad `a b c d` (in order around its edge) with one flat normal.
    fn quad(&mut self, a: DVec3, b: DVec3, c: DVec3, d: DVec3, n: DVec3) {
        let ia = self.vertex(a, n);
        let ib = self.vertex(b, n);
        let ic = self.vertex(c, n);
        let id = self.vertex(d, n);
        self.triangle(ia, ib, ic);
        self.triangle(ia, ic, id);
    }
}

/// Per-frame geometry in camera-relative render axes, coloured by `colour`.
#[derive(Debug, Default)]
pub(crate) struct FrameMesh {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
    /// Linear RGB + emissive fraction given to the vertices added next.
    pub colour: [f32; 4],
}

impl FrameMesh {
    /// Removes all geometry, keeping the allocations.
    pub fn clear(&mut self) {
        self.vertices.clear();
        self.indices.clear();
    }
}

impl Sink for FrameMesh {
    fn vertex(&mut self, p: DVec3, n: DVec3) -> u32 {
        let index = u32::try_from(self.vertices.len()).unwrap_or(u32::MAX);
        self.vertices.push(Vertex { position: p.as_vec3().to_array(), normal: n.as_vec3().to_array(), colour: self.colour });
        index
    }

    fn triangle(&mut self, a: u32, b: u32, c: u32) {
        self.indices.extend_from_slice(&[a, b, c]);
    }
}

/// `x > min`, false for NaN.
pub(crate) fn above(x: f64, min: f64) -> bool {
    x > min
}

/// Two unit vectors perpendicular to `axis` (unit) and to each other.
pub(crate) fn perpendicular_basis(axis: DVec3) -> (DVec3, DVec3) {
    let other = if axis.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let u = axis.cross(other).normalize();
    let v = axis.cross(u);
    (u, v)
}

/// An axis-aligned box between corners `lo` and `hi`, flat-shaded.
pub(crate) fn add_box(sink: &mut impl Sink, lo: DVec3, hi: DVec3) {
    let (x0, y0, z0) = (lo.x, lo.y, lo.z);
    let (x1, y1, z1) = (hi.x, hi.y, hi.z);
    let p = |x, y, z| DVec3::new(x, y, z);
    sink.quad(p(x1, y0, z0), p(x1, y1, z0), p(x1, y1, z1), p(x1, y0, z1), DVec3::X);
    sink.quad(p(x0, y0, z0), p(x0, y0, z1), p(x0, y1, z1), p(x0, y1, z0), DVec3::NEG_X);
    sink.quad(p(x0, y1, z0), p(x0, y1, z1), p(x1, y1, z1), p(x1, y1, z0), DVec3::Y);
    sink.quad(p(x0, y0, z0), p(x1, y0, z0), p(x1, y0, z1), p(x0, y0, z1), DVec3::NEG_Y);
    sink.quad(p(x0, y0, z1), p(x1, y0, z1), p(x1, y1, z1), p(x0, y1, z1), DVec3::Z);
    sink.quad(p(x0, y0, z0), p(x0, y1, z0), p(x1, y1, z0), p(x1, y0, z0), DVec3::NEG_Z);
}

/// A closed cylinder from `a` to `b` with `sides` facets, smooth-shaded sides and flat caps.
pub(crate) fn add_cylinder(sink: &mut impl Sink, a: DVec3, b: DVec3, radius: f64, sides: u32, caps: bool) {
    let axis = b - a;
    if !above(axis.length(), 1e-9) || !above(radius, 0.0) {
        return;
    }
    let dir = axis.normalize();
    let (u, v) = perpendicular_basis(dir);
    let ring = |k: u32| {
        let t = std::f64::consts::TAU * f64::from(k) / f64::from(sides);
        u * t.cos() + v * t.sin()
    };
    let mut first = None;
    for k in 0..=sides {
        let n = ring(k);
        let i0 = sink.vertex(a + n * radius, n);
        let i1 = sink.vertex(b + n * radius, n);
        if let Some((p0, p1)) = first {
            sink.triangle(p0, i0, i1);
            sink.triangle(p0, i1, p1);
        }
        first = Some((i0, i1));
    }
    if caps {
        for (centre, n) in [(a, -dir), (b, dir)] {
            let c = sink.vertex(centre, n);
            let mut prev = sink.vertex(centre + ring(0) * radius, n);
            for k in 1..=sides {
                let cur = sink.vertex(centre + ring(k) * radius, n);
                sink.triangle(c, prev, cur);
                prev = cur;
            }
        }
    }
}

/// A cone with its base disc at `base` (radius `radius`) and its apex at `tip`.
pub(crate) fn add_cone(sink: &mut impl Sink, base: DVec3, tip: DVec3, radius: f64, sides: u32) {
    let axis = tip - base;
    let len = axis.length();
    if !above(len, 1e-9) || !above(radius, 0.0) {
        return;
    }
    let dir = axis / len;
    let (u, v) = perpendicular_basis(dir);
    // side normal tilts towards the tip by the half-angle
    let slope = radius / len;
    let mut prev: Option<(u32, u32)> = None;
    for k in 0..=sides {
        let t = std::f64::consts::TAU * f64::from(k) / f64::from(sides);
        let radial = u * t.cos() + v * t.sin();
        let n = (radial + dir * slope).normalize();
        let ib = sink.vertex(base + radial * radius, n);
        let it = sink.vertex(tip, n);
        if let Some((pb, _)) = prev {
            sink.triangle(pb, ib, it);
        }
        prev = Some((ib, it));
    }
    let c = sink.vertex(base, -dir);
    let mut last = None;
    for k in 0..=sides {
        let t = std::f64::consts::TAU * f64::from(k) / f64::from(sides);
        let i = sink.vertex(base + (u * t.cos() + v * t.sin()) * radius, -dir);
        if let Some(p) = last {
            sink.triangle(c, p, i);
        }
        last = Some(i);
    }
}

/// A small octahedron (a point light's blob) of circumradius `radius`.
pub(crate) fn add_octahedron(sink: &mut impl Sink, centre: DVec3, radius: f64) {
    let axes = [DVec3::X, DVec3::NEG_X, DVec3::Y, DVec3::NEG_Y, DVec3::Z, DVec3::NEG_Z];
    for sx in [0usize, 1] {
        for sy in [2usize, 3] {
            for sz in [4usize, 5] {
                let (a, b, c) = (axes[sx], axes[sy], axes[sz]);
                let n = (a + b + c).normalize();
                let ia = sink.vertex(centre + a * radius, n);
                let ib = sink.vertex(centre + b * radius, n);
                let ic = sink.vertex(centre + c * radius, n);
                sink.triangle(ia, ib, ic);
            }
        }
    }
}

/// A tube along a polyline with per-point radii, `sides` facets around, smooth-shaded, with the
/// cross-section carried along by parallel transport (no twisting). Points closer together
/// than 1 mm are merged.
pub(crate) fn add_tube(sink: &mut impl Sink, points: &[DVec3], radii: &[f64], sides: u32) {
    let mut pts: Vec<(DVec3, f64)> = Vec::with_capacity(points.len());
    for (p, r) in points.iter().zip(radii) {
        if !p.is_finite() || !r.is_finite() {
            continue;
        }
        if pts.last().is_none_or(|(q, _)| (*p - *q).length() > 1e-3) {
            pts.push((*p, *r));
        }
    }
    if pts.len() < 2 {
        return;
    }
    let tangent = |i: usize| -> DVec3 {
        let prev = pts[i.saturating_sub(1)].0;
        let next = pts[(i + 1).min(pts.len() - 1)].0;
        (next - prev).normalize_or_zero()
    };
    let mut t0 = tangent(0);
    let (mut u, _) = perpendicular_basis(t0);
    let mut prev_ring: Option<u32> = None;
    for (i, &(centre, radius)) in pts.iter().enumerate() {
        let t = tangent(i);
        if t.length() < 0.5 {
            continue;
        }
        // parallel transport of u from the previous tangent to this one
        let axis = t0.cross(t);
        if axis.length() > 1e-9 {
            let angle = t0.dot(t).clamp(-1.0, 1.0).acos();
            u = glam::DQuat::from_axis_angle(axis.normalize(), angle) * u;
        }
        u = (u - t * u.dot(t)).normalize_or_zero();
        if u.length() < 0.5 {
            u = perpendicular_basis(t).0;
        }
        let v = t.cross(u);
        t0 = t;
        let first = sink.vertex(centre + u * radius, u);
        for k in 1..=sides {
            let a = std::f64::consts::TAU * f64::from(k) / f64::from(sides);
            let n = u * a.cos() + v * a.sin();
            sink.vertex(centre + n * radius, n);
        }
        if let Some(p) = prev_ring {
            for k in 0..sides {
                let (a0, a1) = (p + k, p + k + 1);
                let (b0, b1) = (first + k, first + k + 1);
                sink.triangle(a0, b0, b1);
                sink.triangle(a0, b1, a1);
            }
        }
        prev_ring = Some(first);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitives_produce_valid_indices_and_unit_normals() {
        let mut m = FrameMesh::default();
        add_box(&mut m, DVec3::ZERO, DVec3::ONE);
        add_cylinder(&mut m, DVec3::ZERO, DVec3::Z, 0.5, 8, true);
        add_cone(&mut m, DVec3::ZERO, DVec3::X, 0.3, 8);
        add_octahedron(&mut m, DVec3::ONE, 0.2);
        add_tube(&mut m, &[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0), DVec3::new(2.0, 1.0, 0.0)], &[0.1; 4], 6);
        assert_eq!(m.indices.len() % 3, 0);
        let n = m.vertices.len() as u32;
        assert!(m.indices.iter().all(|&i| i < n));
        for v in &m.vertices {
            let l = glam::Vec3::from_array(v.normal).length();
            assert!((l - 1.0).abs() < 1e-4, "normal length {l}");
        }
    }
}
