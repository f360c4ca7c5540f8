//! The model-based escort controller (`controller = "model_based"`): an AI tug that carries out
//! a pilot's order ([`TugOrder`]) by tracking the steady states of its own escort capability
//! (`capability.rs`: the direct polar on a speed grid reduced to its usable set-points, stable
//! and inside the heel and line margins).
//!
//! **Choice.** Every `choose_interval_s` the order becomes a target force in the plane (braking,
//! steering) from the table at the present speed (the highest grid speed at or below it):
//! - `steer F` / `brake F`: the set-point [`CapabilityTable::choose`] picks for `F`, its rpm
//!   trimmed by an integral loop on the measured line force so that the force on the ship
//!   settles at the order (`ṅ_trim = k_F·(F − F_meas)`, at most `max_rpm_trim`, `F_meas`
//!   low-passed over `force_filter_s`): the table's points are 5° and an rpm level apart, and
//!   it answers for a lower speed than the ship's;
//! - `arrest` (and `brake max`): the most braking whose steering is within `steering_band_t` of
//!   the steering the ship needs to hold her heading (and, with `k_track` > 0, her track):
//!   `S* = K_h·(e + T_d·r)` [t], `e = ψ − ψ_ref` in degrees, `ψ_ref = ψ₀ − clamp(k_track·y/L,
//!   ±10°)` with `y` the ship's distance to starboard of her track at the take-over, clamped to
//!   ±`max_hold_steering_t`;
//! - the demand point then **walks** in the force plane towards the target at `force_rate_t_s`,
//!   and the set-point tracked is the usable point nearest the walking demand: every change is
//!   a step between neighbouring stable equilibria, so the line stays loaded on the way (a
//!   direct jump from an indirect attitude swings the tug through the slack side and snatches
//!   the line).
//!
//! **Tracking.** The set-point's azimuth and rpm are the feed-forward, slewed at
//! `azimuth_rate_deg_s` and `rpm_rate_1_s`. Its relative heading ψ* is held by an integral trim
//! on the azimuth with the equilibrium's own slope (as the mimic's trim loop, `marching.rs`):
//! `δ̇_trim = ω_b·(ψ* − ψ_rel)/(∂ψ_eq/∂δ)`, the slope from the table's neighbouring point, plus
//! yaw-rate damping `c·K_r·(r_tug − r_ship)` with `c = sign(cos δ)` (the stern thrust's yaw
//! moment per unit azimuth changes sign between the indirect and the braking attitude). Guards:
//! above `tension_guard_fraction` of the SWL or `heel_guard_fraction` of the escort heel limit
//! the lever is cut back in proportion to the excess (`× (2 − ratio)`), so the line and the heel
//! stay inside their limits between choices.
//!
//! **Direct braking** (`direct`, and `brake`/`arrest` below the table's lowest speed, where the
//! hull gives no indirect force): the heading target turns at `heading_rate_deg_s` to the line
//! (bow on the ship's towing point), the units to 180°, with the heading hold
//! `δ = 180° − (K_ψ·(ψ_rel − ψ*) + K_r·r_rel)`; the lever is the direct lever, eased off below
//! `ease_off_speed_kn` so that the tug does not pull the stopped ship astern.
//!
//! **Stand-by**: units ahead, the bow turned towards the ship's wake by half the line's angle off
//! astern (at most 25°, so that a tug out on the quarter comes back astern instead of being
//! swept into the ship's side as she turns), the lever trimmed (integral) so that the line just
//! sits at `standby_chord_fraction` of the line's length (a PI law on the chord: a slack line
//! says only that the tug is too close, not by how much). **Stop**: units ahead at idle.
//!
//! All gains and thresholds are project choices [A], tuned on `escort_propulsion_failure_10kn`
//! and the order tests; they live in the scenario file. Limits: between grid speeds the table
//! answers for the lower one, so set-points are chosen from a slightly lower speed's capability
//! (the force loop and the guards make up the difference); the side does not change during an
//! order (a tug does not cross the ship's wake while loaded).

