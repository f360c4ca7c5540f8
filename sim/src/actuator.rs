//! First-order actuator with a rate limit, used for the tanker's steering gear (models.md §3.5)
//! and the ASD azimuth drives (models.md §5.7, paper §2.2.1 "first order actuating angular
//! velocity"):
//!
//! ```text
//! ẋ = sat( e / T , −r_max, +r_max ),   e = x_cmd − x   (or wrap_to_pi(x_cmd − x) for azimuths)
//! ```

/// Rate of a first-order, rate-limited actuator for a given error `error` (command − actual),
/// time constant `time_constant_s` and rate limit `max_rate` (same units per second).
pub fn rate_limited_lag(error: f64, time_constant_s: f64, max_rate: f64) -> f64 {
    crate::units::clamp(error / time_constant_s, -max_rate, max_rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturates_far_from_the_set_point_and_is_linear_near_it() {
        assert_eq!(rate_limited_lag(10.0, 1.0, 2.0), 2.0);
        assert_eq!(rate_limited_lag(-10.0, 1.0, 2.0), -2.0);
        assert!((rate_limited_lag(0.5, 1.0, 2.0) - 0.5).abs() < 1e-15);
    }
}
