//! The tug's escort controller for the full-DOF manoeuvre (models.md §7.2, option (b)): a
//! supervisory loop that does what the tug master does after the ship loses propulsion — moves to
//! the ship's quarter, holds an attitude that makes the hull work as a lifting body (indirect
//! steering), then, as the ship slows, turns to direct braking.
//!
//! Inner loop, heading hold (the thrust at the stern acts as the tug's rudder):
//! `δ = δ_ff + K_ψ·(ψ_rel − ψ*) + K_r·(r_tug − r_ship)`, clamped to [δ_min, δ_max], with
//! ψ_rel the tug's heading relative to the ship and ψ* the attitude target (negative: bow to
//! port of the ship's heading, tug on the ship's port quarter, steering the ship to starboard).
//! Outer loop: the line bearing from the ship's towing point is held at θ* by slowly trimming ψ*
//! (integral, `ψ̇* = K_θ·(|θ − 180°| − |θ* − 180°|)`, bounded).
//! Power: the lever follows the ship's speed (full power while the hull lift is worth it, then
//! reduced), and is cut back when the line passes `tension_limit_fraction`·T_design or the heel
//! passes `heel_limit_fraction` of the tug's escort limit.
//! Braking: below `braking_speed_kn` the tug turns its bow to the ship's towing point with the
//! units turned aft (δ_ff → 180°), idles until aligned, then takes up the pull slowly, the winch
//! in render/recover at 30 % of the line's design force so that slack is recovered and snatch
//! loads are rendered; once the pull is established the winch goes back on the brake (the line
//! keeps its length), and the pull eases off as the ship stops.
//! Transition (`braking_transition_s` > 0): instead of turning the units aft at once and idling
//! until aligned, the heading target, the feed-forward azimuth (from `azimuth_ff_deg` to 180°) and
//! its range move linearly from the indirect ones to the braking ones over that time, with the
//! lever held at `braking_transition_lever_fraction` of `low_speed_lever`, so the line stays
//! loaded: the immediate change lets the tug's bow swing in towards the ship, the line slackens
//! and is then snatched (294 t, 73 % of MBL, in `escort_propulsion_failure_10kn`; 382 t in the
//! exercise scenario) where a 30 s change keeps the largest tension at the indirect phase's
//! 125 t. 0 keeps the immediate change (the baseline the scenario files of the seed paper's
//! manoeuvre use).
//! Ship heading hold (a steering failure, `k_ship_heading` > 0) in place of the bearing loop:
//! effort `u = clamp(K_h·e / ψ_lim, 0, 1)` with `e = s·(ψ_ship − ψ_hold + T_d·r_ship)` the ship's
//! swing towards the side the tug works against (with `T_d` of yaw-rate lead) and
//! `ψ_lim = heading_deg + 20°`; the attitude target is `ψ* = s·u·ψ_lim` and the lever schedule is
//! scaled by `f_min + (1 − f_min)·u` (`ship_heading_min_lever_fraction`), so that the tug eases
//! off as the ship comes back instead of steering her past her heading.
//! All gains and thresholds are project choices [A], tuned on the default escort set-up; they
//! live in the scenario file.

use crate::units::{kn_to_m_s, wrap_to_pi};

