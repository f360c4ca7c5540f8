//! Towing winch on the tug (models.md 6.9): deployed length, line speed, brake, haul, render/recover,
//! overload protection and emergency release.
//!
//! Behaviour after Lloyd's Register Rules (July 2022) Pt 4 Ch 3 s9.2.2 (overload protection: pay out in
//! a controlled manner at the maximum design towline force), the IMO towing-equipment guidance s12
//! (brake holding appropriate to the MBL, s12.3; emergency release in all modes, s12.5) and the Markey
//! Render/Recover description (constant tension with a dead band). All numbers are project assumptions
//! \[A\] of models.md 6.9.
//!
//! # State
//!
//! L, the deployed unstretched length between the towing points (m), and the line speed
//! v_w = dL/dt (m/s, > 0 paying out), with |dv_w/dt| <= a_w and L_min <= L <= L_max (drum capacity).
//!
//! # Modes (models.md 6.9; "->" means "approach, subject to the acceleration limit a_w")
//!
//! ```text
//! BRAKE   : v_w -> 0 ; if T_B > F_brake: slip, v_w = min(v_slip,max, k_slip (T_B - F_brake))
//! PAYOUT  : v_w -> +v_cmd,  0 <= v_cmd <= v_out,max
//! HAUL    : v_w -> -v_cmd, allowed only while T_B < F_pull(|v_w|) = F_stall (1 - |v_w|/v_in,max);
//!           otherwise stall (v_w -> 0)
//! RENDER  : T_B > T_set + dT : v_w -> +min(v_r,max,   K_r   (T_B - T_set - dT))   render
//!           T_B < T_set - dT : v_w -> -min(v_rec,max, K_rec (T_set - dT - T_B))   recover
//!           otherwise        : v_w -> 0
//! OVERLOAD PROTECTION: in any mode, if T_B >= T_design, switch to RENDER with T_set = T_design
//! EMERGENCY RELEASE  : line force -> 0 for both bodies
//! ```
//!
//! Implementation choices \[A\]:
//!
//! * The haul rule is applied in its continuous form: the haul speed target is
//!   min(v_cmd, v_in,max (1 - T_B/F_stall)), i.e. the winch slides along its pull curve
//!   T_B = F_pull(|v_w|) instead of toggling between haul and stall every step (the limit of the
//!   switching rule as dt -> 0). At T_B >= F_stall the drum stalls (target 0).
//! * Overload protection renders at T_design with dead band `overload_dead_band` but never recovers
//!   line on its own: it is left when T_B < T_design - overload_dead_band, and the commanded mode
//!   takes over again. It can be disabled (`overload_protection = false`), e.g. to test the brake.
//! * A failed brake holds `brake_failed_fraction * F_brake` (default 0: any tension slips it).
//! * Emergency release latches: the owner of the line sets the line force on both bodies to zero
//!   while [`Winch::is_released`] is true; L and v_w freeze. [`Winch::reattach`] clears it.
//!
//! # Integration
//!
//! [`Winch::step`] is first-order explicit (semi-implicit Euler): v_w is moved towards its target by at
//! most a_w dt (the brake-slip speed is set directly), then L += v_w dt and L is clamped to
//! [L_min, L_max] (the speed is zeroed at a limit). The tension T_B is held over the step.

use thiserror::Error;

