//! Day, dusk, night and bright palettes ([`Lighting`]): sky, sea, light, fog, and the colours of
//! vessel parts, lights, towline and overlays. The trainer picks the one of its console palette,
//! so the 3D view and the instruments are lit alike.
//!
//! Colours are written here in sRGB (as a designer picks them) and handed to the GPU in linear
//! light; the alpha channel of a vertex colour is its emissive fraction (1 = unlit).

use glam::DVec3;

#[cfg(test)]
use crate::frames::srgb_to_linear;
use crate::frames::srgb3_to_linear;
use crate::hull::{LightKind, Role};

/// The light of a scene, after the console palettes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Lighting {
    /// Daylight: blue sky, the sun high in the south-east.
    #[default]
    Day,
    /// Dusk: the sun just above the western horizon, a dim warm light, navigation lights on.
    Dusk,
    /// Night: dark sea and sky, moonlight, navigation lights and lit wheelhouse windows.
    Night,
    /// Bright sunlight: the day scene with stronger light.
    Bright,
}

impl Lighting {
    /// Navigation lights and wheelhouse windows are lit (dusk and night).
    pub fn lights_on(self) -> bool {
        matches!(self, Lighting::Dusk | Lighting::Night)
    }
}

/// Lighting and colours of one frame.
#[derive(Clone, Debug)]
pub(crate) struct Palette {
    /// Lights on, overlays made emissive (dusk and night).
    pub night: bool,
    /// Linear sky colour straight up.
    pub sky_zenith: [f32; 3],
    /// Linear sky colour at the horizon; also the fog colour.
    pub sky_horizon: [f32; 3],
    /// Linear colour of deep water.
    pub sea: [f32; 3],
    /// Direction towards the sun (or moon) in NED, unit.
    pub sun_dir_ned: DVec3,
    /// Linear sun colour.
    pub sun_colour: [f32; 3],
    /// Sun intensity multiplier.
    pub sun_intensity: f32,
    /// Linear ambient (sky) light.
    pub ambient: [f32; 3],
    /// Fog density (1/m) of `1 - exp(-(d·density)²)`.
    pub fog_density: f32,
    /// Slope of the ripple normals.
    pub ripple: f32,
}

fn sun_direction(azimuth_deg: f64, elevation_deg: f64) -> DVec3 {
    let (az, el) = (azimuth_deg.to_radians(), elevation_deg.to_radians());
    DVec3::new(el.cos() * az.cos(), el.cos() * az.sin(), -el.sin())
}

impl Palette {
    /// The palette of a frame lit as `lighting`.
    pub fn new(lighting: Lighting) -> Self {
        match lighting {
            Lighting::Night => Self::night(),
            Lighting::Dusk => Self::dusk(),
            Lighting::Day => Self::day(),
            Lighting::Bright => Self { sun_intensity: 1.15, ambient: [0.36, 0.39, 0.44], ..Self::day() },
        }
    }

    fn night() -> Self {
        Self {
            night: true,
            sky_zenith: srgb3_to_linear([0.012, 0.018, 0.04]),
            sky_horizon: srgb3_to_linear([0.06, 0.075, 0.11]),
            sea: srgb3_to_linear([0.01, 0.025, 0.045]),
            sun_dir_ned: sun_direction(225.0, 30.0),
            sun_colour: [0.55, 0.6, 0.75],
            sun_intensity: 0.10,
            ambient: [0.018, 0.022, 0.035],
            fog_density: 1.0 / 4000.0,
            ripple: 0.03,
        }
    }

    fn dusk() -> Self {
        Self {
            night: true,
            sky_zenith: srgb3_to_linear([0.07, 0.09, 0.19]),
            sky_horizon: srgb3_to_linear([0.42, 0.27, 0.22]),
            sea: srgb3_to_linear([0.02, 0.05, 0.08]),
            sun_dir_ned: sun_direction(260.0, 4.0),
            sun_colour: [1.0, 0.62, 0.38],
            sun_intensity: 0.35,
            ambient: [0.07, 0.065, 0.08],
            fog_density: 1.0 / 6000.0,
            ripple: 0.03,
        }
    }