use super::capability::{CapabilityTable, Demand, SetPoint, Side};
use super::controller::{EscortInputs, EscortOutputs};
use super::order::{OrderMode, TugOrder};
use crate::units::{kn_to_m_s, n_to_tonnes, wrap_to_pi};

/// The model-based controller's order on taking over, its capability grid and its gains.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelBasedParams {
    /// The order carried out when the controller is switched on.
    pub order: TugOrder,
    /// Grid of ship speeds the capability is computed on [kn].
    pub speeds_kn: Vec<f64>,
    /// Gains and thresholds.
    pub gains: ModelBasedGains,
}

impl Default for ModelBasedParams {
    fn default() -> Self {
        Self {
            order: TugOrder::new(OrderMode::Arrest, Side::Port, None),
            speeds_kn: vec![5.0, 6.0, 7.0, 8.0, 9.0, 10.0],
            gains: ModelBasedGains::default(),
        }
    }
}

/// Gains and thresholds of the model-based controller (see the module doc for the laws).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelBasedGains {
    /// Fraction of the heel limit a usable set-point may use.
    pub heel_margin: f64,
    /// Fraction of the SWL a usable set-point may load the line to.
    pub tension_margin: f64,
    /// Interval between choices [s].
    pub choose_interval_s: f64,
    /// Rate at which the demand walks in the force plane [t/s].
    pub force_rate_t_s: f64,
    /// Largest azimuth change from one set-point of a walk to the next [deg].
    pub walk_azimuth_step_deg: f64,
    /// Feed-forward azimuth slew [deg/s].
    pub azimuth_rate_deg_s: f64,
    /// Feed-forward rpm slew [rpm/s].
    pub rpm_rate_1_s: f64,
    /// Trim-loop bandwidth ω_b [rad/s].
    pub trim_bandwidth_rad_s: f64,
    /// Largest trim [deg].
    pub trim_limit_deg: f64,
    /// Yaw-rate damping K_r [s].
    pub k_rate_s: f64,
    /// Heading-hold gain in direct braking K_ψ [rad/rad].
    pub k_heading: f64,
    /// Proportional heading gain about a set-point K_ψ,t [rad/rad] (the trim integrates the rest).
    pub k_heading_table: f64,
    /// Lever per radian of heading feedback (scaled by sin δ) [1/rad].
    pub k_lever_yaw: f64,
    /// Force loop gain k_F [rpm/(t·s)].
    pub k_force_rpm_t_s: f64,
    /// Largest rpm trim of the force loop [rpm].
    pub max_rpm_trim: f64,
    /// Low-pass of the measured force [s].
    pub force_filter_s: f64,
    /// Line guard, fraction of the SWL.
    pub tension_guard_fraction: f64,
    /// Heel guard, fraction of the escort heel limit.
    pub heel_guard_fraction: f64,
    /// Ship heading hold K_h [t/deg].
    pub k_ship_heading_t_deg: f64,
    /// Its derivative time T_d [s].
    pub ship_heading_td_s: f64,
    /// Track gain k_track [deg of heading per ship length of offset].
    pub k_track_deg: f64,
    /// Largest steering force the heading hold asks for [t].
    pub max_hold_steering_t: f64,
    /// Steering band of the arrest choice [t].
    pub steering_band_t: f64,
    /// Rate at which the heading target turns to the line in direct braking [deg/s].
    pub heading_rate_deg_s: f64,
    /// Lever in direct braking.
    pub direct_lever: f64,
    /// Azimuth rate while the units turn aft at idle [deg/s].
    pub turn_aft_rate_deg_s: f64,
    /// Braking force of the direct pull at which the tug yaws into its braking set-point [t].
    pub approach_braking_t: f64,
    /// Below this speed the direct pull eases off (to nothing at a third of it) [kn].
    pub ease_off_speed_kn: f64,
    /// Chord between the towing points held in stand-by, fraction of the line's length.
    pub standby_chord_fraction: f64,
    /// Bow towards the wake per unit of the line's angle off astern, in stand-by.
    pub standby_wake_gain: f64,
    /// Least lever in stand-by (the tug keeps steerage).
    pub standby_min_lever: f64,
    /// Lever rise rate [1/s] (lowered twice as fast).
    pub lever_rate_1_s: f64,
}