/// Winch parameters (SI: N, m, s). Defaults from models.md 6.9 via [`WinchParams::from_mbl`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinchParams {
    /// Minimum breaking load of the towline, MBL, N.
    pub mbl: f64,
    /// Maximum design towline force T_design = MBL/2.5, N (LR Pt 4 Ch 3 s9.2.1).
    pub design_tension: f64,
    /// Maximum pay-out speed v_out,max, m/s (default 1.0).
    pub max_pay_out_speed: f64,
    /// Maximum haul speed v_in,max, m/s (default 0.5).
    pub max_haul_speed: f64,
    /// Line acceleration limit a_w, m/s^2 (default 0.5).
    pub max_acceleration: f64,
    /// Brake holding load F_brake, N (default MBL, IMO s12.3).
    pub brake_holding: f64,
    /// Fraction of F_brake that a failed brake still holds (default 0).
    pub brake_failed_fraction: f64,
    /// Haul stall pull F_stall, N (default 0.3 MBL).
    pub stall_pull: f64,
    /// Default render set-point T_set, N (default 0.5 T_design).
    pub render_set_tension: f64,
    /// Default render dead band dT, N (default 0.05 T_set).
    pub render_dead_band: f64,
    /// Maximum render (pay-out) speed v_r,max, m/s (default 1.0).
    pub max_render_speed: f64,
    /// Maximum recover (haul) speed v_rec,max, m/s (default 0.5).
    pub max_recover_speed: f64,
    /// Render gain K_r, m/(N s) (default v_r,max/(0.2 T_set) with the default T_set).
    pub render_gain: f64,
    /// Recover gain K_rec, m/(N s) (default v_rec,max/(0.2 T_set) with the default T_set).
    pub recover_gain: f64,
    /// Maximum brake slip speed v_slip,max, m/s (default 2).
    pub max_slip_speed: f64,
    /// Brake slip gain k_slip, m/(N s) (default 2/MBL).
    pub slip_gain: f64,
    /// Whether overload protection is enabled (default true, LR s9.2.2).
    pub overload_protection: bool,
    /// Dead band of the overload-protection render, N (default 0.05 T_design).
    pub overload_dead_band: f64,
    /// Minimum deployed length L_min, m.
    pub min_length: f64,
    /// Maximum deployed length L_max (drum capacity), m.
    pub max_length: f64,
}

impl WinchParams {
    /// Defaults of models.md 6.9 for a towline of breaking load `mbl` (N), deployed between
    /// `min_length` and `max_length` (m).
    pub fn from_mbl(mbl: f64, min_length: f64, max_length: f64) -> Self {
        let design_tension = mbl / 2.5;
        let render_set_tension = 0.5 * design_tension;
        let max_render_speed = 1.0;
        let max_recover_speed = 0.5;
        WinchParams {
            mbl,
            design_tension,
            max_pay_out_speed: 1.0,
            max_haul_speed: 0.5,
            max_acceleration: 0.5,
            brake_holding: mbl,
            brake_failed_fraction: 0.0,
            stall_pull: 0.3 * mbl,
            render_set_tension,
            render_dead_band: 0.05 * render_set_tension,
            max_render_speed,
            max_recover_speed,
            render_gain: max_render_speed / (0.2 * render_set_tension),
            recover_gain: max_recover_speed / (0.2 * render_set_tension),
            max_slip_speed: 2.0,
            slip_gain: 2.0 / mbl,
            overload_protection: true,
            overload_dead_band: 0.05 * design_tension,
            min_length,
            max_length,
        }
    }

    /// Checks that every value is finite and in range.
    pub fn validate(&self) -> Result<(), WinchError> {
        let positive = [
            ("mbl", self.mbl),
            ("design_tension", self.design_tension),
            ("max_pay_out_speed", self.max_pay_out_speed),
            ("max_haul_speed", self.max_haul_speed),
            ("max_acceleration", self.max_acceleration),
            ("stall_pull", self.stall_pull),
            ("render_set_tension", self.render_set_tension),
            ("max_render_speed", self.max_render_speed),
            ("max_recover_speed", self.max_recover_speed),
            ("render_gain", self.render_gain),
            ("recover_gain", self.recover_gain),
            ("max_slip_speed", self.max_slip_speed),
            ("slip_gain", self.slip_gain),
            ("max_length", self.max_length),
        ];
        for (field, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(WinchError::Parameter { field, value, expected: "finite and > 0" });
            }
        }
        let non_negative = [
            ("brake_holding", self.brake_holding),
            ("render_dead_band", self.render_dead_band),
            ("overload_dead_band", self.overload_dead_band),
            ("min_length", self.min_length),
        ];
        for (field, value) in non_negative {
            if !(value.is_finite() && value >= 0.0) {
                return Err(WinchError::Parameter { field, value, expected: "finite and >= 0" });
            }
        }
        if !(0.0..=1.0).contains(&self.brake_failed_fraction) {
            return Err(WinchError::Parameter { field: "brake_failed_fraction", value: self.brake_failed_fraction, expected: "in [0, 1]" });
        }
        if self.min_length > self.max_length {
            return Err(WinchError::Parameter { field: "min_length", value: self.min_length, expected: "<= max_length" });
        }
        Ok(())
    }
}

