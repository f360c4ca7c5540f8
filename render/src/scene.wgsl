// tugsim scene shaders.
//
// Render axes: x east, y up, z south, positions relative to the camera eye (metres).
// Depth is reversed: 1 at the near plane, 0 at infinity (or the orthographic far plane).
//
// Drawing order: meshes, sea, hidden arrows, sky.
// * vs_mesh / fs_mesh: lit triangles (hulls, towline, arrows, tracks, lights): ambient + sun,
//   emissive fraction in the colour alpha, distance fog.
// * vs_sea / fs_sea: the sea surface y = -eye_height + the swell's elevation (near the eye), a
//   polar mesh under the eye reaching past the fog. Drawn after the meshes with the depth test, so it covers hull parts below the
//   waterline and is not shaded where a hull stands in front. Water shading: ripple normals,
//   Fresnel reflection of the sky gradient, sun glint, distance fog.
// * fs_ghost: the arrows again, faintly, where they are hidden (inside hulls or under water).
// * vs_sky / fs_sky: one full-screen triangle at depth 0 where nothing else was drawn: sky
//   gradient with the sun's halo and disc.

struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: screen right; w: tan(half fov x) or orthographic half width (m)
    cam_right: vec4<f32>,
    // xyz: screen up; w: tan(half fov y) or orthographic half height (m)
    cam_up: vec4<f32>,
    // xyz: view direction; w: 1 for orthographic
    cam_fwd: vec4<f32>,
    // xyz: towards the sun; w: sun intensity
    sun_dir: vec4<f32>,
    // rgb: sun colour; w: pixel size (rad per pixel, or metres per pixel when orthographic)
    sun_colour: vec4<f32>,
    // rgb: ambient light; w: fog density (1/m)
    ambient: vec4<f32>,
    // rgb: sky at the zenith; w: eye height above the sea (m)
    sky_zenith: vec4<f32>,
    // rgb: sky at the horizon (fog colour); w: time (s)
    sky_horizon: vec4<f32>,
    // rgb: deep water; w: ripple slope
    sea: vec4<f32>,
    // xy: eye position (render x, z) modulo the ripple period (m); z: sea mesh radius (m);
    // w: the number of sea components in swell
    misc: vec4<f32>,
    // The sea's components: k_x, k_z (rad/m), amplitude (m), phase at the eye (rad)
    swell: array<vec4<f32>, 8>,
}

@group(0) @binding(0) var<uniform> g: Globals;

// 1 to encode sRGB in the shader (a target without an sRGB view); fixed per pipeline, so the
// unused branch compiles away.
override ENCODE_SRGB: f32 = 0.0;

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(max(c, vec3<f32>(0.0)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

fn finish(c: vec3<f32>, alpha: f32) -> vec4<f32> {
    let cc = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    if (ENCODE_SRGB > 0.5) {
        return vec4<f32>(linear_to_srgb(cc), alpha);
    }
    return vec4<f32>(cc, alpha);
}

fn fog(c: vec3<f32>, dist: f32) -> vec3<f32> {
    // 1 - exp(-x) with x = (d·density)², through a cheap rational approximation of exp(-x)
    let d = dist * g.ambient.w;
    let x = d * d;
    let f = 1.0 - 1.0 / (1.0 + x * (1.0 + x * (0.5 + x * (1.0 / 6.0))));
    return mix(c, g.sky_horizon.rgb, f);
}

// x^n by repeated squaring (llvmpipe's pow is expensive).
fn pow5(x: f32) -> f32 {
    let x2 = x * x;
    return x2 * x2 * x;
}

fn pow16(x: f32) -> f32 {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    return x8 * x8;
}

// Sky gradient from the horizon to the zenith.
fn sky_gradient(dir: vec3<f32>) -> vec3<f32> {
    return mix(g.sky_horizon.rgb, g.sky_zenith.rgb, sqrt(clamp(dir.y, 0.0, 1.0)));
}

// Sky with the sun's halo and disc.
fn sky(dir: vec3<f32>) -> vec3<f32> {
    let s = max(dot(dir, g.sun_dir.xyz), 0.0);
    let s16 = pow16(s);
    let disc = smoothstep(0.9994, 0.9997, s);
    return sky_gradient(dir) + g.sun_colour.rgb * (g.sun_dir.w * (0.3 * s16 + 0.9 * disc));
}

// ---------------------------------------------------------------- sky

struct SkyOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) ndc: vec2<f32>,
}

