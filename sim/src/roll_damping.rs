//! Roll damping by the simplified Ikeda method.
//!
//! # Method
//!
//! Ikeda's component method (Ikeda, Himeno & Tanaka 1978, "A prediction method for ship roll damping",
//! Univ. of Osaka Prefecture, Dept. of Naval Architecture, Report 00405) splits the equivalent linear roll
//! damping of a hull into friction, wave, eddy, bilge-keel and (at forward speed) lift components. Kawahara,
//! Maekawa & Ikeda replaced the strip integrations by regression formulas in the principal particulars
//! ("A simple prediction formula of roll damping of conventional cargo ships on the basis of Ikeda's method
//! and its limitation", Proc. STAB 2009, and J. Shipping and Ocean Engineering 2, 2012; Fortran
//! `Roll_Damping.for`, Osaka Prefecture University, 2009-07-08). This module is a port of the Python translation of that Fortran in
//! `rolldecay-estimators` 0.6.0 (M. Alexandersson, MIT licence), `rolldecayestimators/simplified_ikeda.py`
//! (`calculate_roll_damping` with `alternative_bilge_keel=False`) with the speed terms of
//! `rolldecayestimators/ikeda_speed.py` (`hull_lift`, `Bw`, `B_W_speed_correction_factor_ikeda`).
//! The regression coefficients were transcribed mechanically from that source.
//!
//! All components are nondimensional, `B^ = B44 / (rho * nabla * B^2) * sqrt(B / (2 g))` with
//! `nabla = L * B * d * C_b` and `g = 9.81 m/s^2`, and are equivalent linear dampings at the roll frequency
//! `omega` and roll amplitude `phi_a`; `omega^ = omega * sqrt(B / (2 g))`.
//!
//! * **Friction** (Kato 1958, as in Ikeda 1978):
//!   `B_F = 4/(3 pi) * rho * S_f * r_f^3 * phi_a * omega * C_f`, `C_f = 1.328 * (3.22 r_f^2 phi_a^2 / (T nu))^-0.5`,
//!   `S_f = L (1.75 d + C_b B)`, `r_f = d [(0.887 + 0.145 C_b)(1.7 + C_b B/d) - 2 OG/d] / pi`, `T = 2 pi / omega`.
//!   This equals Kato's laminar `0.787 rho S_f r_f^2 sqrt(omega nu)` and does not depend on `phi_a`.
//! * **Wave, zero speed**: `B^_W0 = A1/omega^ * exp(-A2 (ln omega^ - A3)^2 / 1.44)` with `A1, A2, A3` polynomials
//!   in `B/d`, `C_b`, `C_mid` and `1 - OG/d`.
//! * **Eddy, zero speed**: `B^_E0 = 4 omega^ phi_a / (3 pi C_b (B/d)^3) * C_R` with the regression `C_R`.
//! * **Bilge keels**: `B^_BK = A_BK * exp(B_BK1 + B_BK2 * C_mid^B_BK3) * omega^` (zero without bilge keels); it is
//!   nonlinear in `phi_a` (degrees in the regression).
//! * **Speed terms** (`U > 0`):
//!   * hull lift (Journee & Adegeest 2003, TU Delft report 1370):
//!     `B_L = rho/2 U L d k_N l_0 l_R (1 - 1.4 OG/l_R + 0.7 OG^2/(l_0 l_R))`, `l_0 = 0.3 d`, `l_R = 0.5 d`,
//!     `k_N = 2 pi d/L + K (4.1 B/L - 0.045)`, `K = 106 (C_mid - 0.91)^2 - 700 (C_mid - 0.91)^3`;
//!   * wave (Ikeda's speed correction): `B_W/B_W0 = 0.5 [A2 + 1 + (A2 - 1) tanh(20 tau - 6)
//!     + (2 A1 - A2 - 1) exp(-150 (tau - 0.25)^2)]`, `tau = omega U/g`, `zeta_d = omega^2 d/g`,
//!     `A1 = 1 + zeta_d^-1.2 exp(-2 zeta_d)`, `A2 = 0.5 + zeta_d^-1 exp(-2 zeta_d)`. As in the reference code the
//!     ratio is capped at [`IkedaInput::wave_speed_ratio_cap`] (default 12) and `B^_W` at speed is capped at
//!     [`IkedaInput::wave_damping_hat_cap`] (default 0.005); the second cap applies only at `U > 0`;
//!   * eddy: `B_E = B_E0 * K^2 / (1 + K^2)`, `K = 0.04 omega L / U` (Ikeda's forward-speed correction).
//!   * friction: no speed correction (none in the reference code).
//!
//!   The speed-dependent part is the least certain component for full hulls; [`IkedaInput::speed_terms_scale`]
//!   scales it: each component becomes `zero-speed value + s * (value at speed - zero-speed value)`, so `s = 1`
//!   is the reference method and `s = 0` the zero-speed damping.
//!
//! # Validity
//!
//! The regression was fitted for `C_b` 0.5-0.85, `B/d` 2.5-4.5, `OG/d` -1.5 to 0.2, `C_mid` 0.90-0.99,
//! bilge keel `b_BK/B` 0.01-0.06 and `l_BK/L` 0.05-0.4, and `omega^ <= 1.0`. Inputs outside these ranges are
//! evaluated anyway and reported in [`IkedaResult::warnings`] (the reference code raises instead), except
//! `C_mid`, which is clamped to 0.90-0.99 with a warning (models.md 3.8: KVLCC2's 0.995 becomes 0.99); the
//! clamped value is used everywhere, hull lift included. `OG` is the distance from the waterline down to the roll axis.
//!
//! # Use in the simulator
//!
//! [`fit_linear_quadratic`] turns two evaluations into `B44_eq(phi_a) = B1 + (8/(3 pi)) omega phi_a B2`, i.e. the
//! damping moment `K_damp(p) = -(B1 p + B2 |p| p)` ([`RollDamping::moment_n_m`]). [`RollDampingTable`] tabulates
//! `(B1, B2)` over forward speed for a constant-cost lookup in the time loop.

use std::f64::consts::PI;

use thiserror::Error;

/// Gravitational acceleration used by the method (m/s^2; the reference code's 9.81).
pub const GRAVITY_M_S2: f64 = 9.81;

/// Range of the midship coefficient the regression was fitted for; inputs are clamped to it.
pub const MIDSHIP_COEFFICIENT_RANGE: (f64, f64) = (0.90, 0.99);

/// Absolute tolerance of the validity-range checks (the reference code's 1e-6).
const RANGE_TOLERANCE: f64 = 1e-6;

/// `8 / (3 pi)`: equivalent-linearisation factor of a quadratic damping over one harmonic cycle.
const EQ_LIN_FACTOR: f64 = 8.0 / (3.0 * PI);

/// Error for inputs the method cannot evaluate. Each variant names the offending field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RollDampingError {
    /// An input is NaN or infinite.
    #[error("roll damping input `{field}` is not finite ({value})")]
    NonFinite {
        /// Field or argument name.
        field: &'static str,
        /// Offending value.
        value: f64,
    },
    /// An input that must be strictly positive is zero or negative.
    #[error("roll damping input `{field}` must be > 0 (got {value})")]
    NonPositive {
        /// Field or argument name.
        field: &'static str,
        /// Offending value.
        value: f64,
    },
    /// An input that must be zero or positive is negative.
    #[error("roll damping input `{field}` must be >= 0 (got {value})")]
    Negative {
        /// Field or argument name.
        field: &'static str,
        /// Offending value.
        value: f64,
    },
    /// The two roll amplitudes of a linear-quadratic fit are equal.
    #[error("roll amplitudes for the linear-quadratic fit must differ (both {phi_rad} rad)")]
    EqualAmplitudes {
        /// The common amplitude (rad).
        phi_rad: f64,
    },
    /// The speed list of a [`RollDampingTable`] is empty.
    #[error("roll damping table needs at least one speed")]
    EmptySpeedTable,
    /// The speed list of a [`RollDampingTable`] is not strictly increasing.
    #[error("roll damping table speeds must be strictly increasing (speeds_m_s[{index}] = {value})")]
    SpeedsNotIncreasing {
        /// Index of the first speed that is not larger than its predecessor.
        index: usize,
        /// Its value (m/s).
        value: f64,
    },
}

/// Inputs of the simplified Ikeda method (SI units, angles in radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkedaInput {
    /// Length between perpendiculars L (m).
    pub lpp_m: f64,
    /// Beam B (m).
    pub beam_m: f64,
    /// Draught d (m).
    pub draught_m: f64,
    /// Block coefficient C_b (-).
    pub block_coefficient: f64,
    /// Midship-section coefficient C_mid = A_M/(B d) (-); clamped to [`MIDSHIP_COEFFICIENT_RANGE`].
    pub midship_coefficient: f64,
    /// Distance OG from the waterline O to the roll axis G, positive DOWN (m).
    pub og_m: f64,
    /// Bilge-keel length (m); 0 for none.
    pub bilge_keel_length_m: f64,
    /// Bilge-keel height (breadth normal to the hull) (m); 0 for none.
    pub bilge_keel_height_m: f64,
    /// Forward speed U >= 0 (m/s).
    pub speed_m_s: f64,
    /// Water density, used only to dimensionalise the result (kg/m^3).
    pub rho_kg_m3: f64,
    /// Kinematic viscosity nu (m^2/s) (friction component).
    pub kinematic_viscosity_m2_s: f64,
    /// Cap on the wave-damping speed ratio B_W/B_W0 (-) (reference code: 12; `f64::INFINITY` disables it).
    pub wave_speed_ratio_cap: f64,
    /// Cap on the nondimensional wave damping at speed (-) (reference code: 0.005; `f64::INFINITY` disables it).
    pub wave_damping_hat_cap: f64,
    /// Scale on the speed-dependent part of every component (-) (1.0 = reference method, 0.0 = zero-speed values).
    pub speed_terms_scale: f64,
}

