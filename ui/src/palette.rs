//! Colour palettes for day, dusk and night (default), and an optional bright one, after the
//! bridge-design colours of the project's instruments guide, applied to egui's [`egui::Visuals`]
//! and used by every instrument.
//!
//! The guide fixes, per palette, the background, the instrument primary colours (enhanced and
//! regular) and the three alert colours. The remaining roles (instrument face, frame lines, dim
//! text, map water) are derived here as quiet greys between the background and the regular colour,
//! so that a dark room stays dark: no shadows, no bright fills, alert colours only for alerts.

use egui::{Color32, Stroke, Visuals};
use serde::{Deserialize, Serialize};

use crate::view::AlertLevel;

/// Which palette.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PaletteKind {
    /// Daylight: light background, dark instruments.
    Day,
    /// Dusk: dark grey background.
    Dusk,
    /// Night (default): black background, dimmed colours that keep night vision.
    #[default]
    Night,
    /// Bright sunlight: white background, black instruments, strongest contrast.
    Bright,
}

impl PaletteKind {
    /// All palettes in menu order.
    pub const ALL: [PaletteKind; 4] = [PaletteKind::Day, PaletteKind::Dusk, PaletteKind::Night, PaletteKind::Bright];

    /// Name shown in the palette menu.
    pub fn label(self) -> &'static str {
        match self {
            PaletteKind::Day => "DAY",
            PaletteKind::Dusk => "DUSK",
            PaletteKind::Night => "NIGHT",
            PaletteKind::Bright => "BRIGHT",
        }
    }

    /// The next palette in menu order (wraps).
    pub fn next(self) -> Self {
        match self {
            PaletteKind::Day => PaletteKind::Dusk,
            PaletteKind::Dusk => PaletteKind::Night,
            PaletteKind::Night => PaletteKind::Bright,
            PaletteKind::Bright => PaletteKind::Day,
        }
    }
}

/// The colours of one palette.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    /// Which palette this is.
    pub kind: PaletteKind,
    /// Screen and panel background (guide).
    pub background: Color32,
    /// Instrument primary, enhanced (guide): actual values, needles, filled bars.
    pub enhanced: Color32,
    /// Instrument primary, regular (guide): text, scales, commanded (hollow) markers.
    pub regular: Color32,
    /// Alarm colour (guide).
    pub alarm: Color32,
    /// Warning colour (guide).
    pub warning: Color32,
    /// Caution colour (guide).
    pub caution: Color32,
    /// Instrument face, slightly off the background (derived).
    pub surface: Color32,
    /// Frame and separator lines (derived).
    pub frame: Color32,
    /// Labels, units and minor ticks (derived: regular toward the background).
    pub dim: Color32,
    /// Water in the mini-map (derived).
    pub water: Color32,
    /// Light or dark egui theme.
    pub dark: bool,
}

const fn rgb(r: u8, g: u8, b: u8) -> Color32 {
    Color32::from_rgb(r, g, b)
}

/// Linear mix of two colours, `t` = 0 gives `a`, 1 gives `b`.
pub fn mix(a: Color32, b: Color32, t: f32) -> Color32 {
    let t = t.clamp(0.0, 1.0);
    let m = |x: u8, y: u8| (f32::from(x) + (f32::from(y) - f32::from(x)) * t).round() as u8;
    Color32::from_rgb(m(a.r(), b.r()), m(a.g(), b.g()), m(a.b(), b.b()))
}

impl Palette {
    /// Day palette.
    pub fn day() -> Self {
        Self {
            kind: PaletteKind::Day,
            background: rgb(247, 247, 247),
            enhanced: rgb(29, 60, 103),
            regular: rgb(61, 61, 61),
            alarm: rgb(227, 0, 25),
            warning: rgb(254, 148, 19),
            caution: rgb(255, 219, 66),
            surface: rgb(255, 255, 255),
            frame: rgb(196, 196, 196),
            dim: rgb(118, 118, 118),
            water: rgb(226, 234, 242),
            dark: false,
        }
    }

    /// Dusk palette.
    pub fn dusk() -> Self {
        Self {
            kind: PaletteKind::Dusk,
            background: rgb(31, 31, 31),
            enhanced: rgb(177, 214, 255),
            regular: rgb(255, 255, 255),
            alarm: rgb(225, 0, 14),
            warning: rgb(250, 125, 0),
            caution: rgb(255, 204, 22),
            surface: rgb(40, 40, 40),
            frame: rgb(78, 78, 78),
            dim: rgb(158, 158, 158),
            water: rgb(24, 30, 38),
            dark: true,
        }
    }

    /// Night palette (the default).
    pub fn night() -> Self {
        Self {
            kind: PaletteKind::Night,
            background: rgb(0, 0, 0),
            enhanced: rgb(88, 200, 162),
            regular: rgb(234, 167, 94),
            alarm: rgb(233, 15, 32),
            warning: rgb(186, 90, 0),
            caution: rgb(137, 115, 0),
            surface: rgb(10, 10, 10),
            frame: rgb(46, 40, 34),
            dim: rgb(150, 108, 62),
            water: rgb(3, 9, 14),
            dark: true,
        }
    }

