// tugsim scene shaders.
//
// Render axes: x east, y up, z south, positions relative to the camera eye (metres).
// Depth is reversed: 1 at the near plane, 0 at infinity (or the orthographic far plane).
//
// * vs_sea / fs_sea: one full-screen triangle. Each pixel's view ray is intersected with the sea
//   plane y = -eye_height; hits are shaded as water (ripple normals, Fresnel reflection of the
//   sky, sun glint, distance fog) and write their true depth, so hull parts below the waterline
//   are hidden by the sea. Misses are sky (gradient and sun halo) at depth 0.
// * vs_mesh / fs_mesh: lit triangles (hulls, towline, arrows, tracks, lights): ambient + sun,
//   emissive fraction in the colour alpha, distance fog.
// * fs_ghost: the same triangles drawn faintly where they are hidden (arrows through hulls).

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
    // xy: eye position (render x, z) modulo the ripple period (m); z: 1 to encode sRGB in the
    // shader (target without an sRGB view); w: unused
    misc: vec4<f32>,
}

@group(0) @binding(0) var<uniform> g: Globals;

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(max(c, vec3<f32>(0.0)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

fn finish(c: vec3<f32>, alpha: f32) -> vec4<f32> {
    let cc = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    if (g.misc.z > 0.5) {
        return vec4<f32>(linear_to_srgb(cc), alpha);
    }
    return vec4<f32>(cc, alpha);
}

fn fog(c: vec3<f32>, dist: f32) -> vec3<f32> {
    let d = dist * g.ambient.w;
    let f = 1.0 - exp(-d * d);
    return mix(c, g.sky_horizon.rgb, f);
}

fn sky(dir: vec3<f32>) -> vec3<f32> {
    let up = clamp(dir.y, 0.0, 1.0);
    var c = mix(g.sky_horizon.rgb, g.sky_zenith.rgb, pow(up, 0.55));
    let s = max(dot(dir, g.sun_dir.xyz), 0.0);
    c += g.sun_colour.rgb * g.sun_dir.w * (0.35 * pow(s, 12.0) + 0.9 * pow(s, 600.0));
    return c;
}

// ---------------------------------------------------------------- sea and sky

struct FullscreenOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) ndc: vec2<f32>,
}

@vertex
fn vs_sea(@builtin(vertex_index) vi: u32) -> FullscreenOut {
    let uv = vec2<f32>(f32((vi << 1u) & 2u), f32(vi & 2u));
    let ndc = uv * 2.0 - vec2<f32>(1.0);
    var out: FullscreenOut;
    out.pos = vec4<f32>(ndc, 0.0, 1.0);
    out.ndc = ndc;
    return out;
}

struct SeaOut {
    @location(0) colour: vec4<f32>,
    @builtin(frag_depth) depth: f32,
}

// Ripple components: integer wave numbers over a 2048 m period (so the pattern can follow an eye
// position taken modulo the period) and relative slope.
const RIPPLE_PERIOD: f32 = 2048.0;
const N_WAVES: u32 = 6u;

fn wave(i: u32) -> vec3<f32> {
    switch i {
        case 0u: { return vec3<f32>(41.0, 17.0, 0.9); }
        case 1u: { return vec3<f32>(-29.0, 83.0, 0.8); }
        case 2u: { return vec3<f32>(97.0, 31.0, 0.7); }
        case 3u: { return vec3<f32>(-53.0, 120.0, 0.6); }
        case 4u: { return vec3<f32>(160.0, -70.0, 0.5); }
        default: { return vec3<f32>(250.0, 180.0, 0.4); }
    }
}

// Gradient of the ripple height field at p (m), each wave faded out once it is shorter than a
// few pixel footprints (no shimmer).
fn ripple_gradient(p: vec2<f32>, t: f32, footprint: f32) -> vec2<f32> {
    var grad = vec2<f32>(0.0);
    for (var i = 0u; i < N_WAVES; i = i + 1u) {
        let w = wave(i);
        let k = w.xy * (6.2831853 / RIPPLE_PERIOD);
        let kl = length(k);
        let lambda = 6.2831853 / kl;
        let fade = clamp((lambda / footprint - 3.0) / 6.0, 0.0, 1.0);
        if (fade > 0.0) {
            let omega = sqrt(9.81 * kl);
            let phase = dot(k, p) - omega * t;
            grad += (k / kl) * (w.z * fade * cos(phase));
        }
    }
    return grad * g.sea.w;
}

@fragment
fn fs_sea(in: FullscreenOut) -> SeaOut {
    var origin = vec3<f32>(0.0);
    var dir: vec3<f32>;
    let ortho = g.cam_fwd.w > 0.5;
    if (ortho) {
        origin = g.cam_right.xyz * (in.ndc.x * g.cam_right.w) + g.cam_up.xyz * (in.ndc.y * g.cam_up.w);
        dir = g.cam_fwd.xyz;
    } else {
        dir = normalize(g.cam_fwd.xyz + g.cam_right.xyz * (in.ndc.x * g.cam_right.w)
            + g.cam_up.xyz * (in.ndc.y * g.cam_up.w));
    }
    let h = g.sky_zenith.w;
    var t = -1.0;
    if (abs(dir.y) > 1e-7) {
        t = (-h - origin.y) / dir.y;
    }
    var out: SeaOut;
    if (t <= 0.0) {
        out.colour = finish(sky(dir), 1.0);
        out.depth = 0.0;
        return out;
    }
    let hit = origin + dir * t;
    let clip = g.view_proj * vec4<f32>(hit, 1.0);
    out.depth = clamp(clip.z / clip.w, 0.0, 1.0);

    let dist = length(hit - origin);
    var footprint = g.sun_colour.w;
    if (!ortho) {
        footprint = dist * g.sun_colour.w / max(abs(dir.y), 0.08);
    }
    let p = hit.xz + g.misc.xy;
    let grad = ripple_gradient(p, g.sky_horizon.w, footprint);
    var n = normalize(vec3<f32>(-grad.x, 1.0, -grad.y));
    if (h < 0.0) {
        n = -n;
    }
    let v = -dir;
    let ndv = clamp(dot(n, v), 0.0, 1.0);
    let fresnel = 0.02 + 0.98 * pow(1.0 - ndv, 5.0);
    var refl = reflect(dir, n);
    refl.y = abs(refl.y);
    let sun = g.sun_dir.xyz;
    let body = g.sea.rgb * (g.ambient.rgb * 1.6 + g.sun_colour.rgb * (g.sun_dir.w * 0.35 * max(sun.y, 0.0)));
    var c = mix(body, sky(refl) * 0.85, fresnel);
    let glint_fade = clamp(1.0 - footprint / 4.0, 0.0, 1.0);
    c += g.sun_colour.rgb * (g.sun_dir.w * 2.5 * glint_fade * pow(max(dot(refl, sun), 0.0), 350.0));
    if (!ortho) {
        c = fog(c, dist);
    }
    out.colour = finish(c, 1.0);
    return out;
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