/// Parameters of the escort controller (angles in degrees where the name says so).
#[derive(Clone, Debug, PartialEq)]
pub struct EscortControllerParams {
    /// Side of the ship the tug works: −1 port quarter (steers the ship to starboard), +1 starboard.
    pub side: f64,
    /// Attitude target: tug heading relative to the ship, magnitude [deg].
    pub heading_deg: f64,
    /// Line bearing from astern the outer loop holds, magnitude [deg].
    pub bearing_deg: f64,
    /// Feed-forward azimuth in indirect mode, magnitude [deg].
    pub azimuth_ff_deg: f64,
    /// Heading-hold gain K_ψ [rad/rad].
    pub k_heading: f64,
    /// Yaw-rate gain K_r [s].
    pub k_rate_s: f64,
    /// Bearing trim gain K_θ [1/s].
    pub k_bearing_1_s: f64,
    /// Azimuth range in indirect mode, magnitudes [deg].
    pub azimuth_range_deg: (f64, f64),
    /// Ship speed at and above which full power is used [kn].
    pub full_power_speed_kn: f64,
    /// Largest lever (power) used in indirect mode.
    pub max_lever: f64,
    /// Rate at which the lever is raised [1/s] (lowered twice as fast).
    pub lever_rate_1_s: f64,
    /// Lever at the braking speed.
    pub low_speed_lever: f64,
    /// Ship speed below which the tug brakes directly [kn].
    pub braking_speed_kn: f64,
    /// Lever reduction starts at this fraction of the line's design force.
    pub tension_limit_fraction: f64,
    /// Lever reduction starts at this fraction of the tug's escort heel limit.
    pub heel_limit_fraction: f64,
    /// Ship heading hold (a steering failure): gain from the ship's heading error to the tug's
    /// attitude target [rad/rad]; 0 = off (the outer loop holds the line bearing instead).
    pub k_ship_heading: f64,
    /// Derivative time of the ship heading hold [s].
    pub ship_heading_td_s: f64,
    /// Heading hold: the fraction of the scheduled lever used with no effort (the ship on or
    /// past her heading); the lever grows linearly to the full schedule at full effort.
    pub ship_heading_min_lever_fraction: f64,
    /// Time over which the tug changes from its indirect attitude to direct braking [s]: the
    /// heading target, the feed-forward azimuth and its range move linearly from the indirect
    /// ones to the braking ones (0: at once, the units idling until aligned).
    pub braking_transition_s: f64,
    /// Lever during that change, as a fraction of `low_speed_lever` (the line kept loaded).
    pub braking_transition_lever_fraction: f64,
}

impl Default for EscortControllerParams {
    fn default() -> Self {
        Self {
            side: -1.0,
            heading_deg: 30.0,
            bearing_deg: 60.0,
            azimuth_ff_deg: 60.0,
            k_heading: 2.0,
            k_rate_s: 8.0,
            k_bearing_1_s: 0.002,
            azimuth_range_deg: (10.0, 120.0),
            full_power_speed_kn: 7.0,
            max_lever: 0.85,
            lever_rate_1_s: 0.05,
            low_speed_lever: 0.5,
            braking_speed_kn: 3.0,
            tension_limit_fraction: 0.85,
            heel_limit_fraction: 0.8,
            k_ship_heading: 0.0,
            ship_heading_td_s: 60.0,
            ship_heading_min_lever_fraction: 1.0,
            braking_transition_s: 0.0,
            braking_transition_lever_fraction: 0.0,
        }
    }
}

/// What the controller sees each step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EscortInputs {
    /// Ship speed over ground [m/s].
    pub ship_speed_m_s: f64,
    /// Ship heading [rad].
    pub ship_heading_rad: f64,
    /// Ship yaw rate [rad/s].
    pub ship_yaw_rate_rad_s: f64,
    /// Tug heading [rad].
    pub tug_heading_rad: f64,
    /// Tug yaw rate [rad/s].
    pub tug_yaw_rate_rad_s: f64,
    /// Tug heel [rad].
    pub tug_heel_rad: f64,
    /// Azimuth of the line from the ship's towing point, NED [rad].
    pub line_azimuth_rad: f64,
    /// Largest line tension [N].
    pub tension_n: f64,
    /// The line's design force [N].
    pub design_force_n: f64,
    /// The tug's escort heel limit [rad].
    pub heel_limit_rad: f64,
    /// Ship position north, east [m].
    pub ship_position_ne_m: (f64, f64),
    /// The line's force on the ship across her, to starboard (the steering force) [N].
    pub steering_n: f64,
    /// The line's force on the ship along her, aft (the braking force) [N].
    pub braking_n: f64,
    /// Chord between the towing points over the line's unstretched length.
    pub line_chord_over_length: f64,
}

/// What the winch should do, on a change of mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WinchRequest {
    /// Brake on (indirect mode: the line length is held).
    Hold,
    /// Render/recover around a set tension [N] with a dead band [N] (direct braking: slack is
    /// recovered and snatch loads are rendered instead of taken by the line).
    Render {
        /// Set tension [N].
        set_n: f64,
        /// Dead band [N].
        band_n: f64,
    },
}

