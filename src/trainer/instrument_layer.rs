//! The instruments drawn offscreen at their own rate ([`super::quality`]'s `instruments_hz`) and
//! shown in the window every frame by a plain copy.
//!
//! On a software rasteriser the console costs more than the 3D view (about 20 ms a frame at
//! 1280×720 on 2 cores: some 20 000 anti-aliased triangles and text over half the window), yet
//! it changes visibly only a few times a second. So it runs in a context of its own: on the
//! frames [`InstrumentClock`] marks due (its rate, and at once on any click, key or scroll) the
//! console is laid out and drawn into a window-sized texture; on every frame that texture is
//! shown by [`SceneBlit::draw_regions`]: the panels around the 3D view copied, the cards over it
//! (escort capability, wind, other tugs, help, open menus) composited over the scene.
//!
//! The layer's context gets the window's input: every event since its last redraw, delivered
//! at the redraw, so a click is never lost and its button reacts within one redraw. Keys go on
//! driving the levers unless one of the console's text fields has the focus. A new window size
//! redraws at once; the console's cursor and its platform commands (copied text) are passed on
//! to the window.

use egui_wgpu::wgpu;
use tugsim_render::{RegionClear, SceneBlit};
use tugsim_ui::{ConsoleOutput, ConsoleView, UiState, console_ui};

use super::quality::InstrumentClock;

/// Format of the layer's texture (gamma-encoded bytes, as egui writes them).
const LAYER_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Bgra8Unorm;

/// The blit that shows the layer (in egui's callback resources, beside the scene's).
struct LayerBlit(SceneBlit);

/// Paint callback: the layer's panels and cards, pixel for pixel.
struct LayerPaint {
    screen_px: [u32; 2],
    opaque: Vec<[u32; 4]>,
    over: Vec<[u32; 4]>,
}

impl egui_wgpu::CallbackTrait for LayerPaint {
    fn paint(&self, info: egui::PaintCallbackInfo, pass: &mut wgpu::RenderPass<'static>, resources: &egui_wgpu::CallbackResources) {
        // While the window is being resized the layer may be of the old size for a frame (it
        // redraws at once): not drawn then.
        if info.screen_size_px != self.screen_px {
            return;
        }
        if let Some(LayerBlit(blit)) = resources.get::<LayerBlit>() {
            blit.draw_regions(pass, self.screen_px, &self.opaque, &self.over);
        }
    }
}

/// What the last redraw left on the layer.
#[derive(Clone, Debug)]
struct Drawn {
    scene_rect: egui::Rect,
    screen_px: [u32; 2],
    opaque: Vec<[u32; 4]>,
    over: Vec<[u32; 4]>,
    wants_keyboard: bool,
}

impl Default for Drawn {
    fn default() -> Self {
        Self { scene_rect: egui::Rect::NOTHING, screen_px: [0, 0], opaque: Vec::new(), over: Vec::new(), wants_keyboard: false }
    }
}

/// The console in its own context, drawn offscreen at its own rate (module docs).
pub struct InstrumentLayer {
    ctx: egui::Context,
    renderer: egui_wgpu::Renderer,
    hole: RegionClear,
    target: Option<(wgpu::Texture, wgpu::TextureView)>,
    clock: InstrumentClock,
    pending: Vec<egui::Event>,
    drawn: Drawn,
    /// The cursor the console asked for at its last redraw (a text field's I-beam, a button's
    /// hand), kept on the frames between.
    cursor: egui::CursorIcon,
}

impl std::fmt::Debug for InstrumentLayer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("InstrumentLayer").field("redraws", &self.clock.redraws()).finish_non_exhaustive()
    }
}

impl InstrumentLayer {
    /// A layer drawing with its own egui renderer on the window's device.
    pub fn new(rs: &egui_wgpu::RenderState) -> Self {
        let renderer =
            egui_wgpu::Renderer::new(&rs.device, LAYER_FORMAT, egui_wgpu::RendererOptions { msaa_samples: 1, ..Default::default() });
        rs.renderer.write().callback_resources.insert(LayerBlit(SceneBlit::new(&rs.device, rs.target_format)));
        let hole = RegionClear::new(&rs.device, LAYER_FORMAT);
        Self {
            ctx: egui::Context::default(),
            renderer,
            hole,
            target: None,
            clock: InstrumentClock::default(),
            pending: Vec::new(),
            drawn: Drawn::default(),
            cursor: egui::CursorIcon::Default,
        }
    }

    /// Redraws so far.
    pub fn redraws(&self) -> u64 {
        self.clock.redraws()
    }

    /// A text field of the console has the keyboard (the keys must not move the levers).
    pub fn wants_keyboard(&self) -> bool {
        self.drawn.wants_keyboard
    }