impl Default for ModelBasedGains {
    fn default() -> Self {
        Self {
            heel_margin: 0.9,
            tension_margin: 0.85,
            choose_interval_s: 1.0,
            force_rate_t_s: 2.0,
            walk_azimuth_step_deg: 10.0,
            azimuth_rate_deg_s: 3.0,
            rpm_rate_1_s: 5.0,
            trim_bandwidth_rad_s: 0.05,
            trim_limit_deg: 20.0,
            k_rate_s: 4.0,
            k_heading: 2.0,
            k_heading_table: 0.5,
            k_lever_yaw: 1.0,
            k_force_rpm_t_s: 0.1,
            max_rpm_trim: 30.0,
            force_filter_s: 10.0,
            tension_guard_fraction: 0.92,
            heel_guard_fraction: 0.92,
            k_ship_heading_t_deg: 5.0,
            ship_heading_td_s: 60.0,
            k_track_deg: 0.0,
            max_hold_steering_t: 60.0,
            steering_band_t: 10.0,
            heading_rate_deg_s: 1.0,
            direct_lever: 1.0,
            turn_aft_rate_deg_s: 10.0,
            approach_braking_t: 20.0,
            ease_off_speed_kn: 1.5,
            standby_chord_fraction: 0.97,
            standby_min_lever: 0.15,
            standby_wake_gain: 0.5,
            lever_rate_1_s: 0.05,
        }
    }
}

/// What the tug's engines need to turn an rpm set-point into a lever position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LeverMap {
    /// Engine idle speed [rad/s].
    pub idle_rad_s: f64,
    /// Engine rated speed [rad/s].
    pub rated_rad_s: f64,
    /// Gear ratio engine/propeller.
    pub gear_ratio: f64,
}

impl LeverMap {
    /// Propeller rpm the governor holds at `lever`.
    pub fn rpm(&self, lever: f64) -> f64 {
        (self.idle_rad_s + lever.clamp(0.0, 1.0) * (self.rated_rad_s - self.idle_rad_s)) / self.gear_ratio * 60.0 / std::f64::consts::TAU
    }

    /// Lever that gives `rpm` at the propeller through the governor.
    pub fn lever(&self, rpm: f64) -> f64 {
        ((rpm / 60.0 * std::f64::consts::TAU * self.gear_ratio - self.idle_rad_s) / (self.rated_rad_s - self.idle_rad_s)).clamp(0.0, 1.0)
    }
}

/// What the controller is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    /// Tracking a set-point of the table.
    Table,
    /// Direct braking along the line.
    Direct,
    /// Turning the units aft and taking up a direct pull before an indirect braking attitude.
    TurnAft,
    /// Stand-by astern.
    Standby,
    /// Units idle.
    Stop,
}

/// The model-based controller.
#[derive(Clone, Debug)]
pub struct ModelBasedController {
    /// Gains and thresholds.
    pub params: ModelBasedParams,
    /// On or off.
    pub enabled: bool,
    table: std::sync::Arc<super::pending::PendingTable>,
    levers: LeverMap,
    order: TugOrder,
    phase: Phase,
    since_choice_s: f64,
    /// Target and walking demand in the force plane (braking, steering) [t].
    target: (f64, f64),
    demand: (f64, f64),
    rpm_trim: f64,
    set_point: Option<SetPoint>,
    slope: f64,
    azimuth_ff_deg: f64,
    rpm_ff: f64,
    trim_rad: f64,
    heading_target_rad: f64,
    lever: f64,
    standby_lever: f64,
    measured: (f64, f64),
    /// Ship heading and position at the take-over (the heading and track the arrest holds).
    hold: Option<(f64, f64, f64)>,
    at_edge: bool,
    events: Vec<String>,
}