// One full-screen triangle at depth 0 (infinity), drawn last where nothing else was drawn.
@vertex
fn vs_sky(@builtin(vertex_index) vi: u32) -> SkyOut {
    let uv = vec2<f32>(f32((vi << 1u) & 2u), f32(vi & 2u));
    let ndc = uv * 2.0 - vec2<f32>(1.0);
    var out: SkyOut;
    out.pos = vec4<f32>(ndc, 0.0, 1.0);
    out.ndc = ndc;
    return out;
}

@fragment
fn fs_sky(in: SkyOut) -> @location(0) vec4<f32> {
    var dir = g.cam_fwd.xyz;
    if (g.cam_fwd.w < 0.5) {
        dir = normalize(g.cam_fwd.xyz + g.cam_right.xyz * (in.ndc.x * g.cam_right.w)
            + g.cam_up.xyz * (in.ndc.y * g.cam_up.w));
    }
    return finish(sky(dir), 1.0);
}

// ---------------------------------------------------------------- sea

// The sea is a polar mesh on the plane y = -eye_height, centred under the eye, of radius
// misc.z (beyond the fog's reach, so its rim meets the sky's horizon colour seamlessly).

struct SeaVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) rel: vec3<f32>,
}

// Elevation of the sea a cos(phase − k·rel) at rel (m, relative to the eye), the same waves the
// vessels move in; faded out between 700 m and 1.5 km, where the mesh is too coarse to carry it
// and a swell is a sub-pixel height anyway (its normals keep shading the water there).
fn swell_height(rel: vec2<f32>) -> f32 {
    var h = 0.0;
    let n = i32(g.misc.w);
    for (var i = 0; i < n; i = i + 1) {
        let w = g.swell[i];
        h += w.z * cos(w.w - dot(w.xy, rel));
    }
    let fade = clamp((1500.0 - length(rel)) * (1.0 / 800.0), 0.0, 1.0);
    return h * fade;
}

@vertex
fn vs_sea(@location(0) unit: vec2<f32>) -> SeaVaryings {
    let flat = vec2<f32>(unit.x * g.misc.z, unit.y * g.misc.z);
    var lift = 0.0;
    if (g.cam_fwd.w < 0.5) {
        lift = swell_height(flat);
    }
    let rel = vec3<f32>(flat.x, lift - g.sky_zenith.w, flat.y);
    var out: SeaVaryings;
    out.clip = g.view_proj * vec4<f32>(rel, 1.0);
    out.rel = rel;
    return out;
}

// One ripple component: wave vector k (rad/m), angular frequency omega = sqrt(g |k|) (rad/s),
// wavelength (m) and slope amplitude along the wave direction (a vector). The wave numbers are
// integers over a 2048 m period, so the pattern can follow an eye position taken modulo it.
// A component fades out once it is shorter than a few pixel footprints (no shimmer).
fn ripple(p: vec2<f32>, t: f32, inv_footprint: f32, k: vec2<f32>, omega: f32, lambda: f32, slope: vec2<f32>) -> vec2<f32> {
    let fade = clamp((lambda * inv_footprint - 3.0) * (1.0 / 6.0), 0.0, 1.0);
    return slope * (fade * cheap_cos(dot(k, p) - omega * t));
}

// Parabolic approximation of cos(x) (within 6 %), far cheaper than cos on a software rasteriser.
fn cheap_cos(x: f32) -> f32 {
    let u = fract(x * 0.15915494 + 0.25) - 0.5;
    return -8.0 * u * (1.0 - 2.0 * abs(u));
}

// Gradient of the ripple height field at p (m); written out (no arrays, no loop), which keeps
// it cheap on software rasterisers.
fn ripple_gradient(p: vec2<f32>, t: f32, inv_footprint: f32) -> vec2<f32> {
    var grad = ripple(p, t, inv_footprint, vec2<f32>(0.12579, 0.05216), 1.15578, 46.1, vec2<f32>(0.8314, 0.3447));
    grad += ripple(p, t, inv_footprint, vec2<f32>(-0.08897, 0.25464), 1.62669, 23.3, vec2<f32>(-0.2639, 0.7552));
    grad += ripple(p, t, inv_footprint, vec2<f32>(-0.16260, 0.36816), 1.98700, 15.6, vec2<f32>(-0.3232, 0.7318));
    grad += ripple(p, t, inv_footprint, vec2<f32>(0.49087, -0.21476), 2.29263, 11.7, vec2<f32>(0.4581, -0.2004));
    return grad * g.sea.w;
}