    fn day() -> Self {
        Self {
            night: false,
            sky_zenith: srgb3_to_linear([0.28, 0.5, 0.84]),
            sky_horizon: srgb3_to_linear([0.78, 0.85, 0.92]),
            sea: srgb3_to_linear([0.04, 0.17, 0.27]),
            sun_dir_ned: sun_direction(135.0, 38.0),
            sun_colour: [1.0, 0.95, 0.86],
            sun_intensity: 1.0,
            ambient: [0.30, 0.33, 0.38],
            fog_density: 1.0 / 9000.0,
            ripple: 0.035,
        }
    }

    /// Linear colour + emissive fraction of a vessel part; `own` is the vessel's sRGB colour.
    pub fn role_colour(&self, role: Role, own: [f32; 3]) -> [f32; 4] {
        let lit = |c: [f32; 3]| {
            let l = srgb3_to_linear(c);
            [l[0], l[1], l[2], 0.0]
        };
        match role {
            Role::Topside | Role::Funnel => lit(own),
            Role::Antifouling => lit([0.56, 0.17, 0.14]),
            Role::Deck => lit([0.42, 0.49, 0.42]),
            Role::WorkDeck => lit([0.4, 0.41, 0.42]),
            Role::FunnelBody => lit([0.9, 0.88, 0.82]),
            Role::FunnelBand => lit([0.78, 0.12, 0.1]),
            Role::Bulwark => lit([0.78, 0.78, 0.76]),
            Role::Superstructure => lit([0.93, 0.93, 0.9]),
            Role::Windows if self.night => {
                let l = srgb3_to_linear([0.8, 0.66, 0.4]);
                [l[0], l[1], l[2], 0.5]
            }
            Role::Windows => lit([0.09, 0.12, 0.16]),
            Role::FunnelTop => lit([0.08, 0.08, 0.08]),
            Role::Fender => lit([0.07, 0.07, 0.07]),
            Role::Machinery => lit([0.46, 0.48, 0.52]),
            Role::Staple => lit([0.95, 0.78, 0.1]),
            Role::Mast => lit([0.8, 0.8, 0.78]),
        }
    }

    /// Linear colour of a navigation light (fully emissive).
    pub fn light_colour(&self, kind: LightKind) -> [f32; 4] {
        let c = match kind {
            LightKind::Masthead | LightKind::Stern => [1.0, 1.0, 0.92],
            LightKind::Port => [1.0, 0.08, 0.06],
            LightKind::Starboard => [0.1, 1.0, 0.35],
        };
        [c[0], c[1], c[2], 1.0]
    }

    /// Linear colour of an overlay (towline, arrow, track) given in sRGB, with its emissive
    /// fraction raised at night so it stays readable.
    pub fn overlay_colour(&self, srgb: [f32; 3], emissive_day: f32) -> [f32; 4] {
        let l = srgb3_to_linear(srgb);
        let e = if self.night { emissive_day.max(0.7) } else { emissive_day };
        [l[0], l[1], l[2], e]
    }
}

/// sRGB colour of a towline at a tension fraction of its MBL: green when slack, amber at half,
/// red at the breaking load (clamped to 0..=1; NaN reads as red).
pub fn tension_colour(fraction: f32) -> [f32; 3] {
    const GREEN: [f32; 3] = [0.15, 0.78, 0.25];
    const AMBER: [f32; 3] = [1.0, 0.66, 0.05];
    const RED: [f32; 3] = [0.92, 0.05, 0.08];
    let f = if fraction.is_nan() { 1.0 } else { fraction.clamp(0.0, 1.0) };
    let (a, b, t) = if f < 0.5 { (GREEN, AMBER, f / 0.5) } else { (AMBER, RED, (f - 0.5) / 0.5) };
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t]
}

/// Linear luminance of an sRGB colour.
#[cfg(test)]
fn luminance(srgb: [f32; 3]) -> f32 {
    0.2126 * srgb_to_linear(srgb[0]) + 0.7152 * srgb_to_linear(srgb[1]) + 0.0722 * srgb_to_linear(srgb[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tension_colour_runs_green_amber_red() {
        let g = tension_colour(0.0);
        let a = tension_colour(0.5);
        let r = tension_colour(1.0);
        assert!(g[1] > g[0] && g[1] > g[2]);
        assert!(a[0] > 0.9 && a[1] > 0.5 && a[2] < 0.2);
        assert!(r[0] > 0.8 && r[1] < 0.1);
        assert_eq!(tension_colour(2.0), r);
        assert_eq!(tension_colour(f32::NAN), r);
        assert!(luminance(g) > 0.0);
    }
}