impl ModelBasedController {
    /// A controller on `table`, off until enabled.
    pub fn new(params: ModelBasedParams, table: std::sync::Arc<super::pending::PendingTable>, levers: LeverMap) -> Self {
        let order = params.order.clone();
        Self {
            params,
            enabled: false,
            table,
            levers,
            order,
            phase: Phase::Standby,
            since_choice_s: f64::INFINITY,
            target: (0.0, 0.0),
            demand: (0.0, 0.0),
            rpm_trim: 0.0,
            set_point: None,
            slope: -1.0,
            azimuth_ff_deg: 0.0,
            rpm_ff: 0.0,
            trim_rad: 0.0,
            heading_target_rad: 0.0,
            lever: 0.0,
            standby_lever: 0.0,
            measured: (0.0, 0.0),
            hold: None,
            at_edge: false,
            events: Vec::new(),
        }
    }

    /// The capability table the controller works from.
    pub fn table(&self) -> &CapabilityTable {
        self.table.get()
    }

    /// Starts from the present lever and azimuth (no jump when the controller takes over), on
    /// the last order (at first the scenario's).
    pub fn take_over(&mut self, lever: f64, azimuth_rad: f64) {
        self.lever = lever;
        self.standby_lever = lever;
        self.azimuth_ff_deg = azimuth_rad.to_degrees();
        self.rpm_ff = self.levers.rpm(lever);
        self.trim_rad = 0.0;
        self.hold = None;
        self.phase = Phase::Standby;
        self.since_choice_s = f64::INFINITY;
        self.events.push(format!("takes over: {}", self.order.text));
    }

    /// A new order: carried out from the next step.
    pub fn set_order(&mut self, order: TugOrder) {
        if self.enabled {
            self.events.push(format!("order: {}", order.text));
        }
        self.rpm_trim = 0.0;
        self.order = order;
        self.since_choice_s = f64::INFINITY;
        self.at_edge = false;
    }

    /// The order being carried out.
    pub fn order(&self) -> &TugOrder {
        &self.order
    }

    /// The set-point being tracked (none in direct braking, stand-by or stop).
    pub fn set_point(&self) -> Option<&SetPoint> {
        self.set_point.as_ref()
    }

    /// The set-point this controller would choose for its order at `speed_kn` (the order's force,
    /// or its edge when beyond; the most braking for `arrest`): the hint for a trainee given the
    /// order. `None` for stand-by, stop and direct braking, outside the table's speeds, or while
    /// the table is still being computed.
    pub fn hint(&self, speed_kn: f64) -> Option<SetPoint> {
        // A display never waits for the table.
        if !self.table.is_ready() {
            return None;
        }
        self.order.set_point(self.table.get(), speed_kn)
    }

    /// Messages for the event log since the last call.
    pub fn take_events(&mut self) -> Vec<String> {
        std::mem::take(&mut self.events)
    }

