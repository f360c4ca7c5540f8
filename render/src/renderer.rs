//! [`SceneRenderer`]: the pipelines, buffers and its own colour + depth targets, on any
//! `wgpu::Device` (the application's egui device, or a headless one).
//!
//! The colour target is `Rgba8Unorm` with an `Rgba8UnormSrgb` view format: the scene is drawn
//! through the sRGB view (lighting in linear light) and the plain view is what a UI registers as a
//! native texture. Backends that cannot reinterpret texture formats (GL) get a plain `Rgba8Unorm`
//! target and the shaders encode sRGB themselves; the bytes come out the same. Depth is
//! `Depth32Float`, reversed (cleared to 0, nearer is greater). MSAA is off.
//!
//! Drawing order in the single pass: opaque meshes; the sea (depth-tested, so it is shaded only
//! where no hull stands in front, and covers hull parts below the waterline); arrows again,
//! faintly, where hidden; the sky last, only where nothing was drawn.

use std::borrow::Cow;

use bytemuck::{Pod, Zeroable};

use crate::camera::CameraRig;
use crate::frames::render_from_ned;
use crate::geometry::{HullCache, Ranges, build_frame};
use crate::mesh::{FrameMesh, Vertex};
use crate::palette::Palette;
use crate::scene::SceneFrame;

/// Format of the colour texture (and of [`SceneRenderer::color_view`]).
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Format of the depth texture.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Period (m) of the ripple pattern; the eye position is passed to the shader modulo it.
const RIPPLE_PERIOD_M: f64 = 2048.0;

/// Radius of the sea mesh (m): well past the distance where the fog is complete; its rings are
/// laid out for this radius.
const SEA_RADIUS_M: f64 = 50_000.0;

/// Ring radii of the polar sea mesh [m at the default radius]: every 20 m out to 400 m, where
/// the vertex shader lifts the water to the swell's elevation (five points to a 100 m wave),
/// then 12 % farther each ring to 1.5 km, then widening to the rim.
fn sea_rings_m() -> Vec<f64> {
    let mut rings: Vec<f64> = (1..=20).map(|i| 20.0 * f64::from(i)).collect();
    while let Some(&r) = rings.last().filter(|r| **r < 1500.0) {
        rings.push(r * 1.12);
    }
    rings.extend([0.05, 0.12, 0.3, 0.6, 1.0].map(|f| f * SEA_RADIUS_M));
    rings
}
/// Segments around each ring of the sea mesh (20 m apart at 400 m).
const SEA_SEGMENTS: u32 = 128;

fn sea_radius_m(rig: &CameraRig) -> f64 {
    if rig.ortho { SEA_RADIUS_M.max(2.0 * rig.half_x.hypot(rig.half_y)) } else { SEA_RADIUS_M }
}