/// Invalid winch parameters or state.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum WinchError {
    /// A parameter is out of range.
    #[error("winch parameter `{field}` must be {expected}, got {value}")]
    Parameter {
        /// Name of the parameter.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        expected: &'static str,
    },
    /// The initial deployed length is outside [L_min, L_max].
    #[error("winch length {value} m is outside [{min}, {max}] m")]
    Length {
        /// Requested length, m.
        value: f64,
        /// L_min, m.
        min: f64,
        /// L_max, m.
        max: f64,
    },
}

/// Operator command (models.md 6.9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WinchCommand {
    /// Pay out at `speed_m_s` (clamped to [0, v_out,max]).
    PayOut {
        /// Commanded pay-out speed, m/s.
        speed_m_s: f64,
    },
    /// Heave in (haul) at `speed_m_s` (clamped to [0, v_in,max]), limited by the pull curve.
    HeaveIn {
        /// Commanded haul speed, m/s.
        speed_m_s: f64,
    },
    /// Brake on.
    Hold,
    /// Automatic constant tension (render/recover) at `set_tension_n` with dead band `dead_band_n`.
    Render {
        /// Set-point T_set, N.
        set_tension_n: f64,
        /// Dead band dT, N.
        dead_band_n: f64,
    },
    /// Emergency release: the line force goes to zero for both bodies (IMO s12.5).
    EmergencyRelease,
}

/// Effective operating mode (after overload protection and release).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WinchMode {
    /// Brake on (possibly slipping).
    Brake,
    /// Paying out under power.
    PayOut,
    /// Hauling in (possibly stalled).
    HeaveIn,
    /// Render/recover, either commanded or by overload protection.
    Render,
    /// Line released.
    Released,
}

/// What the render controller is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RenderState {
    /// Tension inside the dead band: holding.
    Holding,
    /// Tension above the band: paying out.
    Rendering,
    /// Tension below the band: hauling in.
    Recovering,
}

/// Transitions during one [`Winch::step`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct WinchEvents {
    /// The brake started slipping.
    pub brake_slip_started: bool,
    /// The brake stopped slipping.
    pub brake_slip_stopped: bool,
    /// Hauling stalled (T_B >= F_stall).
    pub haul_stalled: bool,
    /// Overload protection engaged (T_B >= T_design).
    pub overload_engaged: bool,
    /// Overload protection released.
    pub overload_cleared: bool,
    /// L reached L_min or L_max.
    pub length_limit_reached: bool,
    /// The line was released (first step after the command).
    pub released: bool,
    /// dt or the tension was not finite (or dt <= 0): the step was skipped.
    pub invalid_input: bool,
}

/// Towing winch: parameters and state.
#[derive(Clone, Debug, PartialEq)]
pub struct Winch {
    params: WinchParams,
    length: f64,
    speed: f64,
    command: WinchCommand,
    mode: WinchMode,
    render_state: Option<RenderState>,
    brake_failed: bool,
    slipping: bool,
    stalled: bool,
    overload_active: bool,
    released: bool,
    release_reported: bool,
    at_limit: bool,
}