/// Commands for both units (and the winch on a change of mode).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EscortOutputs {
    /// Azimuth for both units [rad].
    pub azimuth_rad: f64,
    /// Throttle lever 0 … 1.
    pub lever: f64,
    /// Winch request when the mode changes.
    pub winch: Option<WinchRequest>,
}

/// Controller state.
#[derive(Clone, Debug, PartialEq)]
pub struct EscortController {
    /// Parameters.
    pub params: EscortControllerParams,
    /// On or off.
    pub enabled: bool,
    heading_target_rad: f64,
    lever: f64,
    braking_aligned: bool,
    was_braking: bool,
    pull_established: bool,
    /// Time since braking began, and the attitude and feed-forward it began from.
    braking_elapsed_s: f64,
    braking_from: (f64, f64),
    /// The ship heading the heading hold keeps (set when the controller takes over) [rad].
    ship_heading_hold_rad: Option<f64>,
}

impl EscortController {
    /// A controller, off until enabled.
    pub fn new(params: EscortControllerParams) -> Self {
        let h = params.side * params.heading_deg.to_radians();
        Self {
            params,
            enabled: false,
            heading_target_rad: h,
            lever: 0.0,
            braking_aligned: false,
            was_braking: false,
            pull_established: false,
            braking_elapsed_s: 0.0,
            braking_from: (0.0, 0.0),
            ship_heading_hold_rad: None,
        }
    }

    /// Starts from the current lever position (no jump when the controller takes over).
    pub fn take_over(&mut self, lever: f64) {
        self.lever = lever;
        self.ship_heading_hold_rad = None;
        self.heading_target_rad = self.params.side * self.params.heading_deg.to_radians();
    }

    /// Current attitude target ψ* [rad] (relative to the ship).
    pub fn heading_target_rad(&self) -> f64 {
        self.heading_target_rad
    }