// Gradient of the sea's elevation a cos(phase − k·rel) at rel (m, relative to the eye): the
// same waves the vessels move in, fading with distance like the ripples.
fn swell_gradient(rel: vec2<f32>) -> vec2<f32> {
    var grad = vec2<f32>(0.0, 0.0);
    let n = i32(g.misc.w);
    for (var i = 0; i < n; i = i + 1) {
        let w = g.swell[i];
        let k = w.xy;
        // ∇(a cos(φ − k·r)) = a k sin(φ − k·r)
        grad += k * (w.z * cheap_cos(w.w - dot(k, rel) - 1.5707963));
    }
    return grad;
}

@fragment
fn fs_sea(in: SeaVaryings) -> @location(0) vec4<f32> {
    let ortho = g.cam_fwd.w > 0.5;
    let h = g.sky_zenith.w;
    var dir = g.cam_fwd.xyz;
    var dist = abs(h);
    var footprint = g.sun_colour.w;
    if (!ortho) {
        dist = length(in.rel);
        dir = in.rel / dist;
        footprint = dist * g.sun_colour.w / max(abs(dir.y), 0.08);
    }
    let p = in.rel.xz + g.misc.xy;
    let grad = (ripple_gradient(p, g.sky_horizon.w, 1.0 / footprint) + swell_gradient(in.rel.xz)) * (1.0 / (1.0 + dist * (1.0 / 800.0)));
    var n = normalize(vec3<f32>(-grad.x, 1.0, -grad.y));
    if (h < 0.0) {
        n = -n;
    }
    let ndv = clamp(-dot(n, dir), 0.0, 1.0);
    let fresnel = 0.02 + 0.98 * pow5(1.0 - ndv);
    var refl = reflect(dir, n);
    refl.y = abs(refl.y);
    let sun = g.sun_dir.xyz;
    let body = g.sea.rgb * (g.ambient.rgb * 1.6 + g.sun_colour.rgb * (g.sun_dir.w * 0.35 * max(sun.y, 0.0)));
    var c = mix(body, sky_gradient(refl) * 0.85, fresnel);
    let glint_fade = clamp(1.0 - footprint * 0.25, 0.0, 1.0);
    let rs = pow16(pow16(max(dot(refl, sun), 0.0)));
    c += g.sun_colour.rgb * (g.sun_dir.w * 2.5 * glint_fade * rs);
    if (!ortho) {
        c = fog(c, dist);
    }
    return finish(c, 1.0);
}

// ---------------------------------------------------------------- meshes

struct MeshIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) colour: vec4<f32>,
}

struct MeshOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) rel: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) colour: vec4<f32>,
}

@vertex
fn vs_mesh(v: MeshIn) -> MeshOut {
    var out: MeshOut;
    out.clip = g.view_proj * vec4<f32>(v.position, 1.0);
    out.rel = v.position;
    out.normal = v.normal;
    out.colour = v.colour;
    return out;
}

fn shade(in: MeshOut) -> vec3<f32> {
    var n = vec3<f32>(0.0, 1.0, 0.0);
    let nl = length(in.normal);
    if (nl > 1e-6) {
        n = in.normal / nl;
    }
    let diffuse = max(dot(n, g.sun_dir.xyz), 0.0) * g.sun_dir.w;
    let hemi = 0.75 + 0.25 * n.y;
    let lit = in.colour.rgb * (g.ambient.rgb * hemi + g.sun_colour.rgb * diffuse);
    var c = mix(lit, in.colour.rgb, clamp(in.colour.a, 0.0, 1.0));
    if (g.cam_fwd.w < 0.5) {
        c = fog(c, length(in.rel));
    }
    return c;
}

@fragment
fn fs_mesh(in: MeshOut) -> @location(0) vec4<f32> {
    return finish(shade(in), 1.0);
}

@fragment
fn fs_ghost(in: MeshOut) -> @location(0) vec4<f32> {
    return finish(shade(in), 0.35);
}