/// The unit-radius polar sea mesh: vertices (x, z) and triangle indices.
fn sea_mesh() -> (Vec<[f32; 2]>, Vec<u32>) {
    let rings = sea_rings_m();
    let mut vertices = vec![[0.0f32, 0.0]];
    for r in &rings {
        let r = (r / SEA_RADIUS_M) as f32;
        for k in 0..SEA_SEGMENTS {
            let a = std::f32::consts::TAU * k as f32 / SEA_SEGMENTS as f32;
            vertices.push([r * a.cos(), r * a.sin()]);
        }
    }
    let ring = |i: u32, k: u32| 1 + i * SEA_SEGMENTS + k % SEA_SEGMENTS;
    let mut indices = Vec::new();
    for k in 0..SEA_SEGMENTS {
        indices.extend_from_slice(&[0, ring(0, k), ring(0, k + 1)]);
    }
    for i in 0..(rings.len() as u32 - 1) {
        for k in 0..SEA_SEGMENTS {
            let (a, b, c, d) = (ring(i, k), ring(i, k + 1), ring(i + 1, k + 1), ring(i + 1, k));
            indices.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    (vertices, indices)
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct Globals {
    view_proj: [[f32; 4]; 4],
    cam_right: [f32; 4],
    cam_up: [f32; 4],
    cam_fwd: [f32; 4],
    sun_dir: [f32; 4],
    sun_colour: [f32; 4],
    ambient: [f32; 4],
    sky_zenith: [f32; 4],
    sky_horizon: [f32; 4],
    sea: [f32; 4],
    misc: [f32; 4],
    /// Per sea component (render axes): k_x, k_z [rad/m], amplitude [m], phase at the eye [rad].
    swell: [[f32; 4]; crate::scene::MAX_SEA_WAVES],
}

impl Globals {
    fn new(rig: &CameraRig, palette: &Palette, time_s: f64, sea: &[crate::scene::SeaWave]) -> Self {
        let v4 = |v: glam::DVec3, w: f64| [v.x as f32, v.y as f32, v.z as f32, w as f32];
        let c4 = |c: [f32; 3], w: f32| [c[0], c[1], c[2], w];
        let sun = render_from_ned(palette.sun_dir_ned);
        let eye = rig.eye_ned;
        Self {
            view_proj: rig.view_proj.as_mat4().to_cols_array_2d(),
            cam_right: v4(rig.right, rig.half_x),
            cam_up: v4(rig.up, rig.half_y),
            cam_fwd: v4(rig.forward, if rig.ortho { 1.0 } else { 0.0 }),
            sun_dir: v4(sun, f64::from(palette.sun_intensity)),
            sun_colour: c4(palette.sun_colour, rig.pixel_scale as f32),
            ambient: c4(palette.ambient, if rig.ortho { 0.0 } else { palette.fog_density }),
            sky_zenith: c4(palette.sky_zenith, (-eye.z) as f32),
            sky_horizon: c4(palette.sky_horizon, time_s.rem_euclid(1.0e5) as f32),
            sea: c4(palette.sea, palette.ripple),
            misc: [
                eye.y.rem_euclid(RIPPLE_PERIOD_M) as f32,
                (-eye.x).rem_euclid(RIPPLE_PERIOD_M) as f32,
                sea_radius_m(rig) as f32,
                sea.len().min(crate::scene::MAX_SEA_WAVES) as f32,
            ],
            swell: swell(sea, eye),
        }
    }
}

/// The sea's components in render axes (x east, z south) with their phases at the eye, which
/// the shader continues to each point of the water relative to it (f64 here, so that large
/// positions and times keep the phase exact).
fn swell(sea: &[crate::scene::SeaWave], eye: glam::DVec3) -> [[f32; 4]; crate::scene::MAX_SEA_WAVES] {
    let mut out = [[0.0; 4]; crate::scene::MAX_SEA_WAVES];
    for (o, w) in out.iter_mut().zip(sea) {
        let [kn, ke] = w.k_ned;
        let phase = (w.phase_rad - (kn * eye.x + ke * eye.y)).rem_euclid(std::f64::consts::TAU);
        *o = [ke as f32, -kn as f32, w.amplitude_m as f32, phase as f32];
    }
    out
}

/// The colour and depth textures the scene renders into.
#[derive(Debug)]
struct Targets {
    colour: wgpu::Texture,
    /// Plain `Rgba8Unorm` view (for a UI, or readback).
    colour_view: wgpu::TextureView,
    /// The view rendered through (`Rgba8UnormSrgb` where the backend allows it).
    render_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
}

impl Targets {
    fn new(device: &wgpu::Device, width: u32, height: u32, encode_srgb: bool) -> Self {
        let size = wgpu::Extent3d { width, height, depth_or_array_layers: 1 };
        let srgb = [wgpu::TextureFormat::Rgba8UnormSrgb];
        let colour = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("tugsim scene colour"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: COLOR_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_SRC,
            view_formats: if encode_srgb { &[] } else { &srgb },
        });
        let colour_view = colour.create_view(&wgpu::TextureViewDescriptor::default());
        let render_view = if encode_srgb {
            colour.create_view(&wgpu::TextureViewDescriptor::default())
        } else {
            colour.create_view(&wgpu::TextureViewDescriptor { format: Some(wgpu::TextureFormat::Rgba8UnormSrgb), ..Default::default() })
        };
        let depth = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("tugsim scene depth"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let depth_view = depth.create_view(&wgpu::TextureViewDescriptor::default());
        Self { colour, colour_view, render_view, depth_view }
    }
}

/// A growable GPU buffer.
#[derive(Debug)]
struct DynamicBuffer {
    buffer: wgpu::Buffer,
    capacity: u64,
    usage: wgpu::BufferUsages,
    label: &'static str,
}

impl DynamicBuffer {
    fn new(device: &wgpu::Device, label: &'static str, usage: wgpu::BufferUsages, capacity: u64) -> Self {
        let usage = usage | wgpu::BufferUsages::COPY_DST;
        Self {
            buffer: device.create_buffer(&wgpu::BufferDescriptor { label: Some(label), size: capacity, usage, mapped_at_creation: false }),
            capacity,
            usage,
            label,
        }
    }

    /// Replaces the buffer by one created holding `data` (for static contents).
    fn init(&mut self, device: &wgpu::Device, data: &[u8]) {
        use wgpu::util::DeviceExt;
        self.buffer =
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: Some(self.label), contents: data, usage: self.usage });
        self.capacity = data.len() as u64;
    }

    fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, data: &[u8]) {
        let needed = data.len() as u64;
        if needed > self.capacity {
            let capacity = needed.next_power_of_two();
            *self = Self::new(device, self.label, self.usage, capacity);
        }
        if needed > 0 {
            queue.write_buffer(&self.buffer, 0, data);
        }
    }
}