    /// One update over `dt`.
    pub fn update(&mut self, i: &EscortInputs, dt: f64) -> EscortOutputs {
        let p = &self.params;
        let s = p.side;
        let speed_kn = i.ship_speed_m_s / kn_to_m_s(1.0);
        let psi_rel = wrap_to_pi(i.tug_heading_rad - i.ship_heading_rad);
        let bearing = wrap_to_pi(i.line_azimuth_rad - i.ship_heading_rad);
        // Angle of the line from right astern, positive towards the working side.
        let off_astern = -s * wrap_to_pi(bearing - std::f64::consts::PI);
        let braking = speed_kn < p.braking_speed_kn;
        // The heading hold's effort 0 … 1 (none: not holding the ship's heading).
        let mut hold_effort = None;
        let indirect_range = (p.azimuth_range_deg.0.to_radians(), p.azimuth_range_deg.1.to_radians());
        let (target_heading, ff, range) = if braking {
            // Direct braking: bow towards the ship's towing point (the line leaves the bow
            // staple straight ahead), units turned aft pulling along the line.
            let towards_ship = wrap_to_pi(bearing + std::f64::consts::PI);
            let (pi, braking_range) = (std::f64::consts::PI, (120f64.to_radians(), 240f64.to_radians()));
            if !self.was_braking {
                self.braking_elapsed_s = 0.0;
                self.braking_from = (psi_rel, p.azimuth_ff_deg.to_radians());
            }
            self.braking_elapsed_s += dt;
            let f = if p.braking_transition_s > 0.0 { (self.braking_elapsed_s / p.braking_transition_s).min(1.0) } else { 1.0 };
            let (h0, ff0) = self.braking_from;
            let lerp = |a: f64, b: f64| a + f * (b - a);
            (
                wrap_to_pi(h0 + f * wrap_to_pi(towards_ship - h0)),
                lerp(ff0, pi),
                (lerp(indirect_range.0, braking_range.0), lerp(indirect_range.1, braking_range.1)),
            )
        } else if p.k_ship_heading > 0.0 {
            // Ship heading hold: the tug's yaw (and with it the hull's lift, the steering force)
            // grows with the ship's swing towards the side the tug works against.
            let hold = *self.ship_heading_hold_rad.get_or_insert(i.ship_heading_rad);
            let e = s * (wrap_to_pi(i.ship_heading_rad - hold) + p.ship_heading_td_s * i.ship_yaw_rate_rad_s);
            let limit = (p.heading_deg + 20.0).to_radians();
            let effort = crate::units::clamp(p.k_ship_heading * e / limit, 0.0, 1.0);
            hold_effort = Some(effort);
            self.heading_target_rad = s * effort * limit;
            (
                self.heading_target_rad,
                p.azimuth_ff_deg.to_radians(),
                (p.azimuth_range_deg.0.to_radians(), p.azimuth_range_deg.1.to_radians()),
            )
        } else {
            let err = p.bearing_deg.to_radians() - off_astern;
            // Yawing the tug further into the flow (ψ* further towards the working side) brings
            // the line closer to astern; less yaw lets the hull carry the tug further out.
            self.heading_target_rad = crate::units::clamp(
                self.heading_target_rad - s * p.k_bearing_1_s * err * dt,
                -(p.heading_deg + 20.0).to_radians(),
                (p.heading_deg + 20.0).to_radians(),
            );
            (
                self.heading_target_rad,
                p.azimuth_ff_deg.to_radians(),
                (p.azimuth_range_deg.0.to_radians(), p.azimuth_range_deg.1.to_radians()),
            )
        };
        let rate_rel = i.tug_yaw_rate_rad_s - i.ship_yaw_rate_rad_s;
        // With the tug on the port quarter (s = −1) the azimuth is positive (thrust to starboard).
        // The yaw moment of the stern thrust per unit azimuth goes as cos δ: its sign flips
        // between the indirect (δ < 90°) and the braking (δ ≈ 180°) attitude.
        let effectiveness = ff.cos().signum();
        let delta_mag = -s * effectiveness * (p.k_heading * wrap_to_pi(psi_rel - target_heading) + p.k_rate_s * rate_rel);
        let azimuth = -s * crate::units::clamp(ff + delta_mag, range.0, range.1);
        // Power schedule and limits.
        let frac = ((speed_kn - p.braking_speed_kn) / (p.full_power_speed_kn - p.braking_speed_kn)).clamp(0.0, 1.0);
        let mut lever = if braking {
            // Ease off as the ship stops, so the tug does not pull it astern.
            p.low_speed_lever * ((speed_kn - 0.3) / 1.2).clamp(0.0, 1.0)
        } else {
            p.low_speed_lever + (p.max_lever - p.low_speed_lever) * frac
        };
        if let Some(u) = hold_effort {
            // The power follows the effort too: with the ship swinging back the tug eases off
            // instead of steering her past the heading (the attitude alone keeps a side force).
            lever *= p.ship_heading_min_lever_fraction + (1.0 - p.ship_heading_min_lever_fraction) * u;
        }
        let t_ratio = i.tension_n / (p.tension_limit_fraction * i.design_force_n);
        if t_ratio > 1.0 {
            lever *= (2.0 - t_ratio).clamp(0.0, 1.0);
        }
        let h_ratio = i.tug_heel_rad.abs() / (p.heel_limit_fraction * i.heel_limit_rad);
        if h_ratio > 1.0 {
            lever *= (2.0 - h_ratio).clamp(0.0, 1.0);
        }
        // Turning from the indirect attitude to braking slackens the line: the units idle until
        // the tug lies in line with the ship with its thrust aft, so the line is not snatched.
        let mut lever_rate = p.lever_rate_1_s;
        if braking {
            let aligned = wrap_to_pi(psi_rel - target_heading).abs() < 20f64.to_radians()
                && (wrap_to_pi(azimuth).abs() - std::f64::consts::PI).abs() < 25f64.to_radians();
            self.braking_aligned |= aligned;
            let turning = p.braking_transition_s > 0.0 && self.braking_elapsed_s < p.braking_transition_s;
            if turning {
                lever = p.low_speed_lever * p.braking_transition_lever_fraction;
            } else if !self.braking_aligned {
                lever = 0.0;
            } else {
                // Take up the pull gently (the line must not be snatched).
                lever_rate = 0.01;
            }
        } else {
            self.braking_aligned = false;
        }
        // The lever is raised at most `lever_rate` per second and lowered at twice that (a tug
        // master does not slam the throttles open, but eases off quickly).
        let step = lever - self.lever;
        self.lever += crate::units::clamp(step, -2.0 * lever_rate * dt, lever_rate * dt);
        // The winch renders and recovers while the tug turns and takes up the pull (slack
        // recovered, snatch loads rendered); once the pull is established it goes back on the
        // brake, so that the line is not hove in as the pull eases off with the ship's speed.
        let established = braking && self.braking_aligned && lever > 0.2 && (lever - self.lever).abs() < 0.02;
        let winch = match (braking, self.was_braking) {
            (true, false) => Some(WinchRequest::Render { set_n: 0.3 * i.design_force_n, band_n: 0.05 * i.design_force_n }),
            (false, true) => Some(WinchRequest::Hold),
            (true, true) if established && !self.pull_established => Some(WinchRequest::Hold),
            _ => None,
        };
        self.pull_established = braking && (self.pull_established || established);
        self.was_braking = braking;
        EscortOutputs { azimuth_rad: azimuth, lever: self.lever, winch }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A ship at `speed_kn` heading north, the tug in line with her, the line right astern.
    fn inputs(speed_kn: f64) -> EscortInputs {
        EscortInputs {
            ship_speed_m_s: kn_to_m_s(speed_kn),
            ship_heading_rad: 0.0,
            ship_yaw_rate_rad_s: 0.0,
            tug_heading_rad: 0.0,
            tug_yaw_rate_rad_s: 0.0,
            tug_heel_rad: 0.0,
            line_azimuth_rad: std::f64::consts::PI,
            tension_n: 1.0e5,
            design_force_n: 1.6e6,
            heel_limit_rad: 15f64.to_radians(),
            ship_position_ne_m: (0.0, 0.0),
            steering_n: 0.0,
            braking_n: 1.0e5,
            line_chord_over_length: 0.99,
        }
    }

    /// Feedback off, so that the azimuth is the feed-forward (clamped to its range).
    fn controller(transition_s: f64) -> EscortController {
        let params = EscortControllerParams {
            k_heading: 0.0,
            k_rate_s: 0.0,
            braking_transition_s: transition_s,
            braking_transition_lever_fraction: 0.3,
            ..Default::default()
        };
        let mut c = EscortController::new(params);
        c.enabled = true;
        c.take_over(0.5);
        c
    }

    #[test]
    fn the_change_to_direct_braking_sweeps_the_units_over_the_transition() {
        let dt = 0.02;
        let mut c = controller(30.0);
        let ff = c.params.azimuth_ff_deg;
        assert!((c.update(&inputs(5.0), dt).azimuth_rad.abs().to_degrees() - ff).abs() < 1e-9, "indirect: the feed-forward");
        let mut at = Vec::new();
        for k in 1..=2000 {
            let out = c.update(&inputs(2.0), dt);
            at.push((k as f64 * dt, out.azimuth_rad.abs().to_degrees(), out.lever));
        }
        let az = |t: f64| at.iter().find(|(s, _, _)| (*s - t).abs() < 0.5 * dt).map(|a| a.1).expect("sample");
        // Linear from the indirect feed-forward to 180° over 30 s, never a jump.
        assert!((az(15.0) - (ff + 180.0) / 2.0).abs() < 0.2, "{}", az(15.0));
        assert!((az(30.0) - 180.0).abs() < 1e-6);
        assert!(at.windows(2).all(|w| (w[1].1 - w[0].1).abs() <= (180.0 - ff) * dt / 30.0 + 1e-9), "the sweep is continuous");
        // Meanwhile the lever is held at the transition's fraction of the low-speed lever.
        let p = &c.params;
        assert!(
            at.iter()
                .filter(|a| a.0 > 20.0 && a.0 < 30.0)
                .all(|a| (a.2 - p.low_speed_lever * p.braking_transition_lever_fraction).abs() < 1e-9)
        );
    }

    #[test]
    fn without_a_transition_the_units_turn_aft_at_once() {
        let mut c = controller(0.0);
        c.update(&inputs(5.0), 0.02);
        let out = c.update(&inputs(2.0), 0.02);
        assert!((out.azimuth_rad.abs() - std::f64::consts::PI).abs() < 1e-9);
    }
}