impl IkedaInput {
    /// Default water density (kg/m^3) (models.md 8.4).
    pub const DEFAULT_RHO_KG_M3: f64 = 1025.0;
    /// Default kinematic viscosity (m^2/s) (models.md 8.4; the reference code's default is 1.14e-6).
    pub const DEFAULT_KINEMATIC_VISCOSITY_M2_S: f64 = 1.19e-6;
    /// Default cap on B_W/B_W0 (-) (reference code).
    pub const DEFAULT_WAVE_SPEED_RATIO_CAP: f64 = 12.0;
    /// Default cap on the nondimensional wave damping at speed (-) (reference code).
    pub const DEFAULT_WAVE_DAMPING_HAT_CAP: f64 = 0.005;

    /// Bare hull at zero speed: no bilge keels, `rho` 1025 kg/m^3, `nu` 1.19e-6 m^2/s, reference caps (12, 0.005),
    /// speed-terms scale 1.0.
    ///
    /// `lpp_m`, `beam_m`, `draught_m` (m); `block_coefficient`, `midship_coefficient` (-); `og_m` (m), positive
    /// when the roll axis is below the waterline.
    #[must_use]
    pub fn new(lpp_m: f64, beam_m: f64, draught_m: f64, block_coefficient: f64, midship_coefficient: f64, og_m: f64) -> Self {
        Self {
            lpp_m,
            beam_m,
            draught_m,
            block_coefficient,
            midship_coefficient,
            og_m,
            bilge_keel_length_m: 0.0,
            bilge_keel_height_m: 0.0,
            speed_m_s: 0.0,
            rho_kg_m3: Self::DEFAULT_RHO_KG_M3,
            kinematic_viscosity_m2_s: Self::DEFAULT_KINEMATIC_VISCOSITY_M2_S,
            wave_speed_ratio_cap: Self::DEFAULT_WAVE_SPEED_RATIO_CAP,
            wave_damping_hat_cap: Self::DEFAULT_WAVE_DAMPING_HAT_CAP,
            speed_terms_scale: 1.0,
        }
    }

    /// Sets the bilge-keel length and height (m).
    #[must_use]
    pub fn with_bilge_keels(mut self, length_m: f64, height_m: f64) -> Self {
        self.bilge_keel_length_m = length_m;
        self.bilge_keel_height_m = height_m;
        self
    }

    /// Sets the forward speed (m/s).
    #[must_use]
    pub fn with_speed(mut self, speed_m_s: f64) -> Self {
        self.speed_m_s = speed_m_s;
        self
    }

    /// Sets the water density (kg/m^3) and kinematic viscosity (m^2/s).
    #[must_use]
    pub fn with_water(mut self, rho_kg_m3: f64, kinematic_viscosity_m2_s: f64) -> Self {
        self.rho_kg_m3 = rho_kg_m3;
        self.kinematic_viscosity_m2_s = kinematic_viscosity_m2_s;
        self
    }

    /// Sets the caps on B_W/B_W0 and on the nondimensional wave damping at speed (-).
    #[must_use]
    pub fn with_wave_caps(mut self, wave_speed_ratio_cap: f64, wave_damping_hat_cap: f64) -> Self {
        self.wave_speed_ratio_cap = wave_speed_ratio_cap;
        self.wave_damping_hat_cap = wave_damping_hat_cap;
        self
    }

    /// Sets the scale on the speed-dependent part (-).
    #[must_use]
    pub fn with_speed_terms_scale(mut self, speed_terms_scale: f64) -> Self {
        self.speed_terms_scale = speed_terms_scale;
        self
    }

    /// Displacement volume `nabla = L B d C_b` used by the method (m^3).
    #[must_use]
    pub fn displacement_m3(&self) -> f64 {
        self.lpp_m * self.beam_m * self.draught_m * self.block_coefficient
    }

    /// Factor from nondimensional to dimensional damping, `rho nabla B^2 / sqrt(B/(2g))` (N m s/rad).
    #[must_use]
    pub fn dimensional_factor_n_m_s(&self) -> f64 {
        self.rho_kg_m3 * self.displacement_m3() * self.beam_m * self.beam_m / (self.beam_m / (2.0 * GRAVITY_M_S2)).sqrt()
    }

    /// Checks that every field is finite and in its physical domain (not the regression's validity range).
    ///
    /// # Errors
    /// [`RollDampingError`] naming the first offending field.
    pub fn validate(&self) -> Result<(), RollDampingError> {
        positive("lpp_m", self.lpp_m)?;
        positive("beam_m", self.beam_m)?;
        positive("draught_m", self.draught_m)?;
        positive("block_coefficient", self.block_coefficient)?;
        positive("midship_coefficient", self.midship_coefficient)?;
        finite("og_m", self.og_m)?;
        non_negative("bilge_keel_length_m", self.bilge_keel_length_m)?;
        non_negative("bilge_keel_height_m", self.bilge_keel_height_m)?;
        non_negative("speed_m_s", self.speed_m_s)?;
        positive("rho_kg_m3", self.rho_kg_m3)?;
        positive("kinematic_viscosity_m2_s", self.kinematic_viscosity_m2_s)?;
        positive_or_infinite("wave_speed_ratio_cap", self.wave_speed_ratio_cap)?;
        positive_or_infinite("wave_damping_hat_cap", self.wave_damping_hat_cap)?;
        non_negative("speed_terms_scale", self.speed_terms_scale)?;
        Ok(())
    }
}

/// Result of [`simplified_ikeda`]: nondimensional components (see the module doc for the scaling), their sum and
/// the dimensional equivalent linear damping.
#[derive(Debug, Clone, PartialEq)]
pub struct IkedaResult {
    /// Total `B^_44 = B^_F + B^_W + B^_E + B^_BK + B^_L` (-).
    pub b44_hat: f64,
    /// Friction component (-).
    pub friction_hat: f64,
    /// Wave component (speed-corrected at `U > 0`) (-).
    pub wave_hat: f64,
    /// Eddy component (speed-corrected at `U > 0`) (-).
    pub eddy_hat: f64,
    /// Bilge-keel component (-).
    pub bilge_keel_hat: f64,
    /// Hull-lift component (zero at `U = 0`) (-).
    pub hull_lift_hat: f64,
    /// Dimensional equivalent linear roll damping `B44 = B^_44 rho nabla B^2 / sqrt(B/(2g))` (N m s/rad).
    pub b44_n_m_s: f64,
    /// Validity-range violations, clamps and caps that were applied (empty when all inputs are in range).
    pub warnings: Vec<String>,
}

/// Evaluates the simplified Ikeda roll damping at roll frequency `omega_rad_s` (rad/s) and roll amplitude
/// `roll_amplitude_rad` (rad).
///
/// # Errors
/// [`RollDampingError`] for non-finite or out-of-domain inputs (see [`IkedaInput::validate`]) and for a
/// non-positive frequency or amplitude. Inputs outside the regression's validity range only add warnings.
pub fn simplified_ikeda(input: &IkedaInput, omega_rad_s: f64, roll_amplitude_rad: f64) -> Result<IkedaResult, RollDampingError> {
    let (mut result, limits) = evaluate(input, omega_rad_s, roll_amplitude_rad)?;
    limits.describe(input, &mut result.warnings);
    Ok(result)
}

/// Speed-term limits applied in one evaluation. Like the validity warnings they do not depend on the roll
/// amplitude.
#[derive(Debug, Clone, Copy, Default)]
struct SpeedLimits {
    /// Uncapped `B_W/B_W0`, when the ratio cap bound.
    ratio_capped_from: Option<f64>,
    /// `B^_W` at speed before its cap, when that cap bound.
    hat_capped_from: Option<f64>,
    /// The scaled eddy damping came out negative and was set to 0.
    eddy_clamped: bool,
}

impl SpeedLimits {
    fn describe(&self, input: &IkedaInput, warnings: &mut Vec<String>) {
        let speed = input.speed_m_s;
        if let Some(ratio) = self.ratio_capped_from {
            warnings
                .push(format!("wave damping speed ratio B_W/B_W0 = {ratio} at U = {speed} m/s capped at {}", input.wave_speed_ratio_cap));
        }
        if let Some(hat) = self.hat_capped_from {
            warnings.push(format!("wave damping at U = {speed} m/s, B^_W = {hat}, capped at {}", input.wave_damping_hat_cap));
        }
        if self.eddy_clamped {
            warnings.push(format!(
                "speed_terms_scale {} makes the eddy damping negative at U = {speed} m/s; set to 0",
                input.speed_terms_scale
            ));
        }
    }
}