    /// One window frame: collects the window's input; when due, lays the console out in the
    /// layer's context with the input gathered since the last redraw, draws it offscreen and
    /// returns its output (the 3D view's rect, commands and actions). On the other frames the
    /// output has the last rect and nothing else.
    pub fn frame(
        &mut self,
        main: &egui::Context,
        rs: &egui_wgpu::RenderState,
        view: &ConsoleView,
        state: &mut UiState,
        hz: f64,
    ) -> ConsoleOutput {
        let mut raw = main.input(|i| i.raw.clone());
        let input = raw.events.iter().any(|e| !matches!(e, egui::Event::PointerMoved(_) | egui::Event::MouseMoved(_)));
        self.pending.append(&mut raw.events);
        let idle = ConsoleOutput { scene_rect: self.drawn.scene_rect, commands: Vec::new(), cancels: Vec::new(), actions: Vec::new() };
        let ppp = main.pixels_per_point();
        let screen = main.content_rect();
        let screen_px = [(screen.width() * ppp).round() as u32, (screen.height() * ppp).round() as u32];
        // a new window size redraws at once (the layer is the window's size)
        let resized = screen_px != self.drawn.screen_px;
        main.set_cursor_icon(self.cursor);
        if !self.clock.due(main.input(|i| i.time), hz, input || resized) {
            return idle;
        }
        raw.events = std::mem::take(&mut self.pending);
        raw.time = Some(main.input(|i| i.time));
        let mut out = None;
        // the layer is cleared to the background, the 3D view's hole cut to transparent: the
        // panels need not paint their background
        let cleared = std::mem::replace(&mut state.background_cleared, true);
        let mut full = self.ctx.run_ui(raw, |ui| out = Some(console_ui(ui, view, state)));
        state.background_cleared = cleared;
        let Some(out) = out else { return idle };
        // the console's requests to the platform: copied text, links; its cursor
        let platform = std::mem::take(&mut full.platform_output);
        self.cursor = platform.cursor_icon;
        main.set_cursor_icon(self.cursor);
        main.output_mut(|o| o.commands.extend(platform.commands));
        let background = state.pal().background;
        self.draw(rs, full, screen_px, ppp, background, to_px_inside(out.scene_rect, ppp));
        self.drawn = Drawn {
            scene_rect: out.scene_rect,
            screen_px,
            opaque: around(screen, out.scene_rect).into_iter().map(|r| to_px(r, ppp)).collect(),
            over: self.cards().into_iter().map(|r| to_px(r, ppp)).collect(),
            wants_keyboard: self.ctx.egui_wants_keyboard_input(),
        };
        out
    }

    /// Shows the layer as it was last drawn (a paint callback over the whole window).
    pub fn paint(&self, painter: &egui::Painter, screen: egui::Rect) {
        if self.target.is_none() {
            return;
        }
        let d = &self.drawn;
        let paint = LayerPaint { screen_px: d.screen_px, opaque: d.opaque.clone(), over: d.over.clone() };
        painter.add(egui_wgpu::Callback::new_paint_callback(screen, paint));
    }

    /// The rects of the layer's cards, menus and windows (its areas above the base layer).
    fn cards(&self) -> Vec<egui::Rect> {
        self.ctx.memory(|m| {
            let mut ids: Vec<egui::LayerId> =
                m.areas().visible_layer_ids().into_iter().filter(|l| l.order != egui::Order::Background).collect();
            ids.sort_by_key(|l| (l.order, l.id.value()));
            ids.into_iter().filter_map(|l| m.area_rect(l.id)).collect()
        })
    }

