// Copies the scene's colour target (sRGB-encoded bytes in a plain Rgba8Unorm view) into a UI
// render pass, over the viewport the pass has set: one triangle covering the viewport, no
// blending, one sample per pixel (nearest when the sizes match, bilinear when the scene is drawn
// at a lower render scale and enlarged).

@group(0) @binding(0) var scene: texture_2d<f32>;
@group(0) @binding(1) var scene_sampler: sampler;

struct BlitOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) uv: vec2<f32>,
}

@vertex
fn vs_blit(@builtin(vertex_index) vi: u32) -> BlitOut {
    let uv = vec2<f32>(f32((vi << 1u) & 2u), f32(vi & 2u));
    var out: BlitOut;
    out.pos = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}

// Target without sRGB encoding: the stored bytes go out as they are.
@fragment
fn fs_blit(in: BlitOut) -> @location(0) vec4<f32> {
    return vec4<f32>(textureSampleLevel(scene, scene_sampler, in.uv, 0.0).rgb, 1.0);
}

// sRGB target: decode, so that the target's encoding writes the same bytes back.
@fragment
fn fs_blit_to_srgb(in: BlitOut) -> @location(0) vec4<f32> {
    let c = textureSampleLevel(scene, scene_sampler, in.uv, 0.0).rgb;
    let lower = c / 12.92;
    let higher = pow((c + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return vec4<f32>(select(higher, lower, c <= vec3<f32>(0.04045)), 1.0);
}

// A layer with transparent parts (premultiplied alpha), composited by the pipeline's blending.
@fragment
fn fs_over(in: BlitOut) -> @location(0) vec4<f32> {
    return textureSampleLevel(scene, scene_sampler, in.uv, 0.0);
}

// The same for an sRGB target: the colour decoded (un-premultiplied first, so that the decoded
// value is that of the colour, then premultiplied again).
@fragment
fn fs_over_to_srgb(in: BlitOut) -> @location(0) vec4<f32> {
    let c = textureSampleLevel(scene, scene_sampler, in.uv, 0.0);
    if (c.a <= 0.0) {
        return vec4<f32>(0.0);
    }
    let g = c.rgb / c.a;
    let lower = g / 12.92;
    let higher = pow((g + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4));
    return vec4<f32>(select(higher, lower, g <= vec3<f32>(0.04045)) * c.a, c.a);
}

// Transparent, for clearing parts of an attachment (no bindings read).
@fragment
fn fs_transparent() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0);
}
