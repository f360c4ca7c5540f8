//! [`SceneBlit`]: draws a [`crate::SceneRenderer`]'s colour target into someone else's render
//! pass (a UI's), over the pass's current viewport.
//!
//! A UI that shows the scene as one of its own textured rectangles pays its general-purpose
//! pipeline for every pixel of it (texture filtering with derivatives, vertex colour, dithering,
//! blending). On a software rasteriser that is as dear as drawing the scene: at 980×454 px on a
//! 2-core machine with lavapipe it cost 13–15 ms a frame. This pipeline does only what a copy
//! needs: one full-viewport triangle, one texture read per pixel (nearest when the target has
//! the viewport's size, bilinear when it is drawn at a lower render scale and enlarged), no
//! blending, no depth.
//!
//! [`SceneBlit::draw_regions`] shows parts of a window-sized texture pixel for pixel, copied or
//! composited over the pass (a UI layer drawn offscreen at a lower rate).
//!
//! The pipeline matches a pass with one colour attachment of `target_format`, one sample per
//! pixel and no depth attachment (eframe with `multisampling: 1, depth_buffer: 0`; egui's
//! offscreen test harness). For an sRGB target the shader decodes the stored bytes first, so the
//! target's encoding writes the same bytes back.

/// Copies the scene's colour target into a render pass.
#[derive(Debug)]
pub struct SceneBlit {
    pipeline: wgpu::RenderPipeline,
    /// The same copy composited "over" what is there (premultiplied alpha), for a texture with
    /// transparent parts (a UI layer drawn offscreen).
    over: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    nearest: wgpu::Sampler,
    bilinear: wgpu::Sampler,
    bind_group: Option<wgpu::BindGroup>,
}

impl SceneBlit {
    /// The pipeline for a pass drawing into `target_format`.
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        let shader = blit_shader(device);
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("tugsim scene blit"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("tugsim scene blit"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let fragment = if target_format.is_srgb() { "fs_blit_to_srgb" } else { "fs_blit" };
        let pipeline = |blend: Option<wgpu::BlendState>, fragment: &str| {
            viewport_pipeline(device, "tugsim scene blit", &shader, &pipeline_layout, fragment, target_format, blend)
        };
        let over_fragment = if target_format.is_srgb() { "fs_over_to_srgb" } else { "fs_over" };
        let (pipeline, over) = (pipeline(None, fragment), pipeline(Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING), over_fragment));
        let sampler = |filter: wgpu::FilterMode, label: &'static str| {
            device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some(label),
                mag_filter: filter,
                min_filter: filter,
                ..Default::default()
            })
        };
        Self {
            pipeline,
            over,
            layout,
            nearest: sampler(wgpu::FilterMode::Nearest, "tugsim scene blit nearest"),
            bilinear: sampler(wgpu::FilterMode::Linear, "tugsim scene blit bilinear"),
            bind_group: None,
        }
    }

    /// Reads from `view` (a [`crate::SceneRenderer::color_view`]) from now on; `enlarged`: the
    /// target is smaller than the viewport it is drawn over (bilinear), else nearest. Call it
    /// again after the renderer is resized.
    pub fn bind(&mut self, device: &wgpu::Device, view: &wgpu::TextureView, enlarged: bool) {
        let sampler = if enlarged { &self.bilinear } else { &self.nearest };
        self.bind_group = Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("tugsim scene blit"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(view) },
                wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(sampler) },
            ],
        }));
    }

    /// Draws the bound target over the pass's viewport (nothing before [`SceneBlit::bind`]).
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        let Some(group) = &self.bind_group else { return };
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, group, &[]);
        pass.draw(0..3, 0..1);
    }

    /// Draws parts of a bound target of the window's size `screen_px`, pixel for pixel: the
    /// `opaque` rectangles copied, the `over` ones composited over what is there (premultiplied
    /// alpha). Rectangles are `[x, y, width, height]` in pixels, clipped to the window. Leaves
    /// the pass's viewport at the whole window and its scissor at the last rectangle.
    pub fn draw_regions(&self, pass: &mut wgpu::RenderPass<'_>, screen_px: [u32; 2], opaque: &[[u32; 4]], over: &[[u32; 4]]) {
        let Some(group) = &self.bind_group else { return };
        let [sw, sh] = screen_px;
        if sw == 0 || sh == 0 {
            return;
        }
        pass.set_viewport(0.0, 0.0, sw as f32, sh as f32, 0.0, 1.0);
        pass.set_bind_group(0, group, &[]);
        for (pipeline, rects) in [(&self.pipeline, opaque), (&self.over, over)] {
            pass.set_pipeline(pipeline);
            draw_in_rects(pass, screen_px, rects);
        }
    }
}

/// Clears rectangles of a render pass's colour attachment to transparent (a pipeline that
/// writes (0, 0, 0, 0) without blending): the hole a UI layer leaves for the 3D view after
/// the attachment was cleared to the UI's opaque background, far cheaper on a software
/// rasteriser than filling the rest with the background colour.
#[derive(Debug)]
pub struct RegionClear {
    pipeline: wgpu::RenderPipeline,
}

impl RegionClear {
    /// The pipeline for a pass drawing into `target_format` (one sample, no depth).
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("tugsim region clear"),
            bind_group_layouts: &[],
            immediate_size: 0,
        });
        let pipeline =
            viewport_pipeline(device, "tugsim region clear", &blit_shader(device), &layout, "fs_transparent", target_format, None);
        Self { pipeline }
    }

    /// Clears each rectangle `[x, y, width, height]` (pixels, clipped to `screen_px`) to
    /// transparent. Leaves the scissor at the last rectangle.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>, screen_px: [u32; 2], rects: &[[u32; 4]]) {
        pass.set_pipeline(&self.pipeline);
        draw_in_rects(pass, screen_px, rects);
    }
}

/// The shaders of this module (`blit.wgsl`).
fn blit_shader(device: &wgpu::Device) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("tugsim blit"),
        source: wgpu::ShaderSource::Wgsl(include_str!("blit.wgsl").into()),
    })
}

/// A pipeline drawing `vs_blit`'s one triangle over the viewport with the fragment entry point
/// `fragment`, into one `format` attachment (one sample, no depth) with `blend`.
fn viewport_pipeline(
    device: &wgpu::Device,
    label: &str,
    shader: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    fragment: &str,
    format: wgpu::TextureFormat,
    blend: Option<wgpu::BlendState>,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some("vs_blit"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[],
        },
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some(fragment),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState { format, blend, write_mask: wgpu::ColorWrites::ALL })],
        }),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        multiview_mask: None,
        cache: None,
    })
}

/// Draws the bound pipeline's one triangle once per rectangle `[x, y, width, height]`
/// (pixels, clipped to `screen_px`), scissored to it.
fn draw_in_rects(pass: &mut wgpu::RenderPass<'_>, [sw, sh]: [u32; 2], rects: &[[u32; 4]]) {
    for &[x, y, w, h] in rects {
        let (x, y) = (x.min(sw), y.min(sh));
        let (w, h) = (w.min(sw - x), h.min(sh - y));
        if w > 0 && h > 0 {
            pass.set_scissor_rect(x, y, w, h);
            pass.draw(0..3, 0..1);
        }
    }
}
