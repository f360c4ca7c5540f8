//! Procedural vessel meshes built from principal dimensions, in the body frame
//! (x forward, y starboard, z down, origin at midship on the design waterline).
//!
//! The hull is a lofted surface: at each station `s` (0 = stern, 1 = stem) and each level (heights
//! below the waterline as fractions of the draught, above it as fractions of the local freeboard)
//! the half-breadth is `B/2 · plan(s, ζ) · section(z)`, with `ζ` the height above the keel as a
//! fraction of the depth. The stern and stem lines are raked by level, the deck line carries a
//! raised forecastle, and the waterline is always a level, so the antifouling red ends exactly
//! at the design waterline and the sea plane covers it.
//!
//! * Tanker: long parallel midbody, full fine-ended bow, transom stern, flat deck with catwalk and
//!   manifold, small forecastle with a foremast, accommodation block aft with bridge wings across
//!   the full beam, funnel on top.
//! * Tug: short and beamy, round bow with a raked stem, raised forecastle, bulwark, heavy black
//!   fender at the sheer, deckhouse and wheelhouse forward of midships with a band of windows and
//!   a mast, twin exhaust casings, a winch drum and a yellow towing staple on the foredeck.
//!
//! Superstructure sizes scale with the length relative to the reference ships (320 m, 32 m).

use glam::DVec3;

use crate::mesh::{Sink, add_box, add_cylinder};
use crate::scene::{HullKind, HullShape};

/// What a part of a vessel is; the renderer turns it into a colour for the palette of the frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    /// Hull above the waterline: the vessel's own colour.
    Topside,
    /// Hull below the waterline.
    Antifouling,
    /// Weather deck of a tanker.
    Deck,
    /// Working deck of a tug.
    WorkDeck,
    /// Inside of bulwarks, rails.
    Bulwark,
    /// Accommodation, deckhouse, wheelhouse.
    Superstructure,
    /// Window bands (lit at night).
    Windows,
    /// Exhaust casings: the vessel's own colour.
    Funnel,
    /// Funnel body of a merchant ship.
    FunnelBody,
    /// Company band on a funnel.
    FunnelBand,
    /// Funnel top band.
    FunnelTop,
    /// Rubber fender.
    Fender,
    /// Winch, catwalk, pipes, manifold.
    Machinery,
    /// Towing staple (high-visibility yellow).
    Staple,
    /// Masts.
    Mast,
}

impl Role {
    /// Parts above the deck that hide the view from inside a wheelhouse.
    pub fn is_superstructure(self) -> bool {
        matches!(
            self,
            Role::Superstructure | Role::Windows | Role::Funnel | Role::FunnelBody | Role::FunnelBand | Role::FunnelTop | Role::Mast
        )
    }
}

/// A navigation light (drawn at night).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LightKind {
    /// White masthead light.
    Masthead,
    /// Red port sidelight.
    Port,
    /// Green starboard sidelight.
    Starboard,
    /// White stern light.
    Stern,
}

/// A vessel mesh in the body frame.
#[derive(Debug, Default)]
pub(crate) struct BodyMesh {
    pub positions: Vec<DVec3>,
    pub normals: Vec<DVec3>,
    pub roles: Vec<Role>,
    pub indices: Vec<u32>,
    /// Navigation lights: body position (m) and kind.
    pub lights: Vec<(DVec3, LightKind)>,
    role: Option<Role>,
}

impl BodyMesh {
    fn set(&mut self, role: Role) -> &mut Self {
        self.role = Some(role);
        self
    }
}

impl Sink for BodyMesh {
    fn vertex(&mut self, p: DVec3, n: DVec3) -> u32 {
        let index = u32::try_from(self.positions.len()).unwrap_or(u32::MAX);
        self.positions.push(p);
        self.normals.push(n);
        self.roles.push(self.role.unwrap_or(Role::Topside));
        index
    }