/// The trainer's 3D scene renderer. It owns its pipelines, buffers and its colour
/// (`Rgba8Unorm`, drawn through an `Rgba8UnormSrgb` view) and depth (`Depth32Float`) targets.
///
/// Call [`SceneRenderer::render`] once per queue submission: it writes its buffers through the
/// queue, which takes effect at the next submit.
#[derive(Debug)]
pub struct SceneRenderer {
    width: u32,
    height: u32,
    encode_srgb: bool,
    targets: Targets,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    sea_pipeline: wgpu::RenderPipeline,
    mesh_pipeline: wgpu::RenderPipeline,
    ghost_pipeline: wgpu::RenderPipeline,
    sky_pipeline: wgpu::RenderPipeline,
    sea_vertices: DynamicBuffer,
    sea_indices: DynamicBuffer,
    sea_index_count: u32,
    vertices: DynamicBuffer,
    indices: DynamicBuffer,
    hulls: HullCache,
    mesh: FrameMesh,
}

impl SceneRenderer {
    /// Creates the renderer and its `width` × `height` targets (each clamped to
    /// 1..=the device's largest 2D texture) on `device`.
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Self {
        let encode_srgb = device.adapter_info().backend == wgpu::Backend::Gl;
        let (width, height) = clamp_size(device, width, height);
        let target_format = if encode_srgb { COLOR_FORMAT } else { wgpu::TextureFormat::Rgba8UnormSrgb };
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("tugsim scene shader"),
            source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(include_str!("scene.wgsl"))),
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("tugsim scene globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("tugsim scene globals layout"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer { ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: None },
                count: None,
            }],
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("tugsim scene globals"),
            layout: &bind_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: globals.as_entire_binding() }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("tugsim scene layout"),
            bind_group_layouts: &[Some(&bind_layout)],
            immediate_size: 0,
        });
        let vertex_attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4];
        let vertex_layout = wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Vertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &vertex_attributes,
        };
        let constants = [("ENCODE_SRGB", if encode_srgb { 1.0 } else { 0.0 })];
        let options = wgpu::PipelineCompilationOptions { constants: &constants, ..Default::default() };
        let pipeline = |label: &str,
                        vs: &str,
                        fs: &str,
                        buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
                        depth_write: bool,
                        compare: wgpu::CompareFunction,
                        blend: Option<wgpu::BlendState>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState { module: &shader, entry_point: Some(vs), compilation_options: Default::default(), buffers },
                primitive: wgpu::PrimitiveState { topology: wgpu::PrimitiveTopology::TriangleList, cull_mode: None, ..Default::default() },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(depth_write),
                    depth_compare: Some(compare),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &shader,
                    entry_point: Some(fs),
                    compilation_options: options.clone(),
                    targets: &[Some(wgpu::ColorTargetState { format: target_format, blend, write_mask: wgpu::ColorWrites::ALL })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let mesh_pipeline = pipeline(
            "tugsim meshes",
            "vs_mesh",
            "fs_mesh",
            &[Some(vertex_layout.clone())],
            true,
            wgpu::CompareFunction::GreaterEqual,
            None,
        );
        let sea_attributes = wgpu::vertex_attr_array![0 => Float32x2];
        let sea_pipeline = pipeline(
            "tugsim sea",
            "vs_sea",
            "fs_sea",
            &[Some(wgpu::VertexBufferLayout { array_stride: 8, step_mode: wgpu::VertexStepMode::Vertex, attributes: &sea_attributes })],
            true,
            wgpu::CompareFunction::GreaterEqual,
            None,
        );
        let ghost_pipeline = pipeline(
            "tugsim hidden arrows",
            "vs_mesh",
            "fs_ghost",
            &[Some(vertex_layout)],
            false,
            wgpu::CompareFunction::Less,
            Some(wgpu::BlendState::ALPHA_BLENDING),
        );
        let sky_pipeline = pipeline("tugsim sky", "vs_sky", "fs_sky", &[], false, wgpu::CompareFunction::GreaterEqual, None);
        let (sea_vertices, sea_indices) = sea_mesh();
        let mut sea_vertex_buffer = DynamicBuffer::new(device, "tugsim sea vertices", wgpu::BufferUsages::VERTEX, 8);
        let mut sea_index_buffer = DynamicBuffer::new(device, "tugsim sea indices", wgpu::BufferUsages::INDEX, 4);
        sea_vertex_buffer.init(device, bytemuck::cast_slice(&sea_vertices));
        sea_index_buffer.init(device, bytemuck::cast_slice(&sea_indices));
        Self {
            width,
            height,
            encode_srgb,
            targets: Targets::new(device, width, height, encode_srgb),
            globals,
            bind_group,
            sea_pipeline,
            mesh_pipeline,
            ghost_pipeline,
            sky_pipeline,
            sea_vertices: sea_vertex_buffer,
            sea_indices: sea_index_buffer,
            sea_index_count: u32::try_from(sea_indices.len()).unwrap_or(0),
            vertices: DynamicBuffer::new(device, "tugsim scene vertices", wgpu::BufferUsages::VERTEX, 1 << 18),
            indices: DynamicBuffer::new(device, "tugsim scene indices", wgpu::BufferUsages::INDEX, 1 << 17),
            hulls: HullCache::default(),
            mesh: FrameMesh::default(),
        }
    }

    /// Resizes the targets (no-op when the size is unchanged). A UI that registered
    /// [`SceneRenderer::color_view`] must register the new view afterwards.
    pub fn resize(&mut self, device: &wgpu::Device, width: u32, height: u32) {
        let (width, height) = clamp_size(device, width, height);
        if (width, height) != (self.width, self.height) {
            self.width = width;
            self.height = height;
            self.targets = Targets::new(device, width, height, self.encode_srgb);
        }
    }

    /// Target size in pixels, `(width, height)`.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Records the drawing of `frame` into `encoder`, clearing the targets first. Buffer
    /// uploads go through `queue` and take effect at its next submit, so submit `encoder`
    /// before rendering another frame.
    pub fn render(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, encoder: &mut wgpu::CommandEncoder, frame: &SceneFrame) {
        let rig = CameraRig::new(&frame.camera, self.width, self.height);
        let palette = Palette::new(frame.lighting);
        let t0 = std::time::Instant::now();
        let ranges: Ranges = build_frame(&mut self.mesh, &mut self.hulls, frame, &rig, &palette);
        if std::env::var_os("TUGSIM_PROFILE").is_some() {
            eprintln!(
                "build {:.3} ms, {} verts {} tris",
                t0.elapsed().as_secs_f64() * 1e3,
                self.mesh.vertices.len(),
                self.mesh.indices.len() / 3
            );
        }
        self.vertices.upload(device, queue, bytemuck::cast_slice(&self.mesh.vertices));
        self.indices.upload(device, queue, bytemuck::cast_slice(&self.mesh.indices));
        let time_s = if frame.time_s.is_finite() { frame.time_s } else { 0.0 };
        let globals = Globals::new(&rig, &palette, time_s, &frame.sea);
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));

        let h = palette.sky_horizon;
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("tugsim scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &self.targets.render_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r: f64::from(h[0]), g: f64::from(h[1]), b: f64::from(h[2]), a: 1.0 }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &self.targets.depth_view,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(0.0), store: wgpu::StoreOp::Discard }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.bind_group, &[]);
        let has_mesh = !ranges.opaque.is_empty();
        if has_mesh {
            pass.set_vertex_buffer(0, self.vertices.buffer.slice(..));
            pass.set_index_buffer(self.indices.buffer.slice(..), wgpu::IndexFormat::Uint32);
            pass.set_pipeline(&self.mesh_pipeline);
            pass.draw_indexed(ranges.opaque.clone(), 0, 0..1);
        }
        pass.set_pipeline(&self.sea_pipeline);
        pass.set_vertex_buffer(0, self.sea_vertices.buffer.slice(..));
        pass.set_index_buffer(self.sea_indices.buffer.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..self.sea_index_count, 0, 0..1);
        if has_mesh && !ranges.arrows.is_empty() {
            pass.set_vertex_buffer(0, self.vertices.buffer.slice(..));
            pass.set_index_buffer(self.indices.buffer.slice(..), wgpu::IndexFormat::Uint32);
            pass.set_pipeline(&self.ghost_pipeline);
            pass.draw_indexed(ranges.arrows.clone(), 0, 0..1);
        }
        pass.set_pipeline(&self.sky_pipeline);
        pass.draw(0..3, 0..1);
    }

    /// The plain `Rgba8Unorm` view of the colour target (sRGB-encoded bytes), to register with
    /// a UI as a native texture.
    pub fn color_view(&self) -> &wgpu::TextureView {
        &self.targets.colour_view
    }

    /// The colour texture (usage: render attachment, texture binding, copy source).
    pub fn color_texture(&self) -> &wgpu::Texture {
        &self.targets.colour
    }
}