impl Winch {
    /// New winch at rest with the brake on and `length` (m) deployed.
    pub fn new(params: WinchParams, length: f64) -> Result<Self, WinchError> {
        params.validate()?;
        if !(length.is_finite() && length >= params.min_length && length <= params.max_length) {
            return Err(WinchError::Length { value: length, min: params.min_length, max: params.max_length });
        }
        Ok(Winch {
            params,
            length,
            speed: 0.0,
            command: WinchCommand::Hold,
            mode: WinchMode::Brake,
            render_state: None,
            brake_failed: false,
            slipping: false,
            stalled: false,
            overload_active: false,
            released: false,
            release_reported: false,
            at_limit: false,
        })
    }

    /// Sets the operator command; it takes effect at the next [`Winch::step`].
    /// `EmergencyRelease` latches the release immediately.
    pub fn command(&mut self, command: WinchCommand) {
        if command == WinchCommand::EmergencyRelease {
            self.released = true;
            self.mode = WinchMode::Released;
            self.speed = 0.0;
        }
        self.command = command;
    }

    /// Brake failure fault: the brake holds only `brake_failed_fraction * F_brake`.
    pub fn fail_brake(&mut self) {
        self.brake_failed = true;
    }

    /// Restores the brake after [`Winch::fail_brake`].
    pub fn restore_brake(&mut self) {
        self.brake_failed = false;
    }

    /// Clears an emergency release (a new line is connected); the winch comes back with the brake on.
    pub fn reattach(&mut self) {
        self.released = false;
        self.release_reported = false;
        self.command = WinchCommand::Hold;
        self.mode = WinchMode::Brake;
        self.speed = 0.0;
    }

    /// [`Winch::reattach`] with `length` (m) deployed: the crew pays out to the length the new
    /// connection needs. Fails when the drum cannot hold it.
    pub fn reattach_at(&mut self, length: f64) -> Result<(), WinchError> {
        let p = &self.params;
        if !(length.is_finite() && length >= p.min_length && length <= p.max_length) {
            return Err(WinchError::Length { value: length, min: p.min_length, max: p.max_length });
        }
        self.length = length;
        self.reattach();
        Ok(())
    }

    /// Effective brake holding load, N.
    pub fn brake_holding(&self) -> f64 {
        if self.brake_failed { self.params.brake_holding * self.params.brake_failed_fraction } else { self.params.brake_holding }
    }

    /// Available pull F_pull(|v|) = F_stall (1 - |v|/v_in,max), N.
    pub fn pull_at(&self, speed: f64) -> f64 {
        self.params.stall_pull * (1.0 - speed.abs() / self.params.max_haul_speed)
    }