    fn triangle(&mut self, a: u32, b: u32, c: u32) {
        self.indices.extend_from_slice(&[a, b, c]);
    }
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

fn smoothstep(e0: f64, e1: f64, x: f64) -> f64 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A level of the hull loft.
#[derive(Clone, Copy, Debug)]
enum Level {
    /// Below the waterline, at this fraction of the draught (0 = waterline, 1 = keel).
    Below(f64),
    /// Above the waterline at `frac` of the local freeboard plus `extra_m`, with the side pushed
    /// out by `outset_m` (a fender).
    Above { frac: f64, extra_m: f64, outset_m: f64 },
}

/// Hull form parameters of one vessel.
struct Form {
    kind: HullKind,
    l: f64,
    b: f64,
    t: f64,
    /// Main-deck freeboard, D - T (m).
    fb: f64,
    /// Forecastle height above the main deck (m) and the station range over which the deck rises.
    raise: f64,
    raise_s: (f64, f64),
}

impl Form {
    fn new(shape: &HullShape) -> Self {
        let l = shape.length_m;
        let (raise, raise_s) = match shape.kind {
            HullKind::Tanker => (0.1 * shape.depth_m, (0.905, 0.915)),
            HullKind::Tug => (0.22 * shape.depth_m, (0.30, 0.345)),
        };
        Self { kind: shape.kind, l, b: shape.beam_m, t: shape.draught_m, fb: shape.depth_m - shape.draught_m, raise, raise_s }
    }

    /// Deck height above the waterline at station `s` (m).
    fn freeboard(&self, s: f64) -> f64 {
        let sheer = match self.kind {
            HullKind::Tanker => 0.0,
            HullKind::Tug => 0.5 * self.l / 32.0 * smoothstep(0.7, 1.0, s),
        };
        self.fb + self.raise * smoothstep(self.raise_s.0, self.raise_s.1, s) + sheer
    }

    /// Height above the keel as a fraction of the depth, clamped to 0..=1.
    fn zeta(&self, z: f64) -> f64 {
        ((self.t - z) / (self.t + self.fb)).clamp(0.0, 1.0)
    }

    fn stern_x(&self, zeta: f64) -> f64 {
        match self.kind {
            HullKind::Tanker => -0.5 * self.l + 0.035 * self.l * (1.0 - zeta).powf(0.8),
            HullKind::Tug => -0.5 * self.l + 0.06 * self.l * (1.0 - zeta).powf(1.5),
        }
    }

    fn stem_x(&self, zeta: f64) -> f64 {
        match self.kind {
            HullKind::Tanker => 0.5 * self.l - 0.015 * self.l * (1.0 - zeta),
            HullKind::Tug => 0.5 * self.l - 0.15 * self.l * (1.0 - zeta).powf(1.3),
        }
    }

    fn x(&self, s: f64, z: f64) -> f64 {
        let zeta = self.zeta(z);
        lerp(self.stern_x(zeta), self.stem_x(zeta), s)
    }

    /// Station `s` of the deck line at body x (inverse of [`Form::x`] at the deck).
    fn s_at_deck(&self, x: f64) -> f64 {
        let (xa, xf) = (self.stern_x(1.0), self.stem_x(1.0));
        ((x - xa) / (xf - xa)).clamp(0.0, 1.0)
    }

    /// Deck z (body, negative above water) at body x.
    fn deck_z(&self, x: f64) -> f64 {
        -self.freeboard(self.s_at_deck(x))
    }

    /// Plan-shape factor in 0..=1 along the length.
    fn plan(&self, s: f64, zeta: f64) -> f64 {
        let (aft_len, transom, fore_start, n_deck, n_keel, m_deck, m_keel) = match self.kind {
            HullKind::Tanker => {
                (lerp(0.22, 0.10, zeta), lerp(0.12, 0.80, smoothstep(0.35, 0.95, zeta)), lerp(0.84, 0.80, zeta), 2.2, 1.6, 0.9, 1.1)
            }
            HullKind::Tug => {
                (lerp(0.30, 0.12, zeta), lerp(0.45, 0.90, smoothstep(0.2, 0.9, zeta)), lerp(0.45, 0.50, zeta), 2.0, 1.4, 0.55, 0.9)
            }
        };
        if s < aft_len {
            let u = s / aft_len;
            transom + (1.0 - transom) * (1.0 - (1.0 - u).powf(2.5))
        } else if s > fore_start {
            let t = ((s - fore_start) / (1.0 - fore_start)).clamp(0.0, 1.0);
            let n = lerp(n_keel, n_deck, zeta);
            let m = lerp(m_keel, m_deck, zeta);
            (1.0 - t.powf(n)).max(0.0).powf(m)
        } else {
            1.0
        }
    }

