//! Physical constants and the unit conversions used at the edges of the model.
//!
//! Everything inside the simulator is SI (m, kg, s, N, N·m, rad). Sailor's units (knots,
//! tonnes-force, degrees, rpm) appear only when reading files and writing outputs.
//! Constants follow models.md §1.1 (all tagged [A] there: sea water at 15 °C).

/// Sea-water density [kg/m³] (models.md §1.1, [A]).
pub const RHO_SEA_WATER: f64 = 1025.0;
/// Air density [kg/m³] (models.md §1.1, [A]).
pub const RHO_AIR: f64 = 1.225;
/// Gravitational acceleration [m/s²] used by the hydrodynamic models (models.md §1.1, [A]).
pub const GRAVITY: f64 = 9.81;
/// Standard gravity [m/s²], used only for the tonne-force conversion.
pub const STANDARD_GRAVITY: f64 = 9.806_65;
/// Kinematic viscosity of sea water at 15 °C [m²/s] (models.md §1.1, [A]).
pub const NU_SEA_WATER: f64 = 1.19e-6;
/// One knot in m/s (1852 m per hour).
pub const KNOT: f64 = 1852.0 / 3600.0;
/// One tonne-force in newtons (9.80665 kN).
pub const TONNE_FORCE: f64 = 1000.0 * STANDARD_GRAVITY;
/// One full turn [rad].
pub const TAU: f64 = std::f64::consts::TAU;

/// Knots to metres per second.
pub fn kn_to_m_s(kn: f64) -> f64 {
    kn * KNOT
}

/// Metres per second to knots.
pub fn m_s_to_kn(m_s: f64) -> f64 {
    m_s / KNOT
}

/// Newtons to tonnes-force.
pub fn n_to_tonnes(n: f64) -> f64 {
    n / TONNE_FORCE
}

/// Revolutions per minute to revolutions per second.
pub fn rpm_to_rps(rpm: f64) -> f64 {
    rpm / 60.0
}

/// Revolutions per second to revolutions per minute.
pub fn rps_to_rpm(rps: f64) -> f64 {
    rps * 60.0
}

/// `x` limited to [lo, hi] without ever panicking: NaN in, or an empty range (lo > hi, a
/// bound NaN), gives NaN out, which the world's state check turns into a `SimError` (the
/// standard `f64::clamp` panics on those).
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() || lo.is_nan() || hi.is_nan() || lo > hi { f64::NAN } else { x.max(lo).min(hi) }
}

/// Wraps an angle to (−π, π].
pub fn wrap_to_pi(angle_rad: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut a = angle_rad % two_pi;
    if a <= -std::f64::consts::PI {
        a += two_pi;
    } else if a > std::f64::consts::PI {
        a -= two_pi;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_round_trip() {
        assert!((m_s_to_kn(kn_to_m_s(10.0)) - 10.0).abs() < 1e-12);
        assert!((kn_to_m_s(10.0) - 5.144_444).abs() < 1e-6);
        assert!((n_to_tonnes(9806.65) - 1.0).abs() < 1e-12);
        assert!((rps_to_rpm(rpm_to_rps(1800.0)) - 1800.0).abs() < 1e-9);
    }

    #[test]
    fn wrap_stays_in_half_open_interval() {
        use std::f64::consts::PI;
        for k in -20..=20 {
            let a = f64::from(k) * 0.7;
            let w = wrap_to_pi(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            assert!(((a - w) / std::f64::consts::TAU).fract().abs() < 1e-9 || ((a - w) / std::f64::consts::TAU).fract().abs() > 1.0 - 1e-9);
        }
        assert!((wrap_to_pi(-PI) - PI).abs() < 1e-15);
        assert!((wrap_to_pi(3.0 * PI) - PI).abs() < 1e-12);
    }
}
