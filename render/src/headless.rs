//! Offscreen rendering without a window: a device of its own (any backend, a CPU software
//! rasteriser included), a [`SceneRenderer`] on it, readback to RGBA8 bytes and PNG files.
//!
//! Backends follow `WGPU_BACKEND` when set (e.g. `vulkan`, `gl`), else every native backend is
//! tried; instance flags follow the `WGPU_*` debugging variables.

use std::path::Path;

use crate::blit::SceneBlit;
use crate::error::RenderError;
use crate::renderer::SceneRenderer;
use crate::scene::SceneFrame;

/// A headless device with a scene renderer and a readback buffer.
#[derive(Debug)]
pub struct HeadlessRenderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    adapter: wgpu::AdapterInfo,
    renderer: SceneRenderer,
    readback: Option<(wgpu::Buffer, u64)>,
    /// For [`HeadlessRenderer::render_rgba_at_scale`]: the scene drawn smaller, the blit and
    /// the full-size image it is enlarged into.
    scaled: Option<Scaled>,
}

/// The lower-resolution path of a UI: a smaller scene target enlarged by [`SceneBlit`].
#[derive(Debug)]
struct Scaled {
    renderer: SceneRenderer,
    blit: SceneBlit,
    image: wgpu::Texture,
}

fn gpu_error(error: Option<wgpu::Error>) -> Result<(), RenderError> {
    match error {
        Some(e) => Err(RenderError::Gpu(e.to_string())),
        None => Ok(()),
    }
}

impl HeadlessRenderer {
    /// Opens a headless device and creates a `width` × `height` scene renderer on it.
    pub fn new(width: u32, height: u32) -> Result<Self, RenderError> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY | wgpu::Backends::GL),
            flags: wgpu::InstanceFlags::from_build_config().with_env(),
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let info = adapter.get_info();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("tugsim headless"),
            required_limits: wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device { adapter: info.name.clone(), message: e.to_string() })?;
        let max = device.limits().max_texture_dimension_2d;
        check_size(width, height, max)?;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let renderer = SceneRenderer::new(&device, width, height);
        gpu_error(pollster::block_on(scope.pop()))?;
        Ok(Self { device, queue, adapter: info, renderer, readback: None, scaled: None })
    }

    /// The adapter in use (name, backend, device type).
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.adapter
    }

    /// The device (e.g. to create more resources next to the renderer).
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// The scene renderer.
    pub fn scene_renderer(&self) -> &SceneRenderer {
        &self.renderer
    }

    /// Changes the image size.
    pub fn resize(&mut self, width: u32, height: u32) -> Result<(), RenderError> {
        check_size(width, height, self.device.limits().max_texture_dimension_2d)?;
        self.renderer.resize(&self.device, width, height);
        Ok(())
    }

    /// Renders `frame` and waits until the GPU has finished, without reading it back.
    pub fn render(&mut self, frame: &SceneFrame) -> Result<(), RenderError> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("tugsim headless frame") });
        self.renderer.render(&self.device, &self.queue, &mut encoder, frame);
        self.queue.submit([encoder.finish()]);
        gpu_error(pollster::block_on(scope.pop()))?;
        self.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| RenderError::Readback(e.to_string()))?;
        Ok(())
    }

    /// Renders `frame` and returns the image as tightly packed RGBA8 rows, top row first,
    /// sRGB-encoded.
    pub fn render_rgba(&mut self, frame: &SceneFrame) -> Result<Vec<u8>, RenderError> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("tugsim headless frame") });
        self.renderer.render(&self.device, &self.queue, &mut encoder, frame);
        gpu_error(pollster::block_on(scope.pop()))?;
        let (texture, size) = (self.renderer.color_texture().clone(), self.renderer.size());
        self.read_back(encoder, &texture, size)
    }

    /// Renders `frame` as a UI shows it at render scale `scale` (0 < scale <= 1): drawn into a
    /// target of `scale ×` this renderer's size (rounded, at least 1 px) and enlarged to the full
    /// size by [`SceneBlit`] (bilinear); returns the full-size image like
    /// [`HeadlessRenderer::render_rgba`].
    pub fn render_rgba_at_scale(&mut self, frame: &SceneFrame, scale: f64) -> Result<Vec<u8>, RenderError> {
        let (width, height) = self.renderer.size();
        let scaled_size = |n: u32| ((f64::from(n) * scale.clamp(0.0, 1.0)).round() as u32).max(1);
        let (sw, sh) = (scaled_size(width), scaled_size(height));
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let fits =
            self.scaled.as_ref().is_some_and(|s| s.renderer.size() == (sw, sh) && s.image.width() == width && s.image.height() == height);
        if !fits {
            let renderer = SceneRenderer::new(&self.device, sw, sh);
            let mut blit = SceneBlit::new(&self.device, crate::renderer::COLOR_FORMAT);
            blit.bind(&self.device, renderer.color_view(), (sw, sh) != (width, height));
            let image = self.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("tugsim headless enlarged"),
                size: wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: crate::renderer::COLOR_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            self.scaled = Some(Scaled { renderer, blit, image });
        }
        let Some(scaled) = &mut self.scaled else { return Err(RenderError::Gpu("no scaled target".to_string())) };
        let mut encoder = self.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("tugsim headless scaled") });
        scaled.renderer.render(&self.device, &self.queue, &mut encoder, frame);
        let view = scaled.image.create_view(&wgpu::TextureViewDescriptor::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("tugsim headless enlarge"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            scaled.blit.draw(&mut pass);
        }
        gpu_error(pollster::block_on(scope.pop()))?;
        let texture = scaled.image.clone();
        self.read_back(encoder, &texture, (width, height))
    }

    /// Submits `encoder` with a copy of `texture` (RGBA8, `width` × `height`) into the readback
    /// buffer appended, and returns its rows.
    fn read_back(
        &mut self,
        mut encoder: wgpu::CommandEncoder,
        texture: &wgpu::Texture,
        (width, height): (u32, u32),
    ) -> Result<Vec<u8>, RenderError> {
        let unpadded = width as usize * 4;
        let padded = (width * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let size = u64::from(padded) * u64::from(height);
        let buffer = match self.readback.take() {
            Some((buffer, s)) if s == size => buffer,
            _ => self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("tugsim readback"),
                size,
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
        };
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo { texture, mip_level: 0, origin: wgpu::Origin3d::ZERO, aspect: wgpu::TextureAspect::All },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(padded), rows_per_image: Some(height) },
            },
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        self.queue.submit([encoder.finish()]);
        gpu_error(pollster::block_on(scope.pop()))?;

        let slice = buffer.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| RenderError::Readback(e.to_string()))?;
        rx.recv().map_err(|e| RenderError::Readback(e.to_string()))?.map_err(|e| RenderError::Readback(e.to_string()))?;
        let mut rgba = Vec::with_capacity(unpadded * height as usize);
        {
            let view = slice.get_mapped_range().map_err(|e| RenderError::Readback(e.to_string()))?;
            for row in view.chunks(padded as usize).take(height as usize) {
                rgba.extend_from_slice(&row[..unpadded]);
            }
        }
        buffer.unmap();
        self.readback = Some((buffer, size));
        Ok(rgba)
    }
}

