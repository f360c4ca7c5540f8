//! The ship's heading autopilot (what the pilot or the bridge team sets when the ship is under
//! command): a PD law on the heading error with the yaw rate as the derivative,
//!
//! ```text
//! δ_cmd = clamp(K_p·(ψ* − ψ − T_d·r), −δ_ap, +δ_ap)
//! ```
//! (the classical autopilot of Fossen (2011) "Handbook of Marine Craft Hydrodynamics and Motion
//! Control", §15.3, without its integral term: a steady yaw moment, a jammed tug pull, is left as
//! a steady heading error the officer of the watch sees). Gains [A]: K_p = 2 (2° of rudder per
//! degree of error), T_d = 40 s (about half the KVLCC2's first-order Nomoto time constant at
//! 10 kn), autopilot rudder limit 20° (autopilots do not use hard over). The order goes to the
//! steering gear, whose rate limit and lag then act as for a helm order; a jammed rudder ignores it.

use crate::units::wrap_to_pi;

/// Heading autopilot state and gains.
#[derive(Clone, Debug, PartialEq)]
pub struct HeadingAutopilot {
    /// Heading to hold [rad]; `None` when off.
    pub heading_rad: Option<f64>,
    /// Proportional gain K_p [rad of rudder per rad of error].
    pub k_p: f64,
    /// Derivative time T_d [s].
    pub t_d_s: f64,
    /// Largest rudder the autopilot orders [rad].
    pub limit_rad: f64,
}

impl Default for HeadingAutopilot {
    fn default() -> Self {
        Self { heading_rad: None, k_p: 2.0, t_d_s: 40.0, limit_rad: 20f64.to_radians() }
    }
}

impl HeadingAutopilot {
    /// The rudder order for heading `psi_rad` and yaw rate `r_rad_s`, when on.
    pub fn rudder_order_rad(&self, psi_rad: f64, r_rad_s: f64) -> Option<f64> {
        let target = self.heading_rad?;
        let e = wrap_to_pi(target - psi_rad);
        Some(crate::units::clamp(self.k_p * (e - self.t_d_s * r_rad_s), -self.limit_rad, self.limit_rad))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_order_opposes_the_error_and_the_swing_and_is_limited() {
        let mut ap = HeadingAutopilot::default();
        assert_eq!(ap.rudder_order_rad(0.0, 0.0), None);
        ap.heading_rad = Some(10f64.to_radians());
        // 2° of rudder per degree of error, to starboard for a target to starboard.
        let d = ap.rudder_order_rad(5f64.to_radians(), 0.0).expect("on");
        assert!((d.to_degrees() - 10.0).abs() < 1e-9);
        // Swinging towards the target at 0.125°/s cancels a 5° error (T_d = 40 s).
        let d = ap.rudder_order_rad(5f64.to_radians(), 0.125f64.to_radians()).expect("on");
        assert!(d.abs() < 1e-9);
        // Far off: the autopilot limit, and across north the short way round.
        assert!((ap.rudder_order_rad(-170f64.to_radians(), 0.0).expect("on") - ap.limit_rad).abs() < 1e-12);
        ap.heading_rad = Some(-175f64.to_radians());
        assert!(ap.rudder_order_rad(175f64.to_radians(), 0.0).expect("on") > 0.0);
    }
}