/// [`simplified_ikeda`] with the validity warnings only and the applied speed-term limits returned apart.
fn evaluate(input: &IkedaInput, omega_rad_s: f64, roll_amplitude_rad: f64) -> Result<(IkedaResult, SpeedLimits), RollDampingError> {
    input.validate()?;
    positive("omega_rad_s", omega_rad_s)?;
    positive("roll_amplitude_rad", roll_amplitude_rad)?;

    let mut warnings = Vec::new();
    let lpp = input.lpp_m;
    let beam = input.beam_m;
    let draft = input.draught_m;
    let cb = input.block_coefficient;
    let og = input.og_m;
    let bkl = input.bilge_keel_length_m;
    let bkb = input.bilge_keel_height_m;
    let speed = input.speed_m_s;

    let (cmid_lo, cmid_hi) = MIDSHIP_COEFFICIENT_RANGE;
    let cmid = crate::units::clamp(input.midship_coefficient, cmid_lo, cmid_hi);
    if cmid != input.midship_coefficient {
        warnings.push(format!(
            "midship coefficient {} is outside the method's range {cmid_lo}-{cmid_hi}; clamped to {cmid}",
            input.midship_coefficient
        ));
    }

    let bd = beam / draft;
    let ogd = og / draft;
    let lbkl = bkl / lpp;
    let bbkb = bkb / beam;
    let omega_hat = omega_rad_s * (beam / 2.0 / GRAVITY_M_S2).sqrt();
    // The regression takes the amplitude in degrees.
    let phi_deg = roll_amplitude_rad.to_degrees();

    check_range(&mut warnings, "block coefficient C_b", cb, 0.5, 0.85);
    check_range(&mut warnings, "B/d", bd, 2.5, 4.5);
    check_range(&mut warnings, "OG/d", ogd, -1.5, 0.2);
    check_range(&mut warnings, "omega_hat = omega*sqrt(B/(2g))", omega_hat, 0.0, 1.0);
    if bkl > 0.0 {
        check_range(&mut warnings, "bilge keel height/B", bbkb, 0.01, 0.06);
        check_range(&mut warnings, "bilge keel length/L", lbkl, 0.05, 0.4);
    } else if bkb > 0.0 {
        warnings.push("bilge keel height is given but its length is zero: no bilge-keel damping".to_owned());
    }
    if lpp / beam > 100.0 {
        warnings.push(format!("L/B = {} is above 100", lpp / beam));
    }

    let friction_hat = friction_component(bd, beam, cb, draft, input.kinematic_viscosity_m2_s, lpp, ogd, omega_rad_s, phi_deg);
    let wave_hat_0 = wave_zero_speed_component(bd, cb, cmid, ogd, omega_hat);
    let eddy_hat_0 = eddy_zero_speed_component(bd, cb, cmid, ogd, omega_hat, phi_deg);
    let bilge_keel_hat = if lbkl == 0.0 { 0.0 } else { bilge_keel_component(bbkb, bd, cb, cmid, lbkl, ogd, omega_hat, phi_deg) };

    let (mut wave_hat, mut eddy_hat, mut hull_lift_hat) = (wave_hat_0, eddy_hat_0, 0.0);
    let mut limits = SpeedLimits::default();
    if speed > 0.0 {
        let scale = input.speed_terms_scale;

        let lift = hull_lift_component(speed, beam, draft, og, lpp, cmid, input.displacement_m3());

        let mut ratio = wave_speed_ratio(omega_rad_s, speed, draft);
        if ratio > input.wave_speed_ratio_cap {
            limits.ratio_capped_from = Some(ratio);
            ratio = input.wave_speed_ratio_cap;
        }
        let mut wave_at_speed = wave_hat_0 * ratio;
        if wave_at_speed > input.wave_damping_hat_cap {
            limits.hat_capped_from = Some(wave_at_speed);
            wave_at_speed = input.wave_damping_hat_cap;
        }

        let k = (0.04 * omega_rad_s * lpp / speed).powf(2.0);
        let eddy_at_speed = eddy_hat_0 * (k / (1.0 + k));

        hull_lift_hat = scale * lift;
        wave_hat = wave_hat_0 + scale * (wave_at_speed - wave_hat_0);
        eddy_hat = eddy_hat_0 + scale * (eddy_at_speed - eddy_hat_0);
        if eddy_hat < 0.0 {
            limits.eddy_clamped = true;
            eddy_hat = 0.0;
        }
    }

    let b44_hat = friction_hat + wave_hat + eddy_hat + bilge_keel_hat + hull_lift_hat;
    let result = IkedaResult {
        b44_hat,
        friction_hat,
        wave_hat,
        eddy_hat,
        bilge_keel_hat,
        hull_lift_hat,
        b44_n_m_s: b44_hat * input.dimensional_factor_n_m_s(),
        warnings,
    };
    Ok((result, limits))
}

/// Linear-quadratic roll damping: `K_damp(p) = -(B1 p + B2 |p| p)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollDamping {
    /// Linear coefficient B1 (N m s/rad).
    pub b1_n_m_s: f64,
    /// Quadratic coefficient B2 (N m s^2/rad^2).
    pub b2_n_m_s2: f64,
}

impl RollDamping {
    /// Damping moment about the roll axis for roll rate `p_rad_s` (rad/s): `-(B1 p + B2 |p| p)` (N m).
    #[inline]
    #[must_use]
    pub fn moment_n_m(&self, p_rad_s: f64) -> f64 {
        -(self.b1_n_m_s + self.b2_n_m_s2 * p_rad_s.abs()) * p_rad_s
    }

    /// Equivalent linear damping at harmonic roll of frequency `omega_rad_s` (rad/s) and amplitude
    /// `roll_amplitude_rad` (rad): `B1 + (8/(3 pi)) omega phi_a B2` (N m s/rad).
    #[must_use]
    pub fn equivalent_linear_n_m_s(&self, omega_rad_s: f64, roll_amplitude_rad: f64) -> f64 {
        self.b1_n_m_s + EQ_LIN_FACTOR * omega_rad_s * roll_amplitude_rad * self.b2_n_m_s2
    }
}

/// Fits `B44_eq(phi_a) = B1 + (8/(3 pi)) omega phi_a B2` exactly through the method's dimensional equivalent
/// linear damping at the roll amplitudes `phi_1_rad` and `phi_2_rad` (rad), at frequency `omega_rad_s` (rad/s)
/// and the speed in `input`.
///
/// Without bilge keels the method is exactly linear in `phi_a` (friction and wave do not depend on it, eddy is
/// proportional to it), so the fit does not depend on the pair; with bilge keels it does (see
/// [`RollDampingTable::DEFAULT_PHI_1_RAD`]). Warnings of the two evaluations are discarded; call
/// [`simplified_ikeda`] to see them.
///
/// # Errors
/// As [`simplified_ikeda`], and [`RollDampingError::EqualAmplitudes`] when the two amplitudes are equal.
pub fn fit_linear_quadratic(input: &IkedaInput, omega_rad_s: f64, phi_1_rad: f64, phi_2_rad: f64) -> Result<RollDamping, RollDampingError> {
    fit(input, omega_rad_s, phi_1_rad, phi_2_rad).map(|(damping, _, _)| damping)
}

/// [`fit_linear_quadratic`], also returning the validity warnings and speed-term limits of the evaluation
/// (both independent of the amplitude).
fn fit(
    input: &IkedaInput,
    omega_rad_s: f64,
    phi_1_rad: f64,
    phi_2_rad: f64,
) -> Result<(RollDamping, Vec<String>, SpeedLimits), RollDampingError> {
    positive("phi_1_rad", phi_1_rad)?;
    positive("phi_2_rad", phi_2_rad)?;
    if phi_1_rad == phi_2_rad {
        return Err(RollDampingError::EqualAmplitudes { phi_rad: phi_1_rad });
    }
    let (at_1, limits) = evaluate(input, omega_rad_s, phi_1_rad)?;
    let (at_2, _) = evaluate(input, omega_rad_s, phi_2_rad)?;
    let (b_1, b_2) = (at_1.b44_n_m_s, at_2.b44_n_m_s);
    let b2_n_m_s2 = (b_2 - b_1) / (EQ_LIN_FACTOR * omega_rad_s * (phi_2_rad - phi_1_rad));
    let b1_n_m_s = b_1 - EQ_LIN_FACTOR * omega_rad_s * phi_1_rad * b2_n_m_s2;
    let damping = RollDamping { b1_n_m_s, b2_n_m_s2 };
    Ok((damping, at_1.warnings, limits))
}

/// `(B1, B2)` tabulated over forward speed, linearly interpolated in `|u|` and clamped at the end nodes.
///
/// Built once per vessel (at its natural roll frequency); [`RollDampingTable::at_speed`] costs a few
/// floating-point operations (constant time on a uniform grid, a binary search otherwise). The speed terms
/// vary quickly around `tau = omega U / g` of 0.25-0.3 (the wave speed correction); use a node spacing of about
/// 0.25 m/s or finer for small, stiff hulls.
#[derive(Debug, Clone, PartialEq)]
pub struct RollDampingTable {
    speeds_m_s: Vec<f64>,
    nodes: Vec<RollDamping>,
    /// `1/step` when the nodes are uniformly spaced.
    inv_step: Option<f64>,
    omega_rad_s: f64,
    phi_1_rad: f64,
    phi_2_rad: f64,
    warnings: Vec<String>,
}

impl RollDampingTable {
    /// Default smaller fit amplitude, 5 deg (rad).
    ///
    /// 5 and 15 deg bracket the roll amplitudes of interest here (escort heel oscillations; the default tug
    /// reaches deck-edge immersion at 12.6 deg), so the linear-quadratic law interpolates the method rather
    /// than extrapolating it. The choice only matters with bilge keels: without them the method is exactly
    /// linear in the amplitude.
    pub const DEFAULT_PHI_1_RAD: f64 = 5.0 * PI / 180.0;
    /// Default larger fit amplitude, 15 deg (rad) (see [`Self::DEFAULT_PHI_1_RAD`]).
    pub const DEFAULT_PHI_2_RAD: f64 = 15.0 * PI / 180.0;

    /// Table over `speeds_m_s` (strictly increasing, >= 0) (m/s) with the default 5/15 deg amplitude pair, at
    /// roll frequency `omega_rad_s` (rad/s). `input.speed_m_s` is ignored.
    ///
    /// # Errors
    /// As [`fit_linear_quadratic`], and for an empty or not strictly increasing speed list.
    pub fn new(input: &IkedaInput, omega_rad_s: f64, speeds_m_s: &[f64]) -> Result<Self, RollDampingError> {
        Self::with_amplitudes(input, omega_rad_s, Self::DEFAULT_PHI_1_RAD, Self::DEFAULT_PHI_2_RAD, speeds_m_s)
    }

    /// Table on `n_nodes` (>= 2) uniformly spaced speeds from 0 to `max_speed_m_s` (m/s) (e.g. 1.2 times the
    /// service speed) with the default amplitude pair.
    ///
    /// # Errors
    /// As [`Self::new`]; `max_speed_m_s` must be finite and > 0.
    pub fn uniform(input: &IkedaInput, omega_rad_s: f64, max_speed_m_s: f64, n_nodes: usize) -> Result<Self, RollDampingError> {
        positive("max_speed_m_s", max_speed_m_s)?;
        let n = n_nodes.max(2);
        let speeds: Vec<f64> = (0..n).map(|i| max_speed_m_s * i as f64 / (n - 1) as f64).collect();
        Self::new(input, omega_rad_s, &speeds)
    }