    /// Section factor (bilge, flare) at body z.
    fn section(&self, z: f64) -> f64 {
        match self.kind {
            HullKind::Tanker => {
                let r = (0.07 * self.b).min(0.25 * self.t);
                let hk = self.t - z;
                if hk < r {
                    let d = r - hk.max(0.0);
                    (0.5 * self.b - r + (r * r - d * d).max(0.0).sqrt()) / (0.5 * self.b)
                } else {
                    1.0
                }
            }
            HullKind::Tug => {
                if z > 0.0 {
                    0.96 - 0.55 * (z / self.t).min(1.0).powf(2.2)
                } else {
                    0.96 + 0.04 * (-z / self.fb).min(1.0)
                }
            }
        }
    }

    fn half_breadth(&self, s: f64, z: f64) -> f64 {
        0.5 * self.b * self.plan(s, self.zeta(z)) * self.section(z)
    }

    fn level_z(&self, level: Level, s: f64) -> f64 {
        match level {
            Level::Below(f) => f * self.t,
            Level::Above { frac, extra_m, .. } => -(frac * self.freeboard(s) + extra_m),
        }
    }

    /// Starboard point of the loft at station `s` on `level`.
    fn point(&self, level: Level, s: f64) -> DVec3 {
        let z = self.level_z(level, s);
        let outset = match level {
            Level::Above { outset_m, .. } => outset_m,
            Level::Below(_) => 0.0,
        };
        // a fender's outset fades out where the hull itself closes at the stem
        let hb = self.half_breadth(s, z);
        let outset = outset * (hb / (0.05 * self.b)).min(1.0);
        DVec3::new(self.x(s, z), hb + outset, z)
    }
}

/// The levels of the loft and the role of each band between consecutive levels.
fn levels(form: &Form, shape: &HullShape) -> (Vec<Level>, Vec<Role>, usize, f64) {
    let above = |frac, extra_m, outset_m| Level::Above { frac, extra_m, outset_m };
    match shape.kind {
        HullKind::Tanker => {
            let r = (0.07 * form.b).min(0.25 * form.t);
            let below = |hk: f64| Level::Below((form.t - hk) / form.t);
            let lv = vec![
                below(0.0),
                below(0.3 * r),
                below(0.7 * r),
                below(r),
                Level::Below(0.5),
                Level::Below(0.0),
                above(0.35, 0.0, 0.0),
                above(0.7, 0.0, 0.0),
                above(1.0, 0.0, 0.0),
            ];
            let roles = [vec![Role::Antifouling; 5], vec![Role::Topside; 3]].concat();
            let deck = lv.len() - 1;
            (lv, roles, deck, 0.0)
        }
        HullKind::Tug => {
            let k = form.l / 32.0;
            let fender = 0.35 * k;
            let bulwark = 0.75 * k;
            let lv = vec![
                Level::Below(1.0),
                Level::Below(0.75),
                Level::Below(0.45),
                Level::Below(0.0),
                above(0.3, 0.0, 0.0),
                above(0.5, 0.0, 0.0),
                above(0.58, 0.0, fender),
                above(0.92, 0.0, fender),
                above(1.0, 0.0, 0.0),
                above(1.0, bulwark, 0.0),
            ];
            let roles = vec![
                Role::Antifouling,
                Role::Antifouling,
                Role::Antifouling,
                Role::Topside,
                Role::Topside,
                Role::Fender,
                Role::Fender,
                Role::Fender,
                Role::Topside,
            ];
            (lv, roles, 8, 0.3 * k)
        }
    }
}

/// Station positions: cosine spacing (dense at the ends) merged with the form's breakpoints.
fn stations(form: &Form, count: usize) -> Vec<f64> {
    let mut s: Vec<f64> = (0..=count).map(|i| 0.5 - 0.5 * (std::f64::consts::PI * i as f64 / count as f64).cos()).collect();
    s.extend_from_slice(&[form.raise_s.0, form.raise_s.1]);
    s.sort_by(f64::total_cmp);
    s.dedup_by(|a, b| (*a - *b).abs() < 1e-3);
    s
}

/// Builds the body-frame mesh of a vessel. An invalid shape (see [`HullShape::is_valid`]) gives
/// an empty mesh.
pub(crate) fn build_vessel(shape: &HullShape) -> BodyMesh {
    let mut mesh = BodyMesh::default();
    if !shape.is_valid() {
        return mesh;
    }
    let form = Form::new(shape);
    add_hull(&mut mesh, &form, shape);
    match shape.kind {
        HullKind::Tanker => add_tanker_top(&mut mesh, &form),
        HullKind::Tug => add_tug_top(&mut mesh, &form),
    }
    mesh
}

fn add_hull(mesh: &mut BodyMesh, form: &Form, shape: &HullShape) {
    let (lv, roles, deck_level, bulwark_thickness) = levels(form, shape);
    let st = stations(
        form,
        match shape.kind {
            HullKind::Tanker => 36,
            HullKind::Tug => 30,
        },
    );
    let (ns, nl) = (st.len(), lv.len());
    let grid: Vec<DVec3> = (0..ns).flat_map(|i| lv.iter().map(move |l| (i, *l))).map(|(i, l)| form.point(l, st[i])).collect();
    let at = |i: usize, j: usize| grid[i * nl + j];
    let normal_at = |i: usize, j: usize| {
        let di = at((i + 1).min(ns - 1), j) - at(i.saturating_sub(1), j);
        let dj = at(i, (j + 1).min(nl - 1)) - at(i, j.saturating_sub(1));
        di.cross(dj).try_normalize().unwrap_or(DVec3::Y)
    };
    let mirror = DVec3::new(1.0, -1.0, 1.0);

    // sides, band by band so the colour changes sharply at each band edge
    for (j, role) in roles.iter().enumerate() {
        for side in [DVec3::ONE, mirror] {
            mesh.set(*role);
            let base = u32::try_from(mesh.positions.len()).unwrap_or(u32::MAX);
            for i in 0..ns {
                for jj in [j, j + 1] {
                    mesh.vertex(at(i, jj) * side, normal_at(i, jj) * side);
                }
            }
            for i in 0..(ns as u32 - 1) {
                let (a, b, c, d) = (base + 2 * i, base + 2 * i + 1, base + 2 * i + 2, base + 2 * i + 3);
                mesh.triangle(a, c, d);
                mesh.triangle(a, d, b);
            }
        }
    }

    // transom (s = 0) and stem (s = 1) closures
    for (i, aft) in [(0usize, true), (ns - 1, false)] {
        for (j, role) in roles.iter().enumerate() {
            let (p0, p1) = (at(i, j), at(i, j + 1));
            let up = p1 - p0;
            let n = if aft { DVec3::Y.cross(up) } else { up.cross(DVec3::Y) };
            let n = n.try_normalize().unwrap_or(if aft { DVec3::NEG_X } else { DVec3::X });
            mesh.set(*role).quad(p0, p1, p1 * mirror, p0 * mirror, n);
        }
    }

    // bottom
    mesh.set(Role::Antifouling);
    for i in 0..ns - 1 {
        let (a, b) = (at(i, 0), at(i + 1, 0));
        mesh.quad(a, b, b * mirror, a * mirror, DVec3::Z);
    }

    // deck, inside the bulwark where there is one
    let top = nl - 1;
    let inner = |i: usize| {
        let p = at(i, deck_level);
        let t = at(i, top);
        DVec3::new(t.x, (t.y - bulwark_thickness).max(0.0), p.z)
    };
    mesh.set(match shape.kind {
        HullKind::Tanker => Role::Deck,
        HullKind::Tug => Role::WorkDeck,
    });
    let base = u32::try_from(mesh.positions.len()).unwrap_or(u32::MAX);
    for i in 0..ns {
        let (a, b) = (inner(i.saturating_sub(1)), inner((i + 1).min(ns - 1)));
        let slope = if (b.x - a.x).abs() > 1e-9 { (b.z - a.z) / (b.x - a.x) } else { 0.0 };
        let n = DVec3::new(slope, 0.0, -1.0).normalize();
        let p = inner(i);
        mesh.vertex(p, n);
        mesh.vertex(p * mirror, n);
    }
    for i in 0..(ns as u32 - 1) {
        let (a, b, c, d) = (base + 2 * i, base + 2 * i + 1, base + 2 * i + 2, base + 2 * i + 3);
        mesh.triangle(a, c, d);
        mesh.triangle(a, d, b);
    }

    if top != deck_level {
        // bulwark: top capping in the hull colour (the outline seen from above), inner face
        for side in [DVec3::ONE, mirror] {
            for i in 0..ns - 1 {
                let (t0, t1) = (at(i, top), at(i + 1, top));
                let (i0, i1) = (inner(i), inner(i + 1));
                let (c0, c1) = (DVec3::new(t0.x, i0.y, t0.z), DVec3::new(t1.x, i1.y, t1.z));
                mesh.set(Role::Topside).quad(t0 * side, t1 * side, c1 * side, c0 * side, DVec3::NEG_Z);
                mesh.set(Role::Bulwark).quad(c0 * side, c1 * side, i1 * side, i0 * side, DVec3::NEG_Y * side);
            }
        }
    }
}

/// Adds a box from `x0..x1`, `-half_y..half_y`, between heights `h0` and `h1` above `base_z`.
fn add_block(mesh: &mut BodyMesh, role: Role, x: (f64, f64), half_y: f64, base_z: f64, h: (f64, f64)) {
    mesh.set(role);
    add_box(mesh, DVec3::new(x.0, -half_y, base_z - h.1), DVec3::new(x.1, half_y, base_z - h.0));
}

fn add_tanker_top(mesh: &mut BodyMesh, form: &Form) {
    let (l, b) = (form.l, form.b);
    let k = l / 320.0;
    let deck = -form.fb;
    // accommodation block aft: five tiers, window bands on each
    let (x0, x1) = (-0.5 * l + 0.045 * l, -0.5 * l + 0.11 * l);
    let (tier, tiers) = (3.2 * k, 5.0);
    let block_h = tier * tiers;
    add_block(mesh, Role::Superstructure, (x0, x1), 0.36 * b, deck, (0.0, block_h));
    for t in 0..5 {
        let z0 = f64::from(t) * tier + 1.2 * k;
        add_block(mesh, Role::Windows, (x0 - 0.08 * k, x1 + 0.08 * k), 0.36 * b + 0.08 * k, deck, (z0, z0 + 1.1 * k));
    }
    // bridge deck across the full beam (bridge wings) with its window band
    let bridge = (x1 - 8.0 * k, x1 + 0.5 * k);
    add_block(mesh, Role::Superstructure, bridge, 0.5 * b, deck, (block_h, block_h + 3.4 * k));
    add_block(
        mesh,
        Role::Windows,
        (bridge.0 + 0.3 * k, bridge.1 + 0.1 * k),
        0.5 * b + 0.1 * k,
        deck,
        (block_h + 1.2 * k, block_h + 2.6 * k),
    );
    // wheelhouse top and mast
    let top = block_h + 3.4 * k;
    let mast_x = x1 - 4.0 * k;
    mesh.set(Role::Mast);
    add_cylinder(mesh, DVec3::new(mast_x, 0.0, deck - top), DVec3::new(mast_x, 0.0, deck - top - 9.0 * k), 0.4 * k, 6, true);
    add_block(mesh, Role::Mast, (mast_x - 0.4 * k, mast_x + 0.4 * k), 4.0 * k, deck, (top + 5.5 * k, top + 6.1 * k));
    // funnel on the after part of the block, with a black top band
    let fx = (x0 + 1.0 * k, x0 + 9.0 * k);
    add_block(mesh, Role::FunnelBody, fx, 4.5 * k, deck, (block_h, block_h + 7.5 * k));
    add_block(mesh, Role::FunnelBand, (fx.0 - 0.05 * k, fx.1 + 0.05 * k), 4.55 * k, deck, (block_h + 7.5 * k, block_h + 9.5 * k));
    add_block(mesh, Role::FunnelBody, fx, 4.5 * k, deck, (block_h + 9.5 * k, block_h + 11.0 * k));
    add_block(mesh, Role::FunnelTop, (fx.0 - 0.1 * k, fx.1 + 0.1 * k), 4.6 * k, deck, (block_h + 11.0 * k, block_h + 12.5 * k));
    // engine casing and poop deck aft of the block
    add_block(mesh, Role::Superstructure, (-0.5 * l + 0.012 * l, x0), 0.3 * b, deck, (0.0, 3.0 * k));
    // catwalk and pipe rack along the centreline, manifold at midships
    let fwd = 0.5 * l - 0.1 * l;
    add_block(mesh, Role::Machinery, (x1 + 4.0 * k, fwd), 1.2 * k, deck, (0.0, 2.4 * k));
    for y in [-4.0 * k, 4.0 * k] {
        mesh.set(Role::Machinery);
        add_cylinder(mesh, DVec3::new(x1 + 4.0 * k, y, deck - 0.8 * k), DVec3::new(fwd, y, deck - 0.8 * k), 0.6 * k, 6, false);
    }
    add_block(mesh, Role::Machinery, (-3.0 * k, 3.0 * k), 0.42 * b, deck, (0.0, 2.6 * k));
    for x in [-12.0 * k, 12.0 * k] {
        add_block(mesh, Role::Machinery, (x - 0.8 * k, x + 0.8 * k), 0.8 * k, deck, (0.0, 9.0 * k));
    }
    // foremast on the forecastle
    let fm_x = 0.5 * l - 0.035 * l;
    let fc = form.deck_z(fm_x);
    mesh.set(Role::Mast);
    add_cylinder(mesh, DVec3::new(fm_x, 0.0, fc), DVec3::new(fm_x, 0.0, fc - 12.0 * k), 0.5 * k, 6, true);
    // windlasses
    mesh.set(Role::Machinery);
    for y in [-6.0 * k, 6.0 * k] {
        add_box(mesh, DVec3::new(fm_x - 8.0 * k, y - 1.5 * k, fc - 1.6 * k), DVec3::new(fm_x - 5.0 * k, y + 1.5 * k, fc));
    }
    mesh.lights.extend_from_slice(&[
        (DVec3::new(fm_x, 0.0, fc - 12.5 * k), LightKind::Masthead),
        (DVec3::new(mast_x, 0.0, deck - top - 9.5 * k), LightKind::Masthead),
        (DVec3::new(bridge.1, -0.5 * b - 0.3 * k, deck - block_h - 1.5 * k), LightKind::Port),
        (DVec3::new(bridge.1, 0.5 * b + 0.3 * k, deck - block_h - 1.5 * k), LightKind::Starboard),
        (DVec3::new(-0.5 * l - 0.3 * k, 0.0, deck - 2.0 * k), LightKind::Stern),
    ]);
}

fn add_tug_top(mesh: &mut BodyMesh, form: &Form) {
    let (l, b) = (form.l, form.b);
    let k = l / 32.0;
    let fc = -(form.fb + form.raise);
    // deckhouse on the forecastle deck, wheelhouse on top, forward of midships
    let dh = (-3.5 * k, 5.0 * k);
    let dh_h = 2.6 * k;
    add_block(mesh, Role::Superstructure, dh, 0.30 * b, fc, (0.0, dh_h));
    let wh = (-0.5 * k, 4.6 * k);
    let wh_half = 0.38 * b;
    let wh_h = 2.7 * k;
    add_block(mesh, Role::Superstructure, wh, wh_half, fc, (dh_h, dh_h + wh_h));
    add_block(mesh, Role::Windows, (wh.0 - 0.05 * k, wh.1 + 0.05 * k), wh_half + 0.05 * k, fc, (dh_h + 0.8 * k, dh_h + 2.3 * k));
    let roof = dh_h + wh_h;
    add_block(mesh, Role::Superstructure, (wh.0 - 0.2 * k, wh.1 + 0.45 * k), wh_half + 0.15 * k, fc, (roof, roof + 0.18 * k));
    // mast with crossbar on the wheelhouse roof
    let mast_x = 0.8 * k;
    let mast_top = roof + 3.8 * k;
    mesh.set(Role::Mast);
    add_cylinder(mesh, DVec3::new(mast_x, 0.0, fc - roof), DVec3::new(mast_x, 0.0, fc - mast_top), 0.12 * k, 6, true);
    add_block(mesh, Role::Mast, (mast_x - 0.1 * k, mast_x + 0.1 * k), 1.4 * k, fc, (mast_top - 1.6 * k, mast_top - 1.45 * k));
    // twin exhaust casings aft of the wheelhouse
    for y in [-0.22 * b, 0.22 * b] {
        mesh.set(Role::Funnel);
        add_box(mesh, DVec3::new(-3.3 * k, y - 0.55 * k, fc - dh_h - 1.9 * k), DVec3::new(-1.5 * k, y + 0.55 * k, fc - dh_h));
        mesh.set(Role::FunnelTop);
        add_box(mesh, DVec3::new(-3.35 * k, y - 0.6 * k, fc - dh_h - 2.3 * k), DVec3::new(-1.45 * k, y + 0.6 * k, fc - dh_h - 1.9 * k));
    }
    // bitts on the aft deck
    mesh.set(Role::Machinery);
    for y in [-3.2 * k, 3.2 * k] {
        let x = -11.5 * k;
        let z = form.deck_z(x);
        for dx in [-0.35 * k, 0.35 * k] {
            add_cylinder(mesh, DVec3::new(x + dx, y, z), DVec3::new(x + dx, y, z - 0.7 * k), 0.2 * k, 8, true);
        }
    }
    // bow winch: drum athwartships between two side frames
    let wx = 8.3 * k;
    let wz = form.deck_z(wx);
    mesh.set(Role::Machinery);
    add_cylinder(mesh, DVec3::new(wx, -1.4 * k, wz - 0.85 * k), DVec3::new(wx, 1.4 * k, wz - 0.85 * k), 0.65 * k, 10, true);
    for y in [-1.6 * k, 1.6 * k] {
        mesh.set(Role::Machinery);
        add_box(mesh, DVec3::new(wx - 0.8 * k, y - 0.2 * k, wz - 1.7 * k), DVec3::new(wx + 0.8 * k, y + 0.2 * k, wz));
    }
    // towing staple near the stem: two posts and a top bar
    let sx = 13.8 * k;
    let sz = form.deck_z(sx);
    let (post, half_w, height) = (0.2 * k, 0.9 * k, 0.95 * k);
    mesh.set(Role::Staple);
    for y in [-half_w, half_w] {
        add_cylinder(mesh, DVec3::new(sx, y, sz), DVec3::new(sx, y, sz - height), post, 8, true);
    }
    add_cylinder(mesh, DVec3::new(sx, -half_w - post, sz - height), DVec3::new(sx, half_w + post, sz - height), post, 8, true);
    // deck base plate of the staple, so it reads from above
    mesh.set(Role::Staple);
    add_box(mesh, DVec3::new(sx - 0.6 * k, -half_w - 0.4 * k, sz - 0.12 * k), DVec3::new(sx + 0.6 * k, half_w + 0.4 * k, sz + 0.05 * k));
    mesh.lights.extend_from_slice(&[
        (DVec3::new(mast_x, 0.0, fc - mast_top - 0.2 * k), LightKind::Masthead),
        (DVec3::new(mast_x, 0.0, fc - mast_top + 1.3 * k), LightKind::Masthead),
        (DVec3::new(wh.1, -wh_half - 0.2 * k, fc - dh_h - 0.6 * k), LightKind::Port),
        (DVec3::new(wh.1, wh_half + 0.2 * k, fc - dh_h - 0.6 * k), LightKind::Starboard),
        (DVec3::new(-0.5 * l + 0.2 * k, 0.0, -form.fb - 1.2 * k), LightKind::Stern),
    ]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn waterline_is_a_level_and_draught_is_right() {
        for shape in [HullShape::kvlcc2(), HullShape::escort_tug()] {
            let mesh = build_vessel(&shape);
            assert!(!mesh.indices.is_empty());
            let max_z = mesh.positions.iter().map(|p| p.z).fold(f64::MIN, f64::max);
            assert!((max_z - shape.draught_m).abs() < 1e-9, "keel at {max_z}");
            // antifouling lies below the waterline, topsides above it
            for (p, r) in mesh.positions.iter().zip(&mesh.roles) {
                match r {
                    Role::Antifouling => assert!(p.z >= -1e-9, "antifouling above water at {p}"),
                    Role::Topside => assert!(p.z <= 1e-9, "topside below water at {p}"),
                    _ => {}
                }
            }
            let max_x = mesh.positions.iter().map(|p| p.x).fold(f64::MIN, f64::max);
            let min_x = mesh.positions.iter().map(|p| p.x).fold(f64::MAX, f64::min);
            assert!(max_x <= 0.5 * shape.length_m + 1e-6 && max_x > 0.49 * shape.length_m);
            assert!(min_x >= -0.5 * shape.length_m - 0.02 * shape.length_m);
            let max_y = mesh.positions.iter().map(|p| p.y.abs()).fold(0.0, f64::max);
            assert!(max_y < 0.5 * shape.beam_m + 0.06 * shape.beam_m, "beam {max_y}");
            assert!(mesh.positions.len() < 6000, "{} vertices", mesh.positions.len());
        }
    }

    #[test]
    fn invalid_shape_gives_empty_mesh() {
        let mut s = HullShape::escort_tug();
        s.draught_m = f64::NAN;
        assert!(build_vessel(&s).indices.is_empty());
    }
}
