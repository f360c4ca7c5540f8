//! Mean second-order wave drift forces on a hull (the project's environment reference §3.4):
//! `F̄ⱼ = 2ρg ∫ S(ω) Dⱼ(ω, β) dω`, with `Dⱼ = Fⱼ / (ρ g ζ_a²)` [m]; over the sea's components
//! (`aᵢ² = 2 S(ωᵢ) Δω`) `F̄ⱼ = Σ ρ g aᵢ² Dⱼ(ωᵢ, μᵢ)`.
//!
//! Coefficients: the zero-speed pressure-integration drift of the MSS WAMIT tanker (L 246 m,
//! B 46 m, T 10 m; `HYDRO/vessels_wamit/tanker/tanker.out`), beam-sea sway and head-sea surge
//! against the period, as the reference tabulates them. For another hull they are Froude-scaled by
//! its length [A]: `D(ω) = (L/L₀) D₀(ω √(L/L₀))` (drift coefficients have the dimension of a
//! length, and frequencies scale as 1/√L); a tug is not a tanker, but its drift is small next to
//! its thrust (reference §3.4) and this gives its order. Between the head and beam values the
//! force follows the waves' direction of travel μ relative to the heading: `X = |Dₓ(ω)| cos μ`,
//! `Y = |D_y(ω)| sin μ` (the drift pushes the hull along with the waves) [A]; no yaw moment (the
//! table has none) [A]. Below the table's shortest period the shortest value holds (towards the
//! wall limit; WAMIT's values there are mesh-limited); above its longest the coefficient decays as
//! (T_max/T)⁴ [A]. Forward speed raises the head-sea added resistance: these zero-speed values
//! are a floor.

use super::field::WaveComponent;
use crate::units::{GRAVITY, RHO_SEA_WATER};

/// Length of the tanker the coefficients are for [m].
pub const WAMIT_TANKER_LENGTH_M: f64 = 246.0;

/// Beam-sea sway drift of the WAMIT tanker: (period [s], D_y [m]).
const BEAM_SWAY: [(f64, f64); 9] =
    [(4.96, 83.0), (5.95, 90.0), (7.16, 96.0), (7.86, 99.0), (8.63, 94.0), (9.49, 65.0), (10.44, 31.0), (11.48, 23.0), (13.9, 4.0)];
/// Head-sea surge drift of the WAMIT tanker, as a magnitude: (period [s], |D_x| [m]).
const HEAD_SURGE: [(f64, f64); 5] = [(4.96, 5.3), (7.16, 8.2), (8.63, 11.2), (10.44, 8.6), (13.9, 1.7)];

/// A table's coefficient at period `t_s`, linear between its points.
fn coefficient(table: &[(f64, f64)], t_s: f64) -> f64 {
    let (first, last) = (table[0], table[table.len() - 1]);
    if t_s <= first.0 {
        return first.1;
    }
    if t_s >= last.0 {
        return last.1 * (last.0 / t_s).powi(4);
    }
    let k = table.windows(2).position(|w| t_s < w[1].0).unwrap_or(table.len() - 2);
    let ((t0, d0), (t1, d1)) = (table[k], table[k + 1]);
    d0 + (d1 - d0) * (t_s - t0) / (t1 - t0)
}

/// The mean drift force on a hull of length `length_m` heading `heading_rad` in the components
/// `components`, body axes: (X, Y) [N].
pub fn mean_drift_n(components: &[WaveComponent], length_m: f64, heading_rad: f64) -> (f64, f64) {
    let scale = length_m / WAMIT_TANKER_LENGTH_M;
    let (mut x, mut y) = (0.0, 0.0);
    for c in components {
        // The tanker's period that is this hull's at ω (Froude scaling).
        let t0 = std::f64::consts::TAU / (c.omega * scale.sqrt());
        let (s, co) = (c.direction - heading_rad).sin_cos();
        let rho_g_a2 = RHO_SEA_WATER * GRAVITY * c.amplitude_m * c.amplitude_m;
        x += rho_g_a2 * scale * coefficient(&HEAD_SURGE, t0) * co;
        y += rho_g_a2 * scale * coefficient(&BEAM_SWAY, t0) * s;
    }
    (x, y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::waves::{SpectrumKind, WaveConditions, WaveField};

    fn sea(from_deg: f64) -> WaveField {
        WaveField::new(&WaveConditions { from_deg, components: 400, ..WaveConditions::new(SpectrumKind::Jonswap, 2.0, 8.0) }).expect("sea")
    }

    /// The reference's sums for the WAMIT tanker at zero speed in Hs 2 m, Tp 8 s, JONSWAP γ 3.3:
    /// about 440 kN of beam-sea sway drift and 41 kN of head-sea surge drift (astern).
    #[test]
    fn the_wamit_tanker_drifts_as_the_reference_sums() {
        // Heading north: a sea from the east is on the beam (travelling west, to port).
        let (_, y) = mean_drift_n(sea(90.0).components(), WAMIT_TANKER_LENGTH_M, 0.0);
        assert!((y / -440e3 - 1.0).abs() < 0.1, "beam-sea sway drift {:.0} kN", y / 1e3);
        let (x, y_head) = mean_drift_n(sea(0.0).components(), WAMIT_TANKER_LENGTH_M, 0.0);
        assert!((x / -41e3 - 1.0).abs() < 0.1, "head-sea surge drift {:.0} kN", x / 1e3);
        assert!(y_head.abs() < 1e-6 * x.abs(), "no sway drift head on");
        // Mirror: from the west the same sway to starboard.
        let (_, y_west) = mean_drift_n(sea(270.0).components(), WAMIT_TANKER_LENGTH_M, 0.0);
        assert!((y_west + y).abs() < 1e-9 * y.abs(), "{y_west} against {y}");
    }

    #[test]
    fn a_table_interpolates_holds_and_decays() {
        assert_eq!(coefficient(&BEAM_SWAY, 7.86), 99.0);
        assert!((coefficient(&BEAM_SWAY, (7.86 + 8.63) / 2.0) - 96.5).abs() < 1e-9);
        assert_eq!(coefficient(&BEAM_SWAY, 2.0), 83.0);
        assert!((coefficient(&BEAM_SWAY, 27.8) - 4.0 / 16.0).abs() < 1e-12);
    }
}