    /// Bright palette (not in the guide: black on white with the day alert colours).
    pub fn bright() -> Self {
        Self {
            kind: PaletteKind::Bright,
            background: rgb(255, 255, 255),
            enhanced: rgb(0, 38, 90),
            regular: rgb(0, 0, 0),
            alarm: rgb(227, 0, 25),
            warning: rgb(254, 148, 19),
            caution: rgb(255, 219, 66),
            surface: rgb(255, 255, 255),
            frame: rgb(150, 150, 150),
            dim: rgb(80, 80, 80),
            water: rgb(232, 240, 248),
            dark: false,
        }
    }

    /// The palette of a kind.
    pub fn of(kind: PaletteKind) -> Self {
        match kind {
            PaletteKind::Day => Self::day(),
            PaletteKind::Dusk => Self::dusk(),
            PaletteKind::Night => Self::night(),
            PaletteKind::Bright => Self::bright(),
        }
    }

    /// Colour of an alert level.
    pub fn level(&self, level: AlertLevel) -> Color32 {
        match level {
            AlertLevel::Caution => self.caution,
            AlertLevel::Warning => self.warning,
            AlertLevel::Alarm => self.alarm,
        }
    }

    /// Text colour that reads on a fill of the given alert colour.
    pub fn on_level(&self, level: AlertLevel) -> Color32 {
        if level == AlertLevel::Alarm { Color32::WHITE } else { Color32::BLACK }
    }

    /// Colour of an optional alert level: the enhanced colour when `None`.
    pub fn level_or_enhanced(&self, level: Option<AlertLevel>) -> Color32 {
        level.map_or(self.enhanced, |l| self.level(l))
    }

    /// egui visuals of this palette: flat, no shadows, text in the regular colour.
    pub fn visuals(&self) -> Visuals {
        let mut v = if self.dark { Visuals::dark() } else { Visuals::light() };
        v.dark_mode = self.dark;
        v.override_text_color = Some(self.regular);
        v.panel_fill = self.background;
        v.window_fill = self.surface;
        v.window_stroke = Stroke::new(1.0, self.frame);
        v.window_shadow = egui::Shadow::NONE;
        v.popup_shadow = egui::Shadow::NONE;
        v.faint_bg_color = self.surface;
        v.extreme_bg_color = self.background;
        v.code_bg_color = self.surface;
        v.hyperlink_color = self.enhanced;
        v.warn_fg_color = self.warning;
        v.error_fg_color = self.alarm;
        v.selection.bg_fill = mix(self.surface, self.enhanced, 0.35);
        v.selection.stroke = Stroke::new(1.0, self.enhanced);

        let idle = mix(self.surface, self.regular, 0.10);
        let hover = mix(self.surface, self.regular, 0.20);
        let active = mix(self.surface, self.enhanced, 0.35);
        let w = &mut v.widgets;
        w.noninteractive.bg_fill = self.surface;
        w.noninteractive.weak_bg_fill = self.surface;
        w.noninteractive.bg_stroke = Stroke::new(1.0, self.frame);
        w.noninteractive.fg_stroke = Stroke::new(1.0, self.regular);
        w.inactive.bg_fill = idle;
        w.inactive.weak_bg_fill = idle;
        w.inactive.bg_stroke = Stroke::new(1.0, self.frame);
        w.inactive.fg_stroke = Stroke::new(1.0, self.regular);
        w.hovered.bg_fill = hover;
        w.hovered.weak_bg_fill = hover;
        w.hovered.bg_stroke = Stroke::new(1.0, self.dim);
        w.hovered.fg_stroke = Stroke::new(1.5, self.regular);
        w.active.bg_fill = active;
        w.active.weak_bg_fill = active;
        w.active.bg_stroke = Stroke::new(1.0, self.enhanced);
        w.active.fg_stroke = Stroke::new(2.0, self.regular);
        w.open.bg_fill = hover;
        w.open.weak_bg_fill = hover;
        w.open.bg_stroke = Stroke::new(1.0, self.dim);
        w.open.fg_stroke = Stroke::new(1.0, self.regular);
        v
    }

    /// Makes this palette the context's theme and visuals (cheap to call every frame: it only
    /// writes when something differs).
    pub fn apply(&self, ctx: &egui::Context) {
        let theme = if self.dark { egui::Theme::Dark } else { egui::Theme::Light };
        let visuals = self.visuals();
        if ctx.theme() != theme {
            ctx.set_theme(theme);
        }
        if ctx.style_of(theme).visuals != visuals {
            ctx.set_visuals_of(theme, visuals);
        }
    }
}

impl Default for Palette {
    fn default() -> Self {
        Self::night()
    }
}