    /// Tessellates and renders the layer's output into its texture: cleared to `background`,
    /// the `hole` (the 3D view, pixels) to transparent, then the console.
    #[allow(clippy::too_many_arguments)]
    fn draw(
        &mut self,
        rs: &egui_wgpu::RenderState,
        full: egui::FullOutput,
        screen_px: [u32; 2],
        ppp: f32,
        background: egui::Color32,
        hole: [u32; 4],
    ) {
        let [w, h] = screen_px;
        if w == 0 || h == 0 {
            return;
        }
        let device = &rs.device;
        if self.target.as_ref().is_none_or(|(t, _)| t.width() != w || t.height() != h) {
            let texture = device.create_texture(&wgpu::TextureDescriptor {
                label: Some("tugsim instrument layer"),
                size: wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: LAYER_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            });
            let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
            if let Some(LayerBlit(blit)) = rs.renderer.write().callback_resources.get_mut::<LayerBlit>() {
                blit.bind(device, &view, false);
            }
            self.target = Some((texture, view));
        }
        let Some((_, view)) = &self.target else { return };
        for (id, deltas) in &full.textures_delta.set {
            for delta in deltas {
                self.renderer.update_texture(device, &rs.queue, *id, delta);
            }
        }
        let jobs = self.ctx.tessellate(full.shapes, full.pixels_per_point);
        let screen = egui_wgpu::ScreenDescriptor { size_in_pixels: screen_px, pixels_per_point: ppp };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("tugsim instrument layer") });
        let mut buffers = self.renderer.update_buffers(device, &rs.queue, &mut encoder, &jobs, &screen);
        {
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("tugsim instrument layer"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear_colour(background)), store: wgpu::StoreOp::Store },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let mut pass = pass.forget_lifetime();
            if hole[2] > 0 && hole[3] > 0 {
                self.hole.draw(&mut pass, screen_px, &[hole]);
                pass.set_scissor_rect(0, 0, w, h);
            }
            self.renderer.render(&mut pass, &jobs, &screen);
        }
        buffers.push(encoder.finish());
        rs.queue.submit(buffers);
        for id in &full.textures_delta.free {
            self.renderer.free_texture(id);
        }
    }
}

/// The parts of `screen` around `inner`: above, below, left and right of it (the console's
/// panels around the 3D view), empty ones left out.
pub fn around(screen: egui::Rect, inner: egui::Rect) -> Vec<egui::Rect> {
    if !inner.is_positive() {
        return vec![screen];
    }
    let inner = inner.intersect(screen);
    let parts = [
        egui::Rect::from_min_max(screen.min, egui::pos2(screen.max.x, inner.min.y)),
        egui::Rect::from_min_max(egui::pos2(screen.min.x, inner.max.y), screen.max),
        egui::Rect::from_min_max(egui::pos2(screen.min.x, inner.min.y), egui::pos2(inner.min.x, inner.max.y)),
        egui::Rect::from_min_max(egui::pos2(inner.max.x, inner.min.y), egui::pos2(screen.max.x, inner.max.y)),
    ];
    parts.into_iter().filter(|r| r.is_positive()).collect()
}

/// The clear value that stores `c`'s bytes in the (non-sRGB) layer texture.
fn clear_colour(c: egui::Color32) -> wgpu::Color {
    let [r, g, b, a] = c.to_normalized_gamma_f32().map(f64::from);
    wgpu::Color { r, g, b, a }
}

/// A rect in points as `[x, y, width, height]` in whole pixels: those inside it when `inside`
/// (the 3D view's hole never reaches into a panel's pixels), else those covering it.
fn px_rect(r: egui::Rect, ppp: f32, inside: bool) -> [u32; 4] {
    type Round = fn(f32) -> f32;
    let (lo, hi): (Round, Round) = if inside { (f32::ceil, f32::floor) } else { (f32::floor, f32::ceil) };
    let x0 = lo(r.min.x * ppp).max(0.0);
    let y0 = lo(r.min.y * ppp).max(0.0);
    let x1 = hi(r.max.x * ppp).max(x0);
    let y1 = hi(r.max.y * ppp).max(y0);
    [x0 as u32, y0 as u32, (x1 - x0) as u32, (y1 - y0) as u32]
}

/// The pixels covering `r`.
fn to_px(r: egui::Rect, ppp: f32) -> [u32; 4] {
    px_rect(r, ppp, false)
}

/// The pixels inside `r`.
fn to_px_inside(r: egui::Rect, ppp: f32) -> [u32; 4] {
    px_rect(r, ppp, true)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_panels_around_the_view_tile_the_window() {
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 720.0));
        let view = egui::Rect::from_min_max(egui::pos2(0.0, 34.0), egui::pos2(980.0, 488.0));
        let parts = around(screen, view);
        // above, below and right (the view touches the left edge)
        assert_eq!(parts.len(), 3);
        let area: f32 = parts.iter().map(|r| r.area()).sum::<f32>() + view.area();
        assert!((area - screen.area()).abs() < 1e-3);
        for (i, a) in parts.iter().enumerate() {
            assert!(a.intersect(view).area() <= 0.0);
            for b in &parts[i + 1..] {
                assert!(a.intersect(*b).area() <= 0.0);
            }
        }
        assert_eq!(around(screen, egui::Rect::NOTHING), vec![screen]);
        let r = egui::Rect::from_min_max(egui::pos2(0.4, 1.0), egui::pos2(10.2, 5.0));
        assert_eq!(to_px(r, 2.0), [0, 2, 21, 8]);
        assert_eq!(to_px_inside(r, 2.0), [1, 2, 19, 8]);
    }
}