    /// Advances the winch by `dt` (s) with the line tension at the tug `tension_at_b_n` (N) held over
    /// the step. First-order explicit, see the module docs.
    pub fn step(&mut self, dt: f64, tension_at_b_n: f64) -> WinchEvents {
        let mut ev = WinchEvents::default();
        if !(dt.is_finite() && dt > 0.0 && tension_at_b_n.is_finite()) {
            ev.invalid_input = true;
            return ev;
        }
        if self.released {
            ev.released = !self.release_reported;
            self.release_reported = true;
            self.mode = WinchMode::Released;
            self.speed = 0.0;
            self.slipping = false;
            self.stalled = false;
            self.render_state = None;
            return ev;
        }
        let p = self.params;
        let t = tension_at_b_n.max(0.0);

        // Overload protection (LR s9.2.2).
        let was_overload = self.overload_active;
        if p.overload_protection && t >= p.design_tension {
            self.overload_active = true;
        } else if self.overload_active && (!p.overload_protection || t < p.design_tension - p.overload_dead_band) {
            self.overload_active = false;
        }
        ev.overload_engaged = self.overload_active && !was_overload;
        ev.overload_cleared = was_overload && !self.overload_active;

        let was_slipping = self.slipping;
        let was_stalled = self.stalled;
        self.slipping = false;
        self.stalled = false;
        self.render_state = None;

        // Target speed, or a speed imposed directly (brake slip).
        let mut direct = None;
        let target = if self.overload_active {
            self.mode = WinchMode::Render;
            let (rate, state) = self.render_target(t, p.design_tension, p.overload_dead_band, false);
            self.render_state = Some(state);
            rate
        } else {
            match self.command {
                WinchCommand::Hold | WinchCommand::EmergencyRelease => {
                    self.mode = WinchMode::Brake;
                    let holding = self.brake_holding();
                    if t > holding {
                        self.slipping = true;
                        direct = Some(p.max_slip_speed.min(p.slip_gain * (t - holding)));
                    }
                    0.0
                }
                WinchCommand::PayOut { speed_m_s } => {
                    self.mode = WinchMode::PayOut;
                    clamp_speed(speed_m_s, p.max_pay_out_speed)
                }
                WinchCommand::HeaveIn { speed_m_s } => {
                    self.mode = WinchMode::HeaveIn;
                    let cmd = clamp_speed(speed_m_s, p.max_haul_speed);
                    // Continuous form of "haul only while T_B < F_pull(|v_w|)".
                    let available = p.max_haul_speed * (1.0 - t / p.stall_pull);
                    if available <= 0.0 {
                        self.stalled = true;
                        0.0
                    } else {
                        -cmd.min(available)
                    }
                }
                WinchCommand::Render { set_tension_n, dead_band_n } => {
                    self.mode = WinchMode::Render;
                    let set = if set_tension_n.is_finite() { set_tension_n.max(0.0) } else { p.render_set_tension };
                    let band = if dead_band_n.is_finite() { dead_band_n.max(0.0) } else { p.render_dead_band };
                    let (rate, state) = self.render_target(t, set, band, true);
                    self.render_state = Some(state);
                    rate
                }
            }
        };
        ev.brake_slip_started = self.slipping && !was_slipping;
        ev.brake_slip_stopped = was_slipping && !self.slipping;
        ev.haul_stalled = self.stalled && !was_stalled;

        self.speed = match direct {
            Some(v) => v,
            None => {
                let dv_max = p.max_acceleration * dt;
                self.speed + crate::units::clamp(target - self.speed, -dv_max, dv_max)
            }
        };
        let new_length = self.length + self.speed * dt;
        let clamped = crate::units::clamp(new_length, p.min_length, p.max_length);
        let at_limit = clamped != new_length;
        if at_limit {
            self.speed = 0.0;
        }
        ev.length_limit_reached = at_limit && !self.at_limit;
        self.at_limit = at_limit;
        self.length = clamped;
        ev
    }

    /// Render/recover speed target for tension `t`, set-point `set` and dead band `band`.
    fn render_target(&self, t: f64, set: f64, band: f64, recover: bool) -> (f64, RenderState) {
        let p = &self.params;
        if t > set + band {
            (p.max_render_speed.min(p.render_gain * (t - set - band)), RenderState::Rendering)
        } else if recover && t < set - band {
            (-p.max_recover_speed.min(p.recover_gain * (set - band - t)), RenderState::Recovering)
        } else {
            (0.0, RenderState::Holding)
        }
    }

    /// Parameters.
    pub fn params(&self) -> &WinchParams {
        &self.params
    }

    /// Deployed unstretched length L ("line out"), m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Line speed v_w = dL/dt, m/s (> 0 paying out).
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Effective mode (after overload protection and release).
    pub fn mode(&self) -> WinchMode {
        self.mode
    }

    /// Last operator command.
    pub fn current_command(&self) -> WinchCommand {
        self.command
    }

    /// Render controller state when in render mode.
    pub fn render_state(&self) -> Option<RenderState> {
        self.render_state
    }

    /// Whether the brake is on.
    pub fn brake_engaged(&self) -> bool {
        self.mode == WinchMode::Brake
    }

    /// Whether the brake is slipping.
    pub fn brake_slipping(&self) -> bool {
        self.slipping
    }