    /// Table over `speeds_m_s` (m/s) with the fit amplitudes `phi_1_rad`, `phi_2_rad` (rad).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn with_amplitudes(
        input: &IkedaInput,
        omega_rad_s: f64,
        phi_1_rad: f64,
        phi_2_rad: f64,
        speeds_m_s: &[f64],
    ) -> Result<Self, RollDampingError> {
        if speeds_m_s.is_empty() {
            return Err(RollDampingError::EmptySpeedTable);
        }
        for (index, &value) in speeds_m_s.iter().enumerate() {
            non_negative("speeds_m_s", value)?;
            if index > 0 && value <= speeds_m_s[index - 1] {
                return Err(RollDampingError::SpeedsNotIncreasing { index, value });
            }
        }
        let mut nodes = Vec::with_capacity(speeds_m_s.len());
        let mut warnings: Vec<String> = Vec::new();
        // Speeds at which the ratio cap, the B^_W cap and the eddy clamp bound.
        let mut bound: [Vec<f64>; 3] = Default::default();
        for &speed in speeds_m_s {
            let (damping, node_warnings, limits) = fit(&input.with_speed(speed), omega_rad_s, phi_1_rad, phi_2_rad)?;
            nodes.push(damping);
            for w in node_warnings {
                if !warnings.contains(&w) {
                    warnings.push(w);
                }
            }
            let flags = [limits.ratio_capped_from.is_some(), limits.hat_capped_from.is_some(), limits.eddy_clamped];
            for (speeds, flag) in bound.iter_mut().zip(flags) {
                if flag {
                    speeds.push(speed);
                }
            }
        }
        let what = [
            format!("wave damping speed ratio cap B_W/B_W0 <= {}", input.wave_speed_ratio_cap),
            format!("wave damping cap B^_W <= {}", input.wave_damping_hat_cap),
            format!("eddy damping clamp at 0 (speed_terms_scale {})", input.speed_terms_scale),
        ];
        for (what, speeds) in what.iter().zip(&bound) {
            if let (Some(first), Some(last)) = (speeds.first(), speeds.last()) {
                warnings.push(format!("{what} binds at {} of {} table speeds ({first} to {last} m/s)", speeds.len(), speeds_m_s.len()));
            }
        }
        Ok(Self {
            inv_step: uniform_inv_step(speeds_m_s),
            speeds_m_s: speeds_m_s.to_vec(),
            nodes,
            omega_rad_s,
            phi_1_rad,
            phi_2_rad,
            warnings,
        })
    }

    /// `(B1, B2)` at forward speed `|u_m_s|` (m/s), linear between nodes and constant beyond the end nodes.
    /// A NaN speed gives NaN coefficients.
    #[inline]
    #[must_use]
    pub fn at_speed(&self, u_m_s: f64) -> RollDamping {
        let a = u_m_s.abs();
        let s = &self.speeds_m_s;
        let n = s.len();
        if a.is_nan() {
            return RollDamping { b1_n_m_s: f64::NAN, b2_n_m_s2: f64::NAN };
        }
        if n == 1 || a <= s[0] {
            return self.nodes[0];
        }
        if a >= s[n - 1] {
            return self.nodes[n - 1];
        }
        let i = match self.inv_step {
            // Truncation is the floor here because a > s[0].
            Some(inv) => (((a - s[0]) * inv) as usize).min(n - 2),
            None => s.partition_point(|&x| x <= a).saturating_sub(1).min(n - 2),
        };
        let t = (a - s[i]) / (s[i + 1] - s[i]);
        let (lo, hi) = (self.nodes[i], self.nodes[i + 1]);
        RollDamping { b1_n_m_s: lo.b1_n_m_s + t * (hi.b1_n_m_s - lo.b1_n_m_s), b2_n_m_s2: lo.b2_n_m_s2 + t * (hi.b2_n_m_s2 - lo.b2_n_m_s2) }
    }

    /// Node speeds (m/s).
    #[must_use]
    pub fn speeds_m_s(&self) -> &[f64] {
        &self.speeds_m_s
    }

    /// `(B1, B2)` at the nodes, in the order of [`Self::speeds_m_s`].
    #[must_use]
    pub fn nodes(&self) -> &[RollDamping] {
        &self.nodes
    }

    /// Roll frequency the table was built for (rad/s).
    #[must_use]
    pub fn omega_rad_s(&self) -> f64 {
        self.omega_rad_s
    }

    /// Fit amplitudes `(phi_1, phi_2)` (rad).
    #[must_use]
    pub fn amplitudes_rad(&self) -> (f64, f64) {
        (self.phi_1_rad, self.phi_2_rad)
    }

    /// Distinct validity warnings of the evaluations behind the table, and one summary line per speed-term
    /// limit that bound at some node.
    #[must_use]
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

/// `1/step` if `speeds` (at least 2, increasing) are uniformly spaced to 1e-9 relative, else `None`.
fn uniform_inv_step(speeds: &[f64]) -> Option<f64> {
    let n = speeds.len();
    if n < 2 {
        return None;
    }
    let step = (speeds[n - 1] - speeds[0]) / (n - 1) as f64;
    let tol = 1e-9 * speeds[n - 1].abs().max(step);
    speeds.iter().enumerate().all(|(i, &s)| (s - (speeds[0] + step * i as f64)).abs() <= tol).then_some(1.0 / step)
}

fn finite(field: &'static str, value: f64) -> Result<(), RollDampingError> {
    if value.is_finite() { Ok(()) } else { Err(RollDampingError::NonFinite { field, value }) }
}

fn positive(field: &'static str, value: f64) -> Result<(), RollDampingError> {
    finite(field, value)?;
    if value > 0.0 { Ok(()) } else { Err(RollDampingError::NonPositive { field, value }) }
}

fn non_negative(field: &'static str, value: f64) -> Result<(), RollDampingError> {
    finite(field, value)?;
    if value >= 0.0 { Ok(()) } else { Err(RollDampingError::Negative { field, value }) }
}

fn positive_or_infinite(field: &'static str, value: f64) -> Result<(), RollDampingError> {
    if value == f64::INFINITY { Ok(()) } else { positive(field, value) }
}

/// Adds a warning when `value` is outside `[lo, hi]` by more than the reference code's tolerance.
fn check_range(warnings: &mut Vec<String>, name: &str, value: f64, lo: f64, hi: f64) {
    if value - lo < -RANGE_TOLERANCE || hi - value < -RANGE_TOLERANCE {
        warnings.push(format!("{name} = {value} is outside the method's validity range {lo} to {hi}"));
    }
}

// The component functions below follow `calculate_B_F`, `calculate_B_W0`, `calculate_B_E` and `calculate_B_BK`
// of `simplified_ikeda.py` and `B_W_speed_correction_factor_ikeda` and `hull_lift` of `ikeda_speed.py`
// statement by statement (same operation order, `powf` for every power), so that results agree with the
// reference to rounding.

/// Friction `B^_F` (Kato). `phi` in degrees. The density cancels.
#[allow(clippy::too_many_arguments)]
fn friction_component(bd: f64, brth: f64, cb: f64, draft: f64, kvc: f64, lpp: f64, ogd: f64, omega: f64, phi: f64) -> f64 {
    let tw = 2.0 * PI / omega;
    let rf = draft * ((0.887 + 0.145 * cb) * (1.7 + cb * bd) - 2.0 * ogd) / PI;
    let sf = lpp * (1.75 * draft + cb * brth);
    let cf = 1.328 * (3.22 * rf.powf(2.0) * (phi * PI / 180.0).powf(2.0) / (tw * kvc)).powf(-0.5);
    let bf_per_rho = 4.0 / 3.0 / PI * sf * rf.powf(3.0) * (phi * PI / 180.0) * omega * cf;
    bf_per_rho / (lpp * brth.powf(3.0) * draft * cb) * (brth / 2.0 / 9.81).sqrt()
}