    /// One update over `dt`.
    pub fn update(&mut self, i: &EscortInputs, dt: f64) -> EscortOutputs {
        let speed_kn = i.ship_speed_m_s / kn_to_m_s(1.0);
        let a = (dt / self.params.gains.force_filter_s).min(1.0);
        let (b, s) = (n_to_tonnes(i.braking_n), n_to_tonnes(i.steering_n));
        self.measured = (self.measured.0 + a * (b - self.measured.0), self.measured.1 + a * (s - self.measured.1));
        let hold = *self.hold.get_or_insert((i.ship_heading_rad, i.ship_position_ne_m.0, i.ship_position_ne_m.1));
        self.since_choice_s += dt;
        if self.since_choice_s >= self.params.gains.choose_interval_s {
            self.choose(i, speed_kn, hold, self.since_choice_s.min(self.params.gains.choose_interval_s));
            self.since_choice_s = 0.0;
        }
        let psi_rel = wrap_to_pi(i.tug_heading_rad - i.ship_heading_rad);
        let rate_rel = i.tug_yaw_rate_rad_s - i.ship_yaw_rate_rad_s;
        let p = self.params.gains;
        let (azimuth_deg, lever) = match self.phase {
            Phase::Table => {
                let Some(sp) = self.set_point else { return self.idle(dt, 0.0) };
                self.azimuth_ff_deg = slew(self.azimuth_ff_deg, sp.azimuth_deg, p.azimuth_rate_deg_s * dt);
                self.rpm_ff = slew(self.rpm_ff, sp.propeller_rpm, p.rpm_rate_1_s * dt);
                let err = wrap_to_pi(sp.heading_rel_deg.to_radians() - psi_rel);
                let limit = p.trim_limit_deg.to_radians();
                self.trim_rad = (self.trim_rad + p.trim_bandwidth_rad_s * err / self.slope * dt).clamp(-limit, limit);
                // The yaw moment of the stern thrust changes with azimuth as cos δ and with thrust
                // as sin δ: near δ = 90° the heading is held with the lever.
                let (sd, cd) = self.azimuth_ff_deg.to_radians().sin_cos();
                let yaw = wrap_to_pi(psi_rel - sp.heading_rel_deg.to_radians()) * p.k_heading_table + p.k_rate_s * rate_rel;
                let az = self.azimuth_ff_deg.to_radians() + self.trim_rad + cd * yaw;
                (az.to_degrees(), self.levers.lever(self.rpm_ff + self.rpm_trim) + p.k_lever_yaw * sd * yaw)
            }
            Phase::Direct | Phase::TurnAft => {
                let bearing = wrap_to_pi(i.line_azimuth_rad - i.ship_heading_rad);
                let towards_ship = wrap_to_pi(bearing + std::f64::consts::PI);
                let step = p.heading_rate_deg_s.to_radians() * dt;
                self.heading_target_rad += wrap_to_pi(towards_ship - self.heading_target_rad).clamp(-step, step);
                let ff = if self.azimuth_ff_deg >= 0.0 { 180.0 } else { -180.0 };
                let rate = if self.phase == Phase::TurnAft { p.turn_aft_rate_deg_s } else { p.azimuth_rate_deg_s };
                self.azimuth_ff_deg = slew(self.azimuth_ff_deg, ff, rate * dt);
                let e = wrap_to_pi(psi_rel - self.heading_target_rad);
                let c = self.azimuth_ff_deg.to_radians().cos().signum();
                let az = self.azimuth_ff_deg.to_radians() + c * (p.k_heading * e + p.k_rate_s * rate_rel);
                let ease = ((speed_kn - p.ease_off_speed_kn / 3.0) / (p.ease_off_speed_kn * 2.0 / 3.0)).clamp(0.0, 1.0);
                // Thrust abeam while the units turn: idle.
                let turning = self.phase == Phase::TurnAft && self.azimuth_ff_deg.abs() < 150.0;
                (az.to_degrees(), if turning { 0.0 } else { p.direct_lever * ease })
            }
            Phase::Standby => {
                // Further out than the set chord: the tug is dropping back, more power; closer: less
                // (PI: 2 of lever per unit of chord error, integral 0.2 /s), never below the
                // lever that keeps steerage [A].
                let err = i.line_chord_over_length - p.standby_chord_fraction;
                self.standby_lever = (self.standby_lever + 0.2 * err * dt).clamp(p.standby_min_lever, 1.0);
                let lever = (self.standby_lever + 2.0 * err).clamp(p.standby_min_lever, 1.0);
                self.azimuth_ff_deg = slew(self.azimuth_ff_deg, 0.0, p.azimuth_rate_deg_s * dt);
                // Back to the position astern: the bow turned towards the ship's wake, by a fraction of the
                // line's angle off astern (at most 25°) [A].
                let off = wrap_to_pi(i.line_azimuth_rad - i.ship_heading_rad - std::f64::consts::PI);
                let towards_wake = (p.standby_wake_gain * off).clamp(-25f64.to_radians(), 25f64.to_radians());
                let az = self.azimuth_ff_deg.to_radians() + p.k_heading * (psi_rel - towards_wake) + p.k_rate_s * rate_rel;
                (az.to_degrees(), lever)
            }
            Phase::Stop => {
                self.azimuth_ff_deg = slew(self.azimuth_ff_deg, 0.0, p.azimuth_rate_deg_s * dt);
                (self.azimuth_ff_deg, 0.0)
            }
        };
        let mut lever = lever;
        let t_ratio = n_to_tonnes(i.tension_n) / (p.tension_guard_fraction * self.table.get().swl_t);
        if t_ratio > 1.0 {
            lever *= (2.0 - t_ratio).clamp(0.0, 1.0);
        }
        let h_ratio = i.tug_heel_rad.abs() / (p.heel_guard_fraction * i.heel_limit_rad);
        if h_ratio > 1.0 {
            lever *= (2.0 - h_ratio).clamp(0.0, 1.0);
        }
        let step = lever - self.lever;
        self.lever += step.clamp(-2.0 * p.lever_rate_1_s * dt, p.lever_rate_1_s * dt);
        EscortOutputs { azimuth_rad: wrap_to_pi(azimuth_deg.to_radians()), lever: self.lever, winch: None }
    }