fn check_size(width: u32, height: u32, max: u32) -> Result<(), RenderError> {
    if width == 0 || height == 0 || width > max || height > max {
        return Err(RenderError::InvalidSize { width, height, max });
    }
    Ok(())
}

/// Renders `frame` offscreen at `width` × `height` on a headless device and returns tightly
/// packed sRGB RGBA8 rows, top row first.
pub fn render_to_rgba(frame: &SceneFrame, width: u32, height: u32) -> Result<Vec<u8>, RenderError> {
    HeadlessRenderer::new(width, height)?.render_rgba(frame)
}

/// Renders `frame` offscreen at `width` × `height` and writes it to `path` as an RGBA PNG.
pub fn render_to_png(frame: &SceneFrame, width: u32, height: u32, path: &Path) -> Result<(), RenderError> {
    let rgba = render_to_rgba(frame, width, height)?;
    write_png(path, width, height, &rgba)
}

/// Writes tightly packed RGBA8 rows (sRGB) to `path` as a PNG.
pub fn write_png(path: &Path, width: u32, height: u32, rgba: &[u8]) -> Result<(), RenderError> {
    let shown = path.display().to_string();
    let file = std::fs::File::create(path).map_err(|source| RenderError::Io { path: shown.clone(), source })?;
    let png_err = |source| RenderError::Png { path: shown.clone(), source };
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), width, height);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    let mut writer = encoder.write_header().map_err(png_err)?;
    writer.write_image_data(rgba).map_err(png_err)?;
    writer.finish().map_err(png_err)
}