    /// Whether the brake-failure fault is active.
    pub fn brake_failed(&self) -> bool {
        self.brake_failed
    }

    /// Whether hauling is stalled.
    pub fn is_stalled(&self) -> bool {
        self.stalled
    }

    /// Whether overload protection is active.
    pub fn overload_protection_active(&self) -> bool {
        self.overload_active
    }

    /// Whether the line has been released: the line force on both bodies must be zero.
    pub fn is_released(&self) -> bool {
        self.released
    }

    /// Whether L is at L_min or L_max.
    pub fn at_length_limit(&self) -> bool {
        self.at_limit
    }
}

/// Clamps a commanded speed magnitude to [0, max]; NaN gives 0.
fn clamp_speed(v: f64, max: f64) -> f64 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, max) }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 80 mm HMPE (models.md 8.3).
    const MBL: f64 = 4.045e6;
    const EA: f64 = 2.265e8;
    const DT: f64 = 0.02;

    fn winch(length: f64) -> Winch {
        Winch::new(WinchParams::from_mbl(MBL, 20.0, 200.0), length).unwrap()
    }

    #[test]
    fn defaults_follow_the_table() {
        let p = WinchParams::from_mbl(MBL, 20.0, 200.0);
        assert!((p.design_tension - 1.618e6).abs() < 1.0);
        assert_eq!(p.brake_holding, MBL);
        assert!((p.stall_pull - 0.3 * MBL).abs() < 1e-6);
        assert!((p.render_set_tension - 0.5 * p.design_tension).abs() < 1e-6);
        assert!((p.render_dead_band - 0.05 * p.render_set_tension).abs() < 1e-6);
        assert!((p.render_gain - 1.0 / (0.2 * p.render_set_tension)).abs() < 1e-18);
        assert!((p.slip_gain - 2.0 / MBL).abs() < 1e-20);
        assert!(p.validate().is_ok());
        assert!(Winch::new(p, 10.0).is_err());
        assert!(Winch::new(WinchParams { mbl: f64::NAN, ..p }, 80.0).is_err());
    }

    #[test]
    fn pay_out_at_commanded_rate_after_acceleration() {
        let mut w = winch(80.0);
        w.command(WinchCommand::PayOut { speed_m_s: 0.8 });
        let mut prev_v = 0.0;
        let mut t = 0.0;
        // acceleration phase: 0.8 / 0.5 = 1.6 s
        while t < 2.0 - 1e-9 {
            w.step(DT, 2e5);
            assert!((w.speed() - prev_v).abs() <= 0.5 * DT + 1e-12, "acceleration limit");
            prev_v = w.speed();
            t += DT;
        }
        assert!((w.speed() - 0.8).abs() < 1e-12);
        let l0 = w.length();
        for _ in 0..250 {
            w.step(DT, 2e5);
        }
        assert!((w.length() - l0 - 0.8 * 5.0).abs() < 1e-9, "{}", w.length() - l0);
        assert_eq!(w.mode(), WinchMode::PayOut);
        // over-speed command is clamped to v_out,max
        w.command(WinchCommand::PayOut { speed_m_s: 3.0 });
        for _ in 0..200 {
            w.step(DT, 2e5);
        }
        assert!((w.speed() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn haul_stalls_above_pull_curve() {
        let p = WinchParams::from_mbl(MBL, 20.0, 200.0);
        // light load: the commanded speed
        let mut w = winch(100.0);
        w.command(WinchCommand::HeaveIn { speed_m_s: 0.3 });
        for _ in 0..200 {
            w.step(DT, 0.05 * MBL);
        }
        assert!((w.speed() + 0.3).abs() < 1e-12);
        // between: limited to the speed where T_B = F_pull(|v|)
        let t = 0.15 * MBL;
        w.command(WinchCommand::HeaveIn { speed_m_s: 0.5 });
        for _ in 0..200 {
            w.step(DT, t);
        }
        assert!((w.speed() + 0.25).abs() < 1e-12, "{}", w.speed());
        assert!((w.pull_at(w.speed()) - t).abs() < 1e-6);
        assert!(!w.is_stalled());
        // above F_stall: stall, the line stops
        let mut stalled = false;
        for _ in 0..100 {
            stalled |= w.step(DT, 0.35 * MBL).haul_stalled;
        }
        assert!(stalled && w.is_stalled());
        assert_eq!(w.speed(), 0.0);
        let l = w.length();
        for _ in 0..100 {
            w.step(DT, 0.35 * MBL);
        }
        assert_eq!(w.length(), l);
        assert!(0.35 * MBL < p.design_tension, "no overload in this test");
    }

    #[test]
    fn brake_slips_above_holding_load() {
        let p = WinchParams { overload_protection: false, ..WinchParams::from_mbl(MBL, 20.0, 200.0) };
        let mut w = Winch::new(p, 80.0).unwrap();
        w.step(DT, 0.9 * MBL);
        assert!(!w.brake_slipping() && w.speed() == 0.0);
        let ev = w.step(DT, 1.1 * MBL);
        assert!(ev.brake_slip_started && w.brake_slipping());
        // slip law: v = min(v_slip,max, k_slip (T - F_brake))
        assert!((w.speed() - 2.0 / MBL * 0.1 * MBL).abs() < 1e-12);
        let l = w.length();
        w.step(DT, 3.0 * MBL);
        assert!((w.speed() - 2.0).abs() < 1e-12, "capped at v_slip,max");
        assert!((w.length() - l - 2.0 * DT).abs() < 1e-12);
        let ev = w.step(DT, 0.5 * MBL);
        assert!(ev.brake_slip_stopped && !w.brake_slipping());
        assert!(w.speed() < 2.0 && w.speed() > 0.0, "decelerates at a_w");
    }

    #[test]
    fn failed_brake_slips_at_low_tension_and_restores() {
        let mut w = winch(80.0);
        w.fail_brake();
        assert!(w.brake_failed());
        w.step(DT, 0.1 * MBL);
        assert!(w.brake_slipping());
        assert!((w.speed() - 0.2).abs() < 1e-12);
        w.restore_brake();
        w.step(DT, 0.1 * MBL);
        assert!(!w.brake_slipping());
    }

    /// Toy line: T = k max(L_geom - L, 0) with k = EA/L.
    fn spring(l_geom: f64, l: f64) -> f64 {
        EA / l * (l_geom - l).max(0.0)
    }

    #[test]
    fn render_holds_tension_band_in_closed_loop() {
        let p = WinchParams::from_mbl(MBL, 20.0, 200.0);
        let (set, band) = (p.render_set_tension, p.render_dead_band);
        let l0 = 80.0;
        // tug surging: L_geom = l0 + stretch at T_set + 0.5 sin(0.3 t), peak rate 0.15 m/s
        let base = l0 + set * l0 / EA;
        let run = |cmd: WinchCommand| {
            let mut w = winch(l0);
            w.command(cmd);
            let mut t = 0.0;
            let mut tension = spring(base, l0);
            let (mut lo, mut hi) = (f64::MAX, f64::MIN);
            for k in 0..6000 {
                w.step(DT, tension);
                t += DT;
                tension = spring(base + 0.5 * (0.3 * t).sin(), w.length());
                if k > 1500 {
                    lo = lo.min(tension);
                    hi = hi.max(tension);
                }
            }
            (lo, hi)
        };
        let (lo, hi) = run(WinchCommand::Render { set_tension_n: set, dead_band_n: band });
        // tracking a 0.15 m/s surge needs T_B - (T_set + dT) = v/K: allow that plus 20 %
        let margin = 1.2 * (band + 0.15 / p.render_gain.min(p.recover_gain));
        assert!(lo > set - margin && hi < set + margin, "band [{lo}, {hi}] vs {set} +- {margin}");
        // the brake alone lets the tension swing far outside the band
        let (lo_b, hi_b) = run(WinchCommand::Hold);
        assert!(hi_b - lo_b > 5.0 * (hi - lo), "hold [{lo_b}, {hi_b}]");
    }

    #[test]
    fn overload_protection_renders_at_design_tension() {
        let p = WinchParams::from_mbl(MBL, 20.0, 200.0);
        let mut w = winch(80.0);
        let mut l_geom = 80.0;
        let mut tension = 0.0;
        let mut engaged = false;
        let mut t_max: f64 = 0.0;
        // tug pulls away at 0.4 m/s against the brake
        for _ in 0..3000 {
            engaged |= w.step(DT, tension).overload_engaged;
            l_geom += 0.4 * DT;
            tension = spring(l_geom, w.length());
            t_max = t_max.max(tension);
        }
        assert!(engaged && w.overload_protection_active());
        assert_eq!(w.mode(), WinchMode::Render);
        assert!(w.length() > 85.0, "paid out: {}", w.length());
        // pays out at the tug speed less the growth of the stretch, 0.4 (1 - T/EA)
        assert!((w.speed() - 0.4 * (1.0 - tension / EA)).abs() < 1e-4, "{} {tension}", w.speed());
        // overshoot while the line accelerates from rest to 0.4 m/s at a_w: k v^2/(2 a_w)
        let steady = p.design_tension + p.overload_dead_band + 0.4 / p.render_gain;
        let overshoot = EA / 80.0 * 0.4 * 0.4 / (2.0 * p.max_acceleration);
        assert!(t_max < steady + 1.1 * overshoot && t_max < 0.6 * p.mbl, "t_max {t_max} steady {steady}");
        assert!(tension > p.design_tension && tension < 1.01 * steady);
        // tug stops: the tension falls below the band, protection clears, the brake holds
        let mut cleared = false;
        for _ in 0..3000 {
            cleared |= w.step(DT, tension).overload_cleared;
            tension = spring(l_geom, w.length());
        }
        assert!(cleared && !w.overload_protection_active());
        assert_eq!(w.mode(), WinchMode::Brake);
        assert!(tension < p.design_tension && tension > 0.8 * p.design_tension);
        assert!(w.speed().abs() < 1e-12);
    }

    #[test]
    fn length_limits_respected() {
        let mut w = winch(195.0);
        w.command(WinchCommand::PayOut { speed_m_s: 1.0 });
        let mut hit = false;
        for _ in 0..2000 {
            hit |= w.step(DT, 1e5).length_limit_reached;
            assert!(w.length() <= 200.0);
        }
        assert!(hit && w.at_length_limit());
        assert_eq!(w.length(), 200.0);
        assert_eq!(w.speed(), 0.0);
        w.command(WinchCommand::HeaveIn { speed_m_s: 0.5 });
        for _ in 0..40000 {
            w.step(DT, 1e5);
            assert!(w.length() >= 20.0);
        }
        assert_eq!(w.length(), 20.0);
    }

    #[test]
    fn emergency_release_latches() {
        let mut w = winch(80.0);
        w.command(WinchCommand::PayOut { speed_m_s: 1.0 });
        w.step(DT, 1e5);
        w.command(WinchCommand::EmergencyRelease);
        assert!(w.is_released());
        let l = w.length();
        assert!(w.step(DT, 1e6).released);
        assert!(!w.step(DT, 1e6).released, "reported once");
        assert_eq!(w.mode(), WinchMode::Released);
        assert_eq!(w.length(), l);
        w.reattach();
        assert!(!w.is_released() && w.brake_engaged());
    }

    #[test]
    fn invalid_step_input_is_skipped() {
        let mut w = winch(80.0);
        let before = w.clone();
        assert!(w.step(f64::NAN, 1e5).invalid_input);
        assert!(w.step(DT, f64::NAN).invalid_input);
        assert!(w.step(-1.0, 1e5).invalid_input);
        assert_eq!(w, before);
    }
}