    fn idle(&mut self, dt: f64, azimuth_deg: f64) -> EscortOutputs {
        self.lever = (self.lever - 2.0 * self.params.gains.lever_rate_1_s * dt).max(0.0);
        EscortOutputs { azimuth_rad: azimuth_deg.to_radians(), lever: self.lever, winch: None }
    }

    /// The target and the set-point for the order at the present speed.
    fn choose(&mut self, i: &EscortInputs, speed_kn: f64, hold: (f64, f64, f64), dt: f64) {
        let p = self.params.gains;
        let side = self.order.side;
        let lowest = self.table.get().speeds_kn().first().copied().unwrap_or(f64::INFINITY);
        let below = speed_kn < lowest;
        let phase = match self.order.mode {
            OrderMode::Stop => Phase::Stop,
            OrderMode::Standby => Phase::Standby,
            OrderMode::Direct => Phase::Direct,
            OrderMode::Brake | OrderMode::Arrest if below => Phase::Direct,
            // From stand-by the units turn aft at idle and the tug takes up a direct pull in
            // line before it yaws into the indirect braking attitude: the way there through the
            // steering attitudes (thrust abeam, δ ≈ 90°) swings the tug out of control.
            OrderMode::Brake | OrderMode::Arrest
                if matches!(self.phase, Phase::Standby | Phase::Stop | Phase::TurnAft)
                    && !(self.azimuth_ff_deg.abs() >= 175.0 && self.measured.0 >= p.approach_braking_t) =>
            {
                Phase::TurnAft
            }
            OrderMode::Steer | OrderMode::Indirect if below => Phase::Standby,
            _ => Phase::Table,
        };
        if phase != self.phase {
            if phase == Phase::TurnAft {
                self.heading_target_rad = wrap_to_pi(i.tug_heading_rad - i.ship_heading_rad);
                self.events.push(format!("{}: units aft, taking up a direct pull in line", self.order.text));
            }
            if phase == Phase::Direct {
                self.heading_target_rad = wrap_to_pi(i.tug_heading_rad - i.ship_heading_rad);
                self.events.push(format!("{}: direct braking at {speed_kn:.1} kn", self.order.text));
            }
            if phase == Phase::Table {
                // Walk from where the tug is now.
                self.demand = self.measured;
            }
            if phase == Phase::Standby && matches!(self.order.mode, OrderMode::Steer | OrderMode::Indirect) {
                self.events.push(format!("{}: no indirect capability below {lowest:.1} kn, standing by", self.order.text));
            }
            self.phase = phase;
        }
        if phase != Phase::Table {
            self.set_point = None;
            return;
        }
        let target = match self.order.mode {
            OrderMode::Steer | OrderMode::Indirect | OrderMode::Brake => {
                let ordered = if self.order.mode == OrderMode::Indirect { None } else { self.order.force_t };
                let measured = if self.order.mode == OrderMode::Brake { self.measured.0 } else { self.measured.1.abs() };
                if let Some(f) = ordered {
                    // Integrate only once the demand has arrived at the target (no wind-up on the way).
                    let arrived = (self.demand.0 - self.target.0).hypot(self.demand.1 - self.target.1) < 1.0;
                    if arrived && !self.at_edge {
                        self.rpm_trim = (self.rpm_trim + p.k_force_rpm_t_s * (f - measured) * dt).clamp(-p.max_rpm_trim, p.max_rpm_trim);
                    }
                }
                let demand = match self.order.mode {
                    OrderMode::Brake => Demand::Brake(ordered),
                    _ => Demand::Steer(ordered),
                };
                self.table.get().choose(speed_kn, side, demand).map(|c| {
                    let beyond = c.at_edge && ordered.is_some_and(|f| f > self.force_of(&c.point));
                    if beyond && !self.at_edge {
                        self.events.push(format!(
                            "{}: beyond the tug's usable capability at {:.0} kn, holding its edge ({:.0} t)",
                            self.order.text,
                            c.grid_speed_kn,
                            self.force_of(&c.point)
                        ));
                    }
                    self.at_edge = beyond;
                    c.point
                })
            }
            OrderMode::Arrest if p.k_ship_heading_t_deg == 0.0 => {
                // The ship's heading left free: the most braking, whatever its steering.
                self.table.get().choose(speed_kn, side, Demand::Brake(None)).map(|c| c.point)
            }
            _ => {
                // Arrest: the most braking with the steering that holds the ship's heading and track.
                let (psi0, n0, e0) = hold;
                let (dn, de) = (i.ship_position_ne_m.0 - n0, i.ship_position_ne_m.1 - e0);
                let cross = -dn * psi0.sin() + de * psi0.cos();
                let track = (p.k_track_deg * cross / self.table.get().ship_lpp_m.max(1.0)).clamp(-10.0, 10.0);
                let e = wrap_to_pi(i.ship_heading_rad - psi0).to_degrees() + track;
                let want = (p.k_ship_heading_t_deg * (e + p.ship_heading_td_s * i.ship_yaw_rate_rad_s.to_degrees()))
                    .clamp(-p.max_hold_steering_t, p.max_hold_steering_t);
                self.table.get().brake_steering(speed_kn, side, want, p.steering_band_t)
            }
        };
        let Some(target) = target else {
            self.set_point = None;
            return;
        };
        self.target = (target.braking_t, target.steering_t);
        let (db, ds) = (self.target.0 - self.demand.0, self.target.1 - self.demand.1);
        let d = db.hypot(ds);
        let step = p.force_rate_t_s * dt;
        self.demand = if d <= step { self.target } else { (self.demand.0 + db * step / d, self.demand.1 + ds * step / d) };
        let at = if self.demand == self.target
            && self.set_point.is_some_and(|sp| (sp.azimuth_deg - target.azimuth_deg).abs() <= p.walk_azimuth_step_deg)
        {
            Some(target)
        } else {
            self.table.get().nearest_step(speed_kn, side, self.demand.0, self.demand.1, self.azimuth_ff_deg, p.walk_azimuth_step_deg)
        };
        if let Some(sp) = at {
            let c = sp.azimuth_deg.to_radians().cos().signum();
            let slope = self.table.get().heading_slope(speed_kn, side, &sp).unwrap_or(-c);
            // A flat or wrong-signed slope would make the trim loop run away: keep its sign and
            // at least a third of the typical magnitude.
            self.slope = if slope * -c > 0.3 { slope } else { -c * 0.3_f64.max(slope.abs()) };
            self.set_point = Some(sp);
        }
    }

    fn force_of(&self, p: &SetPoint) -> f64 {
        if self.order.mode == OrderMode::Brake { p.braking_t } else { p.steering_t.abs() }
    }
}

/// Moves `from` towards `to` by at most `step`.
fn slew(from: f64, to: f64, step: f64) -> f64 {
    from + (to - from).clamp(-step, step)
}