fn clamp_size(device: &wgpu::Device, width: u32, height: u32) -> (u32, u32) {
    let max = device.limits().max_texture_dimension_2d.max(1);
    (width.clamp(1, max), height.clamp(1, max))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renderer_can_live_in_a_ui_resource_map() {
        fn send_sync<T: Send + Sync + 'static>() {}
        send_sync::<SceneRenderer>();
    }

    #[test]
    fn the_sea_mesh_resolves_a_100_m_swell_near_the_eye() {
        // Rings and segments no farther apart than a fifth of a 100 m wave out to 400 m.
        let (v, _) = sea_mesh();
        let radius = SEA_RADIUS_M as f32;
        let mut rings: Vec<f32> = v.iter().map(|p| p[0].hypot(p[1]) * radius).filter(|r| *r <= 420.0).collect();
        rings.sort_by(f32::total_cmp);
        rings.dedup_by(|a, b| (*a - *b).abs() < 1e-3);
        assert!(rings.windows(2).all(|w| w[1] - w[0] <= 20.0 + 1e-3), "{rings:?}");
        assert!(std::f32::consts::TAU * 400.0 / SEA_SEGMENTS as f32 <= 20.0);
    }

    #[test]
    fn sea_mesh_is_closed_and_reaches_the_rim() {
        let (v, i) = sea_mesh();
        assert!(i.iter().all(|&k| (k as usize) < v.len()));
        let rim = v.iter().map(|p| p[0].hypot(p[1])).fold(0.0f32, f32::max);
        assert!((rim - 1.0).abs() < 1e-6);
        assert_eq!(i.len() % 3, 0);
    }
}