/// Wave damping at zero speed `B^_W0`.
fn wave_zero_speed_component(bd: f64, cb: f64, cmid: f64, ogd: f64, omegahat: f64) -> f64 {
    let x1 = bd;
    let x2 = cb;
    let x3 = cmid;
    let x5 = omegahat;
    let x4 = 1.0 - ogd;
    let a111 = -0.002222 * x1.powf(3.0) + 0.040871 * x1.powf(2.0) - 0.286866 * x1 + 0.599424;
    let a112 = 0.010185 * x1.powf(3.0) - 0.161176 * x1.powf(2.0) + 0.904989 * x1 - 1.641389;
    let a113 = -0.015422 * x1.powf(3.0) + 0.220371 * x1.powf(2.0) - 1.084987 * x1 + 1.834167;
    let a121 = -0.0628667 * x1.powf(4.0) + 0.4989259 * x1.powf(3.0) + 0.52735 * x1.powf(2.0) - 10.7918672 * x1 + 16.616327;
    let a122 = 0.1140667 * x1.powf(4.0) - 0.8108963 * x1.powf(3.0) - 2.2186833 * x1.powf(2.0) + 25.1269741 * x1 - 37.7729778;
    let a123 = -0.0589333 * x1.powf(4.0) + 0.2639704 * x1.powf(3.0) + 3.1949667 * x1.powf(2.0) - 21.8126569 * x1 + 31.4113508;
    let a124 = 0.0107667 * x1.powf(4.0) + 0.0018704 * x1.powf(3.0) - 1.2494083 * x1.powf(2.0) + 6.9427931 * x1 - 10.2018992;
    let a131 = 0.192207 * x1.powf(3.0) - 2.787462 * x1.powf(2.0) + 12.507855 * x1 - 14.764856;
    let a132 = -0.350563 * x1.powf(3.0) + 5.222348 * x1.powf(2.0) - 23.974852 * x1 + 29.007851;
    let a133 = 0.237096 * x1.powf(3.0) - 3.535062 * x1.powf(2.0) + 16.368376 * x1 - 20.539908;
    let a134 = -0.067119 * x1.powf(3.0) + 0.966362 * x1.powf(2.0) - 4.407535 * x1 + 5.894703;
    let a11 = a111 * x2.powf(2.0) + a112 * x2 + a113;
    let a12 = a121 * x2.powf(3.0) + a122 * x2.powf(2.0) + a123 * x2 + a124;
    let a13 = a131 * x2.powf(3.0) + a132 * x2.powf(2.0) + a133 * x2 + a134;
    let aa111 = 17.945 * x1.powf(3.0) - 166.294 * x1.powf(2.0) + 489.799 * x1 - 493.142;
    let aa112 = -25.507 * x1.powf(3.0) + 236.275 * x1.powf(2.0) - 698.683 * x1 + 701.494;
    let aa113 = 9.077 * x1.powf(3.0) - 84.332 * x1.powf(2.0) + 249.983 * x1 - 250.787;
    let aa121 = -16.872 * x1.powf(3.0) + 156.399 * x1.powf(2.0) - 460.689 * x1 + 463.848;
    let aa122 = 24.015 * x1.powf(3.0) - 222.507 * x1.powf(2.0) + 658.027 * x1 - 660.665;
    let aa123 = -8.56 * x1.powf(3.0) + 79.549 * x1.powf(2.0) - 235.827 * x1 + 236.579;
    let aa11 = aa111 * x2.powf(2.0) + aa112 * x2 + aa113;
    let aa12 = aa121 * x2.powf(2.0) + aa122 * x2 + aa123;
    let aa1 = (aa11 * x3 + aa12) * (1.0 - x4) + 1.0;
    let a1 = (a11 * x4.powf(2.0) + a12 * x4 + a13) * aa1;
    let a2 = -1.402 * x4.powf(3.0) + 7.189 * x4.powf(2.0) - 10.993 * x4 + 9.45;
    let a31 = -7686.0287 * x2.powf(6.0) + 30131.5678 * x2.powf(5.0) - 49048.9664 * x2.powf(4.0) + 42480.7709 * x2.powf(3.0)
        - 20665.147 * x2.powf(2.0)
        + 5355.2035 * x2
        - 577.8827;
    let a32 = 61639.9103 * x2.powf(6.0) - 241201.0598 * x2.powf(5.0) + 392579.5937 * x2.powf(4.0) - 340629.4699 * x2.powf(3.0)
        + 166348.6917 * x2.powf(2.0)
        - 43358.7938 * x2
        + 4714.7918;
    let a33 = -130677.4903 * x2.powf(6.0) + 507996.2604 * x2.powf(5.0) - 826728.7127 * x2.powf(4.0) + 722677.104 * x2.powf(3.0)
        - 358360.7392 * x2.powf(2.0)
        + 95501.4948 * x2
        - 10682.8619;
    let a34 = -110034.6584 * x2.powf(6.0) + 446051.22 * x2.powf(5.0) - 724186.4643 * x2.powf(4.0) + 599411.9264 * x2.powf(3.0)
        - 264294.7189 * x2.powf(2.0)
        + 58039.7328 * x2
        - 4774.6414;
    let a35 = 709672.0656 * x2.powf(6.0) - 2803850.2395 * x2.powf(5.0) + 4553780.5017 * x2.powf(4.0) - 3888378.9905 * x2.powf(3.0)
        + 1839829.259 * x2.powf(2.0)
        - 457313.6939 * x2
        + 46600.823;
    let a36 = -822735.9289 * x2.powf(6.0) + 3238899.7308 * x2.powf(5.0) - 5256636.5472 * x2.powf(4.0) + 4500543.147 * x2.powf(3.0)
        - 2143487.3508 * x2.powf(2.0)
        + 538548.1194 * x2
        - 55751.1528;
    let a37 = 299122.8727 * x2.powf(6.0) - 1175773.1606 * x2.powf(5.0) + 1907356.1357 * x2.powf(4.0) - 1634256.8172 * x2.powf(3.0)
        + 780020.9393 * x2.powf(2.0)
        - 196679.7143 * x2
        + 20467.0904;
    let aa311 = (-17.102 * x2.powf(3.0) + 41.495 * x2.powf(2.0) - 33.234 * x2 + 8.8007) * x4 + 36.566 * x2.powf(3.0)
        - 89.203 * x2.powf(2.0)
        + 71.8 * x2
        - 18.108;
    let aa31 = (-0.3767 * x1.powf(3.0) + 3.39 * x1.powf(2.0) - 10.356 * x1 + 11.588) * aa311;
    let aa32 = -0.0727 * x1.powf(2.0) + 0.7 * x1 - 1.2818;
    let xx4 = x4 - aa32;
    let aa3 = aa31
        * (-1.05584 * xx4.powf(9.0) + 12.688 * xx4.powf(8.0) - 63.70534 * xx4.powf(7.0) + 172.84571 * xx4.powf(6.0)
            - 274.05701 * xx4.powf(5.0)
            + 257.68705 * xx4.powf(4.0)
            - 141.40915 * xx4.powf(3.0)
            + 44.13177 * xx4.powf(2.0)
            - 7.1654 * xx4
            - 0.0495 * x1.powf(2.0)
            + 0.4518 * x1
            - 0.61655);
    let a3 = a31 * x4.powf(6.0) + a32 * x4.powf(5.0) + a33 * x4.powf(4.0) + a34 * x4.powf(3.0) + a35 * x4.powf(2.0) + a36 * x4 + a37 + aa3;
    a1 / x5 * (-a2 * (x5.ln() - a3).powf(2.0) / 1.44).exp()
}

/// Eddy damping at zero speed `B^_E0`. `phi` in degrees.
fn eddy_zero_speed_component(bd: f64, cb: f64, cmid: f64, ogd: f64, omegahat: f64, phi: f64) -> f64 {
    let fe1 = (-0.0182 * cb + 0.0155) * (bd - 1.8).powf(3.0);
    let fe2 = -79.414 * cb.powf(4.0) + 215.695 * cb.powf(3.0) - 215.883 * cb.powf(2.0) + 93.894 * cb - 14.848;
    let ae = fe1 + fe2;
    let be1 = (3.98 * cb - 5.1525) * (-0.2 * bd + 1.6) * ogd * ((0.9717 * cb.powf(2.0) - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408);
    let be2 = (0.25 * ogd + 0.95) * ogd - 219.2 * cb.powf(3.0) + 443.7 * cb.powf(2.0) - 283.3 * cb + 59.6;
    let be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6;
    let cr = ae * (be1 + be2 * cmid.powf(be3)).exp();
    4.0 * omegahat * phi * PI / 180.0 / (3.0 * PI * cb * bd.powf(3.0)) * cr
}

/// Bilge-keel damping `B^_BK` for a non-zero bilge-keel length. `phi` in degrees.
#[allow(clippy::too_many_arguments)]
fn bilge_keel_component(bbkb: f64, bd: f64, cb: f64, cmid: f64, lbkl: f64, ogd: f64, omegahat: f64, phi: f64) -> f64 {
    let fbk1 = (-0.3651 * cb + 0.3907) * (bd - 2.83).powf(2.0) - 2.21 * cb + 2.632;
    let fbk2 = 0.00255 * phi.powf(2.0) + 0.122 * phi + 0.4794;
    let fbk3 = (-0.8913 * bbkb.powf(2.0) - 0.0733 * bbkb) * lbkl.powf(2.0) + (5.2857 * bbkb.powf(2.0) - 0.01185 * bbkb + 0.00189) * lbkl;
    let abk = fbk1 * fbk2 * fbk3;
    let bbk1 = (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * phi.powf(2.0) - 0.0425 * phi - 1.86) * ogd;
    let bbk2 = -15.0 * bbkb + 1.2 * cb - 0.1 * bd - 0.0657 * ogd.powf(2.0) + 0.0586 * ogd + 1.6164;
    let bbk3 = 2.5 * ogd + 15.75;
    abk * (bbk1 + bbk2 * cmid.powf(bbk3)).exp() * omegahat
}

/// Ikeda's wave-damping speed correction `B_W/B_W0` (before the cap).
fn wave_speed_ratio(w: f64, v: f64, d: f64) -> f64 {
    let g = GRAVITY_M_S2;
    let tau = w * v / g;
    let zeta_d = w.powf(2.0) * d / g;
    let a1 = 1.0 + zeta_d.powf(-1.2) * (-2.0 * zeta_d).exp();
    let a2 = 0.5 + zeta_d.powf(-1.0) * (-2.0 * zeta_d).exp();
    let b = 20.0 * 0.3;
    0.5 * (a2 + 1.0 + (a2 - 1.0) * (20.0 * tau - b).tanh() + (2.0 * a1 - a2 - 1.0) * (-150.0 * (tau - 0.25).powf(2.0)).exp())
}

/// Hull-lift damping `B^_L` (Journee & Adegeest), nondimensionalised with `disp` (m^3). The density cancels.
fn hull_lift_component(v: f64, b: f64, d: f64, og: f64, l: f64, c_mid: f64, disp: f64) -> f64 {
    let lo = 0.3 * d;
    let lr = 0.5 * d;
    let k = 106.0 * (c_mid - 0.91).powf(2.0) - 700.0 * (c_mid - 0.91).powf(3.0);
    let kn = 2.0 * PI * d / l + k * (4.1 * b / l - 0.045);
    let b44l_per_rho = 1.0 / 2.0 * v * l * d * kn * lo * lr * (1.0 - 1.4 * og / lr + 0.7 * og.powf(2.0) / (lo * lr));
    b44l_per_rho * ((b / (2.0 * GRAVITY_M_S2)).sqrt() / (disp * b.powf(2.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    const KN: f64 = 1852.0 / 3600.0;
    const NU: f64 = 1.19e-6;
    const G: f64 = 9.81;

    /// KVLCC2 natural roll frequency, `sqrt(G44 / (I_xx + A44))` with `I_xx + A44 = 1.2 m k_xx^2`,
    /// `m = 1025 * 312600 kg`, `k_xx = 23.2 m`, `G44 = 1.8014e10 N m` (models.md 3.8, 8.1).
    fn omega_kvlcc2() -> f64 {
        (1.8014e10_f64 / (1.2 * (1025.0 * 312_600.0) * 23.2 * 23.2)).sqrt()
    }

    /// Tug natural roll frequency, `sqrt(G44 / (I_xx + A44))` with `G44 = 1.94e7 N m`, `I_xx = 1.735e7 kg m^2`,
    /// `A44 = 5.13e6 kg m^2` (models.md 8.2).
    fn omega_tug() -> f64 {
        (1.94e7_f64 / (1.735e7 + 5.13e6)).sqrt()
    }

    fn kvlcc2() -> IkedaInput {
        IkedaInput::new(320.0, 58.0, 20.8, 0.81, 0.99, 2.2).with_water(1025.0, NU)
    }

    fn tug() -> IkedaInput {
        IkedaInput::new(30.5, 12.5, 4.0, 0.58, 0.90, -0.6).with_water(1025.0, NU)
    }

    fn tug_bk() -> IkedaInput {
        tug().with_bilge_keels(9.15, 0.3)
    }

    fn deg(x: f64) -> f64 {
        x.to_radians()
    }

    // Reference values. Each row is (B44HAT, BFHAT, BWHAT, BEHAT, BBKHAT, BLHAT) returned by
    // `rolldecayestimators.simplified_ikeda.calculate_roll_damping` of the Python package
    // rolldecay-estimators 0.6.0 (alternative_bilge_keel=False, verify_input=False, KVC=1.19e-6), called with
    // the hull of the case, OMEGA as computed by `omega_kvlcc2`/`omega_tug` (or the stated value), V in m/s,
    // the stated Bw_div_Bw0_max and BWHAT_lim, and PHI = 5, 10 and 15 deg (rows in that order). They come from
    // the reference implementation and are the expected values of this port.
    //
    // KVLCC2: LPP 320, Beam 58, DRAFT 20.8, CB 0.81, CMID 0.99, OG 2.2, BKL = BKB = 0.
    // Tug: LPP 30.5, Beam 12.5, DRAFT 4.0, CB 0.58, CMID 0.90, OG -0.6, BKL = BKB = 0.
    // Tug with bilge keels: as the tug with BKL 9.15, BKB 0.3.

    /// KVLCC2, V = 0, caps (12, 0.005).
    #[rustfmt::skip]
    const KVLCC2_0KN: [[f64; 6]; 3] = [
        [0.0015318043796462898, 1.2639980710153068e-05, 0.0006946719254264639, 0.0008244924735096728, 0.0, 0.0],
        [0.0023562968531559625, 1.2639980710153068e-05, 0.0006946719254264639, 0.0016489849470193456, 0.0, 0.0],
        [0.0031807893266656354, 1.2639980710153073e-05, 0.0006946719254264639, 0.0024734774205290183, 0.0, 0.0],
    ];
    /// KVLCC2, V = 15.5 kn, caps (12, 0.005).
    #[rustfmt::skip]
    const KVLCC2_15P5KN: [[f64; 6]; 3] = [
        [0.004871319686943553, 1.2639980710153068e-05, 0.0033630389319894687, 0.00015104984580763131, 0.0, 0.0013445909284362997],
        [0.005022369532751184, 1.2639980710153068e-05, 0.0033630389319894687, 0.00030209969161526263, 0.0, 0.0013445909284362997],
        [0.0051734193785588165, 1.2639980710153073e-05, 0.0033630389319894687, 0.00045314953742289386, 0.0, 0.0013445909284362997],
    ];
    /// Tug, V = 0, caps (12, 0.005).
    #[rustfmt::skip]
    const TUG_0KN: [[f64; 6]; 3] = [
        [0.003610255727444301, 4.639013452908034e-05, 0.0030405173384530164, 0.0005233482544622043, 0.0, 0.0],
        [0.004133603981906505, 4.639013452908034e-05, 0.0030405173384530164, 0.0010466965089244086, 0.0, 0.0],
        [0.00465695223636871, 4.639013452908035e-05, 0.0030405173384530164, 0.0015700447633866129, 0.0, 0.0],
    ];
    /// Tug, V = 10 kn, caps (12, 0.005): the B^_W cap binds.
    #[rustfmt::skip]
    const TUG_10KN: [[f64; 6]; 3] = [
        [0.010659288514677115, 4.639013452908034e-05, 0.005, 2.4224581860130692e-05, 0.0, 0.005588673798287905],
        [0.010683513096537246, 4.639013452908034e-05, 0.005, 4.8449163720261384e-05, 0.0, 0.005588673798287905],
        [0.010707737678397377, 4.639013452908035e-05, 0.005, 7.267374558039206e-05, 0.0, 0.005588673798287905],
    ];
    /// Tug, V = 10 kn, no caps (inf, inf).
    #[rustfmt::skip]
    const TUG_10KN_NOCAPS: [[f64; 6]; 3] = [
        [0.011453596922421002, 4.639013452908034e-05, 0.005794308407743888, 2.4224581860130692e-05, 0.0, 0.005588673798287905],
        [0.011477821504281133, 4.639013452908034e-05, 0.005794308407743888, 4.8449163720261384e-05, 0.0, 0.005588673798287905],
        [0.011502046086141264, 4.639013452908035e-05, 0.005794308407743888, 7.267374558039206e-05, 0.0, 0.005588673798287905],
    ];
    /// Tug with bilge keels, V = 0, caps (12, 0.005).
    #[rustfmt::skip]
    const TUG_BK_0KN: [[f64; 6]; 3] = [
        [0.0058550376242288895, 4.639013452908034e-05, 0.0030405173384530164, 0.0005233482544622043, 0.002244781896784588, 0.0],
        [0.008006516367977785, 4.639013452908034e-05, 0.0030405173384530164, 0.0010466965089244086, 0.00387291238607128, 0.0],
        [0.010418720881561011, 4.639013452908035e-05, 0.0030405173384530164, 0.0015700447633866129, 0.005761768645192302, 0.0],
    ];
    /// Tug with bilge keels, V = 10 kn, caps (12, 0.005).
    #[rustfmt::skip]
    const TUG_BK_10KN: [[f64; 6]; 3] = [
        [0.012904070411461703, 4.639013452908034e-05, 0.005, 2.4224581860130692e-05, 0.002244781896784588, 0.005588673798287905],
        [0.014556425482608527, 4.639013452908034e-05, 0.005, 4.8449163720261384e-05, 0.00387291238607128, 0.005588673798287905],
        [0.016469506323589674, 4.639013452908035e-05, 0.005, 7.267374558039206e-05, 0.005761768645192302, 0.005588673798287905],
    ];
    /// KVLCC2 at OMEGA = 0.2 rad/s, V = 12 m/s, caps (12, inf): B_W/B_W0 = 13.46 is capped at 12.
    #[rustfmt::skip]
    const KVLCC2_W0P2_RATIO_CAP: [[f64; 6]; 3] = [
        [0.0029759462489845007, 1.0407019854935057e-05, 0.0009177187616258647, 2.4329625573506866e-05, 0.0, 0.0020234908419301937],
        [0.0030002758745580073, 1.0407019854935057e-05, 0.0009177187616258647, 4.865925114701373e-05, 0.0, 0.0020234908419301937],
        [0.003024605500131514, 1.0407019854935057e-05, 0.0009177187616258647, 7.298887672052059e-05, 0.0, 0.0020234908419301937],
    ];
    /// KVLCC2 at OMEGA = 0.2 rad/s, V = 12 m/s, no caps (inf, inf).
    #[rustfmt::skip]
    const KVLCC2_W0P2_NOCAPS: [[f64; 6]; 3] = [
        [0.003087270974841413, 1.0407019854935057e-05, 0.001029043487482777, 2.4329625573506866e-05, 0.0, 0.0020234908419301937],
        [0.0031116006004149196, 1.0407019854935057e-05, 0.001029043487482777, 4.865925114701373e-05, 0.0, 0.0020234908419301937],
        [0.003135930225988426, 1.0407019854935057e-05, 0.001029043487482777, 7.298887672052059e-05, 0.0, 0.0020234908419301937],
    ];

    const AMPLITUDES_DEG: [f64; 3] = [5.0, 10.0, 15.0];

    fn close(actual: f64, expected: f64, rel: f64) -> bool {
        (actual - expected).abs() <= rel * expected.abs() + 1e-18
    }

    fn check_against_reference(name: &str, input: &IkedaInput, omega: f64, reference: &[[f64; 6]; 3]) {
        for (phi_deg, row) in AMPLITUDES_DEG.iter().zip(reference) {
            let r = simplified_ikeda(input, omega, deg(*phi_deg)).unwrap();
            let got = [r.b44_hat, r.friction_hat, r.wave_hat, r.eddy_hat, r.bilge_keel_hat, r.hull_lift_hat];
            let labels = ["B44", "friction", "wave", "eddy", "bilge keel", "hull lift"];
            for ((label, g), e) in labels.iter().zip(got).zip(row) {
                assert!(close(g, *e, 1e-9), "{name}, phi {phi_deg} deg, {label}: got {g:e}, reference {e:e}");
            }
        }
    }

    #[test]
    fn kvlcc2_zero_speed_matches_reference() {
        check_against_reference("KVLCC2 0 kn", &kvlcc2(), omega_kvlcc2(), &KVLCC2_0KN);
        let r = simplified_ikeda(&kvlcc2(), omega_kvlcc2(), deg(10.0)).unwrap();
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    }

    #[test]
    fn kvlcc2_service_speed_matches_reference() {
        let input = kvlcc2().with_speed(15.5 * KN);
        check_against_reference("KVLCC2 15.5 kn", &input, omega_kvlcc2(), &KVLCC2_15P5KN);
    }

    #[test]
    fn tug_matches_reference_at_zero_and_escort_speed() {
        check_against_reference("tug 0 kn", &tug(), omega_tug(), &TUG_0KN);
        let r = simplified_ikeda(&tug(), omega_tug(), deg(10.0)).unwrap();
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);

        let at_10kn = tug().with_speed(10.0 * KN);
        check_against_reference("tug 10 kn", &at_10kn, omega_tug(), &TUG_10KN);
        let r = simplified_ikeda(&at_10kn, omega_tug(), deg(10.0)).unwrap();
        assert!(r.warnings.iter().any(|w| w.contains("capped at 0.005")), "{:?}", r.warnings);

        let no_caps = at_10kn.with_wave_caps(f64::INFINITY, f64::INFINITY);
        check_against_reference("tug 10 kn, no caps", &no_caps, omega_tug(), &TUG_10KN_NOCAPS);
    }

    #[test]
    fn tug_with_bilge_keels_matches_reference() {
        check_against_reference("tug BK 0 kn", &tug_bk(), omega_tug(), &TUG_BK_0KN);
        let at_10kn = tug_bk().with_speed(10.0 * KN);
        check_against_reference("tug BK 10 kn", &at_10kn, omega_tug(), &TUG_BK_10KN);
    }

    #[test]
    fn wave_speed_ratio_cap_matches_reference() {
        let capped = kvlcc2().with_speed(12.0).with_wave_caps(12.0, f64::INFINITY);
        check_against_reference("KVLCC2 ratio cap", &capped, 0.2, &KVLCC2_W0P2_RATIO_CAP);
        let r = simplified_ikeda(&capped, 0.2, deg(10.0)).unwrap();
        assert!(r.warnings.iter().any(|w| w.contains("B_W/B_W0")), "{:?}", r.warnings);
        let free = capped.with_wave_caps(f64::INFINITY, f64::INFINITY);
        check_against_reference("KVLCC2 no caps", &free, 0.2, &KVLCC2_W0P2_NOCAPS);
    }

    #[test]
    fn midship_coefficient_is_clamped_with_a_warning() {
        let mut sspa = kvlcc2();
        sspa.midship_coefficient = 0.995;
        check_against_reference("KVLCC2 C_mid 0.995", &sspa, omega_kvlcc2(), &KVLCC2_0KN);
        let r = simplified_ikeda(&sspa, omega_kvlcc2(), deg(10.0)).unwrap();
        assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
        assert!(r.warnings[0].contains("midship coefficient"));
    }

    #[test]
    fn out_of_range_inputs_warn_but_evaluate() {
        let mut fat = kvlcc2();
        fat.block_coefficient = 0.9;
        let r = simplified_ikeda(&fat, omega_kvlcc2(), deg(10.0)).unwrap();
        assert!(r.b44_hat.is_finite());
        assert!(r.warnings.iter().any(|w| w.contains("C_b")), "{:?}", r.warnings);

        let r = simplified_ikeda(&kvlcc2(), 1.0, deg(10.0)).unwrap();
        assert!(r.warnings.iter().any(|w| w.contains("omega_hat")), "{:?}", r.warnings);

        let r = simplified_ikeda(&tug_bk(), omega_tug(), deg(10.0)).unwrap();
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);
        let small_keel = tug().with_bilge_keels(9.15, 0.05);
        let r = simplified_ikeda(&small_keel, omega_tug(), deg(10.0)).unwrap();
        assert!(r.warnings.iter().any(|w| w.contains("bilge keel height")), "{:?}", r.warnings);
    }

    /// Kato's laminar skin-friction roll damping, written independently of the module:
    /// `B_F = 0.787 rho S_f r_f^2 sqrt(omega nu)`, where 0.787 is `4/(3 pi) * 1.328 * sqrt(2 pi / 3.22)`.
    fn kato_friction_hat(input: &IkedaInput, omega: f64, kato_constant: f64) -> f64 {
        let (l, b, d, cb, og) = (input.lpp_m, input.beam_m, input.draught_m, input.block_coefficient, input.og_m);
        let s_f = l * (1.75 * d + cb * b);
        let r_f = ((0.887 + 0.145 * cb) * (1.7 * d + cb * b) - 2.0 * og) / PI;
        let b_f = kato_constant * input.rho_kg_m3 * s_f * r_f * r_f * (omega * input.kinematic_viscosity_m2_s).sqrt();
        let nabla = l * b * d * cb;
        b_f / (input.rho_kg_m3 * nabla * b * b) * (b / (2.0 * G)).sqrt()
    }

    #[test]
    fn friction_equals_kato_closed_form() {
        let exact = 4.0 / (3.0 * PI) * 1.328 * (2.0 * PI / 3.22).sqrt();
        for (input, omega) in [(kvlcc2(), omega_kvlcc2()), (tug(), omega_tug()), (tug_bk(), 0.6)] {
            for phi in [2.0, 5.0, 10.0, 25.0] {
                let r = simplified_ikeda(&input, omega, deg(phi)).unwrap();
                let kato = kato_friction_hat(&input, omega, exact);
                assert!(close(r.friction_hat, kato, 1e-12), "{} vs {}", r.friction_hat, kato);
                let rounded = kato_friction_hat(&input, omega, 0.787);
                assert!(close(r.friction_hat, rounded, 5e-4));
                // No speed correction of friction in the method.
                let at_speed = simplified_ikeda(&input.with_speed(5.0), omega, deg(phi)).unwrap();
                assert_eq!(at_speed.friction_hat, r.friction_hat);
            }
        }
    }

    #[test]
    fn hull_lift_is_zero_at_rest_and_grows_linearly_with_speed() {
        for (input, omega) in [(kvlcc2(), omega_kvlcc2()), (tug(), omega_tug())] {
            let at_rest = simplified_ikeda(&input, omega, deg(10.0)).unwrap();
            assert_eq!(at_rest.hull_lift_hat, 0.0);
            let lift = |u: f64| simplified_ikeda(&input.with_speed(u), omega, deg(10.0)).unwrap().hull_lift_hat;
            let mut previous = 0.0;
            for u in [0.5, 1.0, 2.0, 4.0, 8.0] {
                let l = lift(u);
                assert!(l > previous, "hull lift must grow with speed: {l} at {u} m/s");
                assert!(close(l, lift(1.0) * u, 1e-12));
                previous = l;
            }
        }
    }

    #[test]
    fn damping_grows_with_amplitude() {
        for input in [kvlcc2(), kvlcc2().with_speed(15.5 * KN)] {
            let lo = simplified_ikeda(&input, omega_kvlcc2(), deg(5.0)).unwrap();
            let hi = simplified_ikeda(&input, omega_kvlcc2(), deg(15.0)).unwrap();
            assert!(hi.b44_hat > lo.b44_hat && hi.eddy_hat > lo.eddy_hat);
            assert!(close(hi.eddy_hat, 3.0 * lo.eddy_hat, 1e-12), "eddy is proportional to phi_a");
            let fit = fit_linear_quadratic(&input, omega_kvlcc2(), deg(5.0), deg(15.0)).unwrap();
            assert!(fit.b1_n_m_s > 0.0 && fit.b2_n_m_s2 > 0.0, "{fit:?}");
        }
        for input in [tug(), tug().with_speed(10.0 * KN), tug_bk()] {
            let fit = fit_linear_quadratic(&input, omega_tug(), deg(5.0), deg(15.0)).unwrap();
            assert!(fit.b1_n_m_s > 0.0 && fit.b2_n_m_s2 > 0.0, "{fit:?}");
        }
    }

    #[test]
    fn dimensional_damping_uses_rho_nabla_b2() {
        let input = kvlcc2().with_speed(15.5 * KN);
        let r = simplified_ikeda(&input, omega_kvlcc2(), deg(10.0)).unwrap();
        let nabla = 320.0 * 58.0 * 20.8 * 0.81;
        let expected = r.b44_hat * 1025.0 * nabla * 58.0 * 58.0 / (58.0 / (2.0 * G)).sqrt();
        assert!(close(r.b44_n_m_s, expected, 1e-12));
        let fresh = simplified_ikeda(&input.with_water(1000.0, NU), omega_kvlcc2(), deg(10.0)).unwrap();
        assert_eq!(fresh.b44_hat, r.b44_hat);
        assert!(close(fresh.b44_n_m_s, r.b44_n_m_s * 1000.0 / 1025.0, 1e-12));
    }

    #[test]
    fn speed_terms_scale_blends_between_zero_speed_and_full_speed_terms() {
        let omega = omega_kvlcc2();
        let at_rest = simplified_ikeda(&kvlcc2(), omega, deg(10.0)).unwrap();
        let full = simplified_ikeda(&kvlcc2().with_speed(15.5 * KN), omega, deg(10.0)).unwrap();
        let off = kvlcc2().with_speed(15.5 * KN).with_speed_terms_scale(0.0);
        let off = simplified_ikeda(&off, omega, deg(10.0)).unwrap();
        assert!(close(off.b44_hat, at_rest.b44_hat, 1e-14));
        assert_eq!(off.hull_lift_hat, 0.0);
        let half = kvlcc2().with_speed(15.5 * KN).with_speed_terms_scale(0.5);
        let half = simplified_ikeda(&half, omega, deg(10.0)).unwrap();
        assert!(close(half.b44_hat, 0.5 * (at_rest.b44_hat + full.b44_hat), 1e-12));
        let overdone = kvlcc2().with_speed(15.5 * KN).with_speed_terms_scale(2.0);
        let overdone = simplified_ikeda(&overdone, omega, deg(10.0)).unwrap();
        assert_eq!(overdone.eddy_hat, 0.0);
        assert!(overdone.warnings.iter().any(|w| w.contains("eddy damping negative")));
    }

    #[test]
    fn fit_reproduces_both_points() {
        let cases = [
            (kvlcc2(), omega_kvlcc2()),
            (kvlcc2().with_speed(15.5 * KN), omega_kvlcc2()),
            (tug().with_speed(10.0 * KN), omega_tug()),
            (tug_bk(), omega_tug()),
        ];
        for (input, omega) in cases {
            for (p1, p2) in [(deg(5.0), deg(15.0)), (deg(20.0), deg(3.0))] {
                let fit = fit_linear_quadratic(&input, omega, p1, p2).unwrap();
                for p in [p1, p2] {
                    let direct = simplified_ikeda(&input, omega, p).unwrap().b44_n_m_s;
                    let fitted = fit.equivalent_linear_n_m_s(omega, p);
                    assert!(close(fitted, direct, 1e-12), "{fitted} vs {direct}");
                }
            }
        }
        // Against the reference numbers directly (tug with bilge keels, where the law is not exact).
        let factor = tug_bk().dimensional_factor_n_m_s();
        let fit = fit_linear_quadratic(&tug_bk(), omega_tug(), deg(5.0), deg(15.0)).unwrap();
        assert!(close(fit.equivalent_linear_n_m_s(omega_tug(), deg(5.0)), TUG_BK_0KN[0][0] * factor, 1e-9));
        assert!(close(fit.equivalent_linear_n_m_s(omega_tug(), deg(15.0)), TUG_BK_0KN[2][0] * factor, 1e-9));
        // The 10 deg point is not fitted; the linear-quadratic law stays within 10 % of the method there.
        let mid = fit.equivalent_linear_n_m_s(omega_tug(), deg(10.0));
        assert!(close(mid, TUG_BK_0KN[1][0] * factor, 0.1), "{mid} vs {}", TUG_BK_0KN[1][0] * factor);
    }

    #[test]
    fn fit_does_not_depend_on_the_pair_without_bilge_keels() {
        let input = kvlcc2().with_speed(15.5 * KN);
        let a = fit_linear_quadratic(&input, omega_kvlcc2(), deg(5.0), deg(15.0)).unwrap();
        let b = fit_linear_quadratic(&input, omega_kvlcc2(), deg(2.0), deg(30.0)).unwrap();
        assert!(close(a.b1_n_m_s, b.b1_n_m_s, 1e-9) && close(a.b2_n_m_s2, b.b2_n_m_s2, 1e-9));
        // B2 is the eddy part alone: B_E = (8/(3 pi)) omega phi_a B2.
        let r = simplified_ikeda(&input, omega_kvlcc2(), deg(10.0)).unwrap();
        let b2 = r.eddy_hat * input.dimensional_factor_n_m_s() / (EQ_LIN_FACTOR * omega_kvlcc2() * deg(10.0));
        assert!(close(a.b2_n_m_s2, b2, 1e-9));
    }

    #[test]
    fn damping_moment_opposes_roll_rate() {
        let d = RollDamping { b1_n_m_s: 2.0e9, b2_n_m_s2: 5.0e10 };
        assert_eq!(d.moment_n_m(0.0), 0.0);
        assert_eq!(d.moment_n_m(0.1), -(2.0e9 * 0.1 + 5.0e10 * 0.1 * 0.1));
        assert_eq!(d.moment_n_m(-0.1), -d.moment_n_m(0.1));
    }

    #[test]
    fn table_equals_direct_evaluation_at_nodes_and_interpolates_between() {
        let omega = omega_tug();
        let uniform = RollDampingTable::uniform(&tug(), omega, 1.2 * 12.0 * KN, 31).unwrap();
        assert!(uniform.inv_step.is_some());
        let irregular = [0.0, 0.4, 1.0, 2.2, 3.0, 5.0, 7.4];
        let irregular = RollDampingTable::new(&tug_bk(), omega, &irregular).unwrap();
        assert!(irregular.inv_step.is_none());
        for (table, input) in [(&uniform, tug()), (&irregular, tug_bk())] {
            let (p1, p2) = table.amplitudes_rad();
            assert_eq!((p1, p2), (deg(5.0), deg(15.0)));
            let s = table.speeds_m_s();
            for (i, &u) in s.iter().enumerate() {
                let direct = fit_linear_quadratic(&input.with_speed(u), omega, p1, p2).unwrap();
                for v in [u, -u] {
                    let t = table.at_speed(v);
                    assert!(close(t.b1_n_m_s, direct.b1_n_m_s, 1e-12), "node {i}");
                    assert!(close(t.b2_n_m_s2, direct.b2_n_m_s2, 1e-12), "node {i}");
                }
                if i + 1 < s.len() {
                    let mid = table.at_speed(0.5 * (u + s[i + 1]));
                    let (lo, hi) = (table.nodes()[i], table.nodes()[i + 1]);
                    assert!(close(mid.b1_n_m_s, 0.5 * (lo.b1_n_m_s + hi.b1_n_m_s), 1e-12));
                    assert!(close(mid.b2_n_m_s2, 0.5 * (lo.b2_n_m_s2 + hi.b2_n_m_s2), 1e-12));
                }
            }
            let last = *table.nodes().last().unwrap();
            assert_eq!(table.at_speed(100.0), last);
            assert_eq!(table.at_speed(-100.0), last);
            assert!(table.at_speed(f64::NAN).b1_n_m_s.is_nan());
        }
        // A 0.2 m/s grid follows the method to a few per cent between its nodes.
        for u in [0.3, 1.1, 2.5, 2.9, 3.3, 4.7] {
            let direct = fit_linear_quadratic(&tug().with_speed(u), omega, deg(5.0), deg(15.0)).unwrap();
            let t = uniform.at_speed(u);
            assert!(close(t.b1_n_m_s, direct.b1_n_m_s, 0.05), "{u}: {t:?} vs {direct:?}");
        }
        let caps: Vec<_> = uniform.warnings().iter().filter(|w| w.contains("B^_W <= 0.005")).collect();
        assert_eq!(caps.len(), 1, "one summary line for the B^_W cap: {:?}", uniform.warnings());
        let mut sspa = kvlcc2();
        sspa.midship_coefficient = 0.995;
        let table = RollDampingTable::uniform(&sspa, omega_kvlcc2(), 9.6, 5).unwrap();
        assert_eq!(table.warnings().len(), 1, "{:?}", table.warnings());
        let single = RollDampingTable::new(&tug(), omega, &[3.0]).unwrap();
        assert_eq!(single.at_speed(0.0), single.at_speed(9.0));
    }

    #[test]
    fn bad_input_is_an_error_naming_the_field() {
        let omega = omega_kvlcc2();
        let field_of = |e: RollDampingError| match e {
            RollDampingError::NonFinite { field, .. }
            | RollDampingError::NonPositive { field, .. }
            | RollDampingError::Negative { field, .. } => field,
            other => panic!("unexpected error {other}"),
        };
        type Mutation = (&'static str, fn(&mut IkedaInput));
        let mutations: [Mutation; 14] = [
            ("lpp_m", |i| i.lpp_m = f64::NAN),
            ("beam_m", |i| i.beam_m = -58.0),
            ("draught_m", |i| i.draught_m = 0.0),
            ("block_coefficient", |i| i.block_coefficient = f64::INFINITY),
            ("midship_coefficient", |i| i.midship_coefficient = 0.0),
            ("og_m", |i| i.og_m = f64::NAN),
            ("bilge_keel_length_m", |i| i.bilge_keel_length_m = -1.0),
            ("bilge_keel_height_m", |i| i.bilge_keel_height_m = f64::NAN),
            ("speed_m_s", |i| i.speed_m_s = -1.0),
            ("rho_kg_m3", |i| i.rho_kg_m3 = 0.0),
            ("kinematic_viscosity_m2_s", |i| i.kinematic_viscosity_m2_s = -1e-6),
            ("wave_speed_ratio_cap", |i| i.wave_speed_ratio_cap = f64::NAN),
            ("wave_damping_hat_cap", |i| i.wave_damping_hat_cap = 0.0),
            ("speed_terms_scale", |i| i.speed_terms_scale = -0.5),
        ];
        for (field, mutate) in mutations {
            let mut input = kvlcc2();
            mutate(&mut input);
            let e = simplified_ikeda(&input, omega, deg(10.0)).unwrap_err();
            assert!(e.to_string().contains(field), "{e}");
            assert_eq!(field_of(e), field);
        }
        let e = simplified_ikeda(&kvlcc2(), 0.0, deg(10.0)).unwrap_err();
        assert_eq!(field_of(e), "omega_rad_s");
        let e = simplified_ikeda(&kvlcc2(), omega, f64::NAN).unwrap_err();
        assert_eq!(field_of(e), "roll_amplitude_rad");
        assert_eq!(
            fit_linear_quadratic(&kvlcc2(), omega, deg(5.0), deg(5.0)),
            Err(RollDampingError::EqualAmplitudes { phi_rad: deg(5.0) })
        );
        assert_eq!(field_of(fit_linear_quadratic(&kvlcc2(), omega, -0.1, 0.2).unwrap_err()), "phi_1_rad");
        assert_eq!(RollDampingTable::new(&kvlcc2(), omega, &[]), Err(RollDampingError::EmptySpeedTable));
        assert_eq!(
            RollDampingTable::new(&kvlcc2(), omega, &[0.0, 2.0, 2.0]),
            Err(RollDampingError::SpeedsNotIncreasing { index: 2, value: 2.0 })
        );
        let e = RollDampingTable::new(&kvlcc2(), omega, &[-1.0, 2.0]).unwrap_err();
        assert_eq!(field_of(e), "speeds_m_s");
        let e = RollDampingTable::uniform(&kvlcc2(), omega, f64::NAN, 10).unwrap_err();
        assert_eq!(field_of(e), "max_speed_m_s");
    }
}
