//! Roll damping by the simplified Ikeda method.
//!
//! # Method
//!
//! Ikeda's component method (Ikeda, Himeno & Tanaka 1978, "A prediction method for ship roll damping",
//! Univ. of Osaka Prefecture, Dept. of Naval Architecture, Report 00405) splits the equivalent linear roll
//! damping of a hull into friction, wave, eddy, bilge-keel and (at forward speed) lift components. Kawahara,
//! Maekawa & Ikeda replaced the strip integrations by regression formulas in the principal particulars
//! ("A simple prediction formula of roll damping of conventional cargo ships on the basis of Ikeda's method
//! and its limitation", J. Shipping and Ocean Engineering 2, 2012; Fortran `Roll_Damping.for`, Osaka
//! Prefecture University, 2009-07-08). This module is a port of the Python translation of that Fortran in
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
//!   * eddy: `B_E = B_E0 * K^2 / (1 + K^2)`, `K = 0.04 omega L / U` (Ikeda 1978).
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
//! `C_mid`, which is clamped to 0.90-0.99 with a warning because the eddy and bilge-keel terms raise it to a
//! large power (KVLCC2's 0.995 becomes 0.99). `OG` is the distance from the waterline down to the roll axis.
//!
//! # Use in the simulator
//!
//! [`fit_linear_quadratic`] turns two evaluations into `B44_eq(phi_a) = B1 + (8/(3 pi)) omega phi_a B2`, i.e. the
//! damping moment `K_damp(p) = -(B1 p + B2 |p| p)` ([`RollDamping::moment_n_m`]). [`RollDampingTable`] tabulates
//! `(B1, B2)` over forward speed for a constant-cost lookup in the time loop.

use std::f64::consts::PI;

use thiserror::Error;

/// Gravitational acceleration used by the method [m/s^2] (the reference code's 9.81).
pub const GRAVITY_M_S2: f64 = 9.81;

/// Range of the midship coefficient the regression was fitted for; inputs are clamped to it.
pub const MIDSHIP_COEFFICIENT_RANGE: (f64, f64) = (0.90, 0.99);

/// Relative tolerance of the validity-range checks (the reference code's 1e-6).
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
        /// The common amplitude [rad].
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
        /// Its value [m/s].
        value: f64,
    },
}

/// Inputs of the simplified Ikeda method (SI units, angles in radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkedaInput {
    /// Length between perpendiculars L [m].
    pub lpp_m: f64,
    /// Beam B [m].
    pub beam_m: f64,
    /// Draught d [m].
    pub draught_m: f64,
    /// Block coefficient C_b [-].
    pub block_coefficient: f64,
    /// Midship-section coefficient C_mid = A_M/(B d) [-]; clamped to [`MIDSHIP_COEFFICIENT_RANGE`].
    pub midship_coefficient: f64,
    /// Distance OG from the waterline O to the roll axis G, positive DOWN [m].
    pub og_m: f64,
    /// Bilge-keel length (one side) [m]; 0 for none.
    pub bilge_keel_length_m: f64,
    /// Bilge-keel height (breadth normal to the hull) [m]; 0 for none.
    pub bilge_keel_height_m: f64,
    /// Forward speed U >= 0 [m/s].
    pub speed_m_s: f64,
    /// Water density, used only to dimensionalise the result [kg/m^3].
    pub rho_kg_m3: f64,
    /// Kinematic viscosity nu [m^2/s] (friction component).
    pub kinematic_viscosity_m2_s: f64,
    /// Cap on the wave-damping speed ratio B_W/B_W0 [-] (reference code: 12; `f64::INFINITY` disables it).
    pub wave_speed_ratio_cap: f64,
    /// Cap on the nondimensional wave damping at speed [-] (reference code: 0.005; `f64::INFINITY` disables it).
    pub wave_damping_hat_cap: f64,
    /// Scale on the speed-dependent part of every component [-] (1.0 = reference method, 0.0 = zero-speed values).
    pub speed_terms_scale: f64,
}

impl IkedaInput {
    /// Default water density [kg/m^3] (models.md 8.4).
    pub const DEFAULT_RHO_KG_M3: f64 = 1025.0;
    /// Default kinematic viscosity [m^2/s] (models.md 8.4; the reference code's default is 1.14e-6).
    pub const DEFAULT_KINEMATIC_VISCOSITY_M2_S: f64 = 1.19e-6;
    /// Default cap on B_W/B_W0 [-] (reference code).
    pub const DEFAULT_WAVE_SPEED_RATIO_CAP: f64 = 12.0;
    /// Default cap on the nondimensional wave damping at speed [-] (reference code).
    pub const DEFAULT_WAVE_DAMPING_HAT_CAP: f64 = 0.005;

    /// Bare hull at zero speed: no bilge keels, `rho` 1025 kg/m^3, `nu` 1.19e-6 m^2/s, reference caps (12, 0.005),
    /// speed-terms scale 1.0.
    ///
    /// `lpp_m`, `beam_m`, `draught_m` [m]; `block_coefficient`, `midship_coefficient` [-]; `og_m` [m], positive
    /// when the roll axis is below the waterline.
    #[must_use]
    pub fn new(
        lpp_m: f64,
        beam_m: f64,
        draught_m: f64,
        block_coefficient: f64,
        midship_coefficient: f64,
        og_m: f64,
    ) -> Self {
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

    /// Sets the bilge-keel length and height [m].
    #[must_use]
    pub fn with_bilge_keels(mut self, length_m: f64, height_m: f64) -> Self {
        self.bilge_keel_length_m = length_m;
        self.bilge_keel_height_m = height_m;
        self
    }

    /// Sets the forward speed [m/s].
    #[must_use]
    pub fn with_speed(mut self, speed_m_s: f64) -> Self {
        self.speed_m_s = speed_m_s;
        self
    }

    /// Sets the water density [kg/m^3] and kinematic viscosity [m^2/s].
    #[must_use]
    pub fn with_water(mut self, rho_kg_m3: f64, kinematic_viscosity_m2_s: f64) -> Self {
        self.rho_kg_m3 = rho_kg_m3;
        self.kinematic_viscosity_m2_s = kinematic_viscosity_m2_s;
        self
    }

    /// Sets the caps on B_W/B_W0 and on the nondimensional wave damping at speed [-].
    #[must_use]
    pub fn with_wave_caps(mut self, wave_speed_ratio_cap: f64, wave_damping_hat_cap: f64) -> Self {
        self.wave_speed_ratio_cap = wave_speed_ratio_cap;
        self.wave_damping_hat_cap = wave_damping_hat_cap;
        self
    }

    /// Sets the scale on the speed-dependent part [-].
    #[must_use]
    pub fn with_speed_terms_scale(mut self, speed_terms_scale: f64) -> Self {
        self.speed_terms_scale = speed_terms_scale;
        self
    }

    /// Displacement volume `nabla = L B d C_b` used by the method [m^3].
    #[must_use]
    pub fn displacement_m3(&self) -> f64 {
        self.lpp_m * self.beam_m * self.draught_m * self.block_coefficient
    }

    /// Factor from nondimensional to dimensional damping, `rho nabla B^2 / sqrt(B/(2g))` [N m s/rad].
    #[must_use]
    pub fn dimensional_factor_n_m_s(&self) -> f64 {
        self.rho_kg_m3 * self.displacement_m3() * self.beam_m * self.beam_m
            / (self.beam_m / (2.0 * GRAVITY_M_S2)).sqrt()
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
    /// Total `B^_44 = B^_F + B^_W + B^_E + B^_BK + B^_L` [-].
    pub b44_hat: f64,
    /// Friction component [-].
    pub friction_hat: f64,
    /// Wave component (speed-corrected at `U > 0`) [-].
    pub wave_hat: f64,
    /// Eddy component (speed-corrected at `U > 0`) [-].
    pub eddy_hat: f64,
    /// Bilge-keel component [-].
    pub bilge_keel_hat: f64,
    /// Hull-lift component (zero at `U = 0`) [-].
    pub hull_lift_hat: f64,
    /// Dimensional equivalent linear roll damping `B44 = B^_44 rho nabla B^2 / sqrt(B/(2g))` [N m s/rad].
    pub b44_n_m_s: f64,
    /// Validity-range violations, clamps and caps that were applied (empty when all inputs are in range).
    pub warnings: Vec<String>,
}

/// Evaluates the simplified Ikeda roll damping at roll frequency `omega_rad_s` [rad/s] and roll amplitude
/// `roll_amplitude_rad` [rad].
///
/// # Errors
/// [`RollDampingError`] for non-finite or out-of-domain inputs (see [`IkedaInput::validate`]) and for a
/// non-positive frequency or amplitude. Inputs outside the regression's validity range only add warnings.
pub fn simplified_ikeda(
    input: &IkedaInput,
    omega_rad_s: f64,
    roll_amplitude_rad: f64,
) -> Result<IkedaResult, RollDampingError> {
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
    let cmid = input.midship_coefficient.clamp(cmid_lo, cmid_hi);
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
        warnings.push(
            "bilge keel height is given but its length is zero: no bilge-keel damping".to_owned(),
        );
    }
    if lpp / beam > 100.0 {
        warnings.push(format!("L/B = {} is above 100", lpp / beam));
    }

    let friction_hat = friction_hat(
        bd,
        beam,
        cb,
        draft,
        input.kinematic_viscosity_m2_s,
        lpp,
        ogd,
        omega_rad_s,
        phi_deg,
    );
    let wave_hat_0 = wave_hat_zero_speed(bd, cb, cmid, ogd, omega_hat);
    let eddy_hat_0 = eddy_hat_zero_speed(bd, cb, cmid, ogd, omega_hat, phi_deg);
    let bilge_keel_hat = if lbkl == 0.0 {
        0.0
    } else {
        bilge_keel_hat(bbkb, bd, cb, cmid, lbkl, ogd, omega_hat, phi_deg)
    };

    let (mut wave_hat, mut eddy_hat, mut hull_lift_hat) = (wave_hat_0, eddy_hat_0, 0.0);
    if speed > 0.0 {
        let scale = input.speed_terms_scale;

        let lift = hull_lift_hat(speed, beam, draft, og, lpp, cmid, input.displacement_m3());

        let mut ratio = wave_speed_ratio(omega_rad_s, speed, draft);
        if ratio > input.wave_speed_ratio_cap {
            warnings.push(format!(
                "wave damping speed ratio B_W/B_W0 = {ratio} at U = {speed} m/s capped at {}",
                input.wave_speed_ratio_cap
            ));
            ratio = input.wave_speed_ratio_cap;
        }
        let mut wave_at_speed = wave_hat_0 * ratio;
        if wave_at_speed > input.wave_damping_hat_cap {
            warnings.push(format!(
                "wave damping at U = {speed} m/s, B^_W = {wave_at_speed}, capped at {}",
                input.wave_damping_hat_cap
            ));
            wave_at_speed = input.wave_damping_hat_cap;
        }

        let k = (0.04 * omega_rad_s * lpp / speed).powf(2.0);
        let eddy_at_speed = eddy_hat_0 * (k / (1.0 + k));

        hull_lift_hat = scale * lift;
        wave_hat = wave_hat_0 + scale * (wave_at_speed - wave_hat_0);
        eddy_hat = eddy_hat_0 + scale * (eddy_at_speed - eddy_hat_0);
        if eddy_hat < 0.0 {
            warnings.push(format!(
                "speed_terms_scale {scale} makes the eddy damping negative; set to 0"
            ));
            eddy_hat = 0.0;
        }
    }

    let b44_hat = friction_hat + wave_hat + eddy_hat + bilge_keel_hat + hull_lift_hat;
    Ok(IkedaResult {
        b44_hat,
        friction_hat,
        wave_hat,
        eddy_hat,
        bilge_keel_hat,
        hull_lift_hat,
        b44_n_m_s: b44_hat * input.dimensional_factor_n_m_s(),
        warnings,
    })
}

/// Linear-quadratic roll damping: `K_damp(p) = -(B1 p + B2 |p| p)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollDamping {
    /// Linear coefficient B1 [N m s/rad].
    pub b1_n_m_s: f64,
    /// Quadratic coefficient B2 [N m s^2/rad^2].
    pub b2_n_m_s2: f64,
}

impl RollDamping {
    /// Damping moment about the roll axis for roll rate `p_rad_s` [rad/s]: `-(B1 p + B2 |p| p)` [N m].
    #[inline]
    #[must_use]
    pub fn moment_n_m(&self, p_rad_s: f64) -> f64 {
        -(self.b1_n_m_s + self.b2_n_m_s2 * p_rad_s.abs()) * p_rad_s
    }

    /// Equivalent linear damping at harmonic roll of frequency `omega_rad_s` [rad/s] and amplitude
    /// `roll_amplitude_rad` [rad]: `B1 + (8/(3 pi)) omega phi_a B2` [N m s/rad].
    #[must_use]
    pub fn equivalent_linear_n_m_s(&self, omega_rad_s: f64, roll_amplitude_rad: f64) -> f64 {
        self.b1_n_m_s + EQ_LIN_FACTOR * omega_rad_s * roll_amplitude_rad * self.b2_n_m_s2
    }
}

/// Fits `B44_eq(phi_a) = B1 + (8/(3 pi)) omega phi_a B2` exactly through the method's dimensional equivalent
/// linear damping at the roll amplitudes `phi_1_rad` and `phi_2_rad` [rad], at frequency `omega_rad_s` [rad/s]
/// and the speed in `input`.
///
/// Without bilge keels the method is exactly linear in `phi_a` (friction and wave do not depend on it, eddy is
/// proportional to it), so the fit does not depend on the pair; with bilge keels it does (see
/// [`RollDampingTable::DEFAULT_PHI_1_RAD`]). Warnings of the two evaluations are discarded; call
/// [`simplified_ikeda`] to see them.
///
/// # Errors
/// As [`simplified_ikeda`], and [`RollDampingError::EqualAmplitudes`] when the two amplitudes are equal.
pub fn fit_linear_quadratic(
    input: &IkedaInput,
    omega_rad_s: f64,
    phi_1_rad: f64,
    phi_2_rad: f64,
) -> Result<RollDamping, RollDampingError> {
    positive("phi_1_rad", phi_1_rad)?;
    positive("phi_2_rad", phi_2_rad)?;
    if phi_1_rad == phi_2_rad {
        return Err(RollDampingError::EqualAmplitudes { phi_rad: phi_1_rad });
    }
    let b_1 = simplified_ikeda(input, omega_rad_s, phi_1_rad)?.b44_n_m_s;
    let b_2 = simplified_ikeda(input, omega_rad_s, phi_2_rad)?.b44_n_m_s;
    let b2_n_m_s2 = (b_2 - b_1) / (EQ_LIN_FACTOR * omega_rad_s * (phi_2_rad - phi_1_rad));
    let b1_n_m_s = b_1 - EQ_LIN_FACTOR * omega_rad_s * phi_1_rad * b2_n_m_s2;
    Ok(RollDamping {
        b1_n_m_s,
        b2_n_m_s2,
    })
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
    /// Default smaller fit amplitude, 5 deg [rad].
    ///
    /// 5 and 15 deg bracket the roll amplitudes of interest here (escort heel oscillations; the default tug
    /// reaches deck-edge immersion at 12.6 deg), so the linear-quadratic law interpolates the method rather
    /// than extrapolating it. The choice only matters with bilge keels: without them the method is exactly
    /// linear in the amplitude.
    pub const DEFAULT_PHI_1_RAD: f64 = 5.0 * PI / 180.0;
    /// Default larger fit amplitude, 15 deg [rad] (see [`Self::DEFAULT_PHI_1_RAD`]).
    pub const DEFAULT_PHI_2_RAD: f64 = 15.0 * PI / 180.0;

    /// Table over `speeds_m_s` (strictly increasing, >= 0) [m/s] with the default 5/15 deg amplitude pair, at
    /// roll frequency `omega_rad_s` [rad/s]. `input.speed_m_s` is ignored.
    ///
    /// # Errors
    /// As [`fit_linear_quadratic`], and for an empty or not strictly increasing speed list.
    pub fn new(
        input: &IkedaInput,
        omega_rad_s: f64,
        speeds_m_s: &[f64],
    ) -> Result<Self, RollDampingError> {
        Self::with_amplitudes(
            input,
            omega_rad_s,
            Self::DEFAULT_PHI_1_RAD,
            Self::DEFAULT_PHI_2_RAD,
            speeds_m_s,
        )
    }

    /// Table on `n_nodes` (>= 2) uniformly spaced speeds from 0 to `max_speed_m_s` [m/s] (e.g. 1.2 times the
    /// service speed) with the default amplitude pair.
    ///
    /// # Errors
    /// As [`Self::new`]; `max_speed_m_s` must be finite and > 0.
    pub fn uniform(
        input: &IkedaInput,
        omega_rad_s: f64,
        max_speed_m_s: f64,
        n_nodes: usize,
    ) -> Result<Self, RollDampingError> {
        positive("max_speed_m_s", max_speed_m_s)?;
        let n = n_nodes.max(2);
        let speeds: Vec<f64> = (0..n)
            .map(|i| max_speed_m_s * i as f64 / (n - 1) as f64)
            .collect();
        Self::new(input, omega_rad_s, &speeds)
    }

    /// Table over `speeds_m_s` [m/s] with the fit amplitudes `phi_1_rad`, `phi_2_rad` [rad].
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
        for &speed in speeds_m_s {
            let at_speed = input.with_speed(speed);
            nodes.push(fit_linear_quadratic(
                &at_speed, omega_rad_s, phi_1_rad, phi_2_rad,
            )?);
            for phi in [phi_1_rad, phi_2_rad] {
                for w in simplified_ikeda(&at_speed, omega_rad_s, phi)?.warnings {
                    if !warnings.contains(&w) {
                        warnings.push(w);
                    }
                }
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

    /// `(B1, B2)` at forward speed `|u_m_s|` [m/s], linear between nodes and constant beyond the end nodes.
    /// A NaN speed gives NaN coefficients.
    #[inline]
    #[must_use]
    pub fn at_speed(&self, u_m_s: f64) -> RollDamping {
        let a = u_m_s.abs();
        let s = &self.speeds_m_s;
        let n = s.len();
        if a.is_nan() {
            return RollDamping {
                b1_n_m_s: f64::NAN,
                b2_n_m_s2: f64::NAN,
            };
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
        RollDamping {
            b1_n_m_s: lo.b1_n_m_s + t * (hi.b1_n_m_s - lo.b1_n_m_s),
            b2_n_m_s2: lo.b2_n_m_s2 + t * (hi.b2_n_m_s2 - lo.b2_n_m_s2),
        }
    }

    /// Node speeds [m/s].
    #[must_use]
    pub fn speeds_m_s(&self) -> &[f64] {
        &self.speeds_m_s
    }

    /// `(B1, B2)` at the nodes, in the order of [`Self::speeds_m_s`].
    #[must_use]
    pub fn nodes(&self) -> &[RollDamping] {
        &self.nodes
    }

    /// Roll frequency the table was built for [rad/s].
    #[must_use]
    pub fn omega_rad_s(&self) -> f64 {
        self.omega_rad_s
    }

    /// Fit amplitudes `(phi_1, phi_2)` [rad].
    #[must_use]
    pub fn amplitudes_rad(&self) -> (f64, f64) {
        (self.phi_1_rad, self.phi_2_rad)
    }

    /// Distinct warnings of all evaluations behind the table.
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
    speeds
        .iter()
        .enumerate()
        .all(|(i, &s)| (s - (speeds[0] + step * i as f64)).abs() <= tol)
        .then_some(1.0 / step)
}

fn finite(field: &'static str, value: f64) -> Result<(), RollDampingError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(RollDampingError::NonFinite { field, value })
    }
}

fn positive(field: &'static str, value: f64) -> Result<(), RollDampingError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(RollDampingError::NonPositive { field, value })
    }
}

fn non_negative(field: &'static str, value: f64) -> Result<(), RollDampingError> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(RollDampingError::Negative { field, value })
    }
}

fn positive_or_infinite(field: &'static str, value: f64) -> Result<(), RollDampingError> {
    if value == f64::INFINITY {
        Ok(())
    } else {
        positive(field, value)
    }
}

/// Adds a warning when `value` is outside `[lo, hi]` by more than the reference code's tolerance.
fn check_range(warnings: &mut Vec<String>, name: &str, value: f64, lo: f64, hi: f64) {
    if value - lo < -RANGE_TOLERANCE || hi - value < -RANGE_TOLERANCE {
        warnings.push(format!(
            "{name} = {value} is outside the method's validity range {lo} to {hi}"
        ));
    }
}

// The component functions below follow `calculate_B_F`, `calculate_B_W0`, `calculate_B_E` and `calculate_B_BK`
// of `simplified_ikeda.py` and `B_W_speed_correction_factor_ikeda` and `hull_lift` of `ikeda_speed.py`
// statement by statement (same operation order, `powf` for every power), so that results agree with the
// reference to rounding.

/// Friction `B^_F` (Kato). `phi` in degrees. The density cancels.
#[allow(clippy::too_many_arguments)]
fn friction_hat(
    bd: f64,
    brth: f64,
    cb: f64,
    draft: f64,
    kvc: f64,
    lpp: f64,
    ogd: f64,
    omega: f64,
    phi: f64,
) -> f64 {
    let tw = 2.0 * PI / omega;
    let rf = draft * ((0.887 + 0.145 * cb) * (1.7 + cb * bd) - 2.0 * ogd) / PI;
    let sf = lpp * (1.75 * draft + cb * brth);
    let cf = 1.328 * (3.22 * rf.powf(2.0) * (phi * PI / 180.0).powf(2.0) / (tw * kvc)).powf(-0.5);
    let bf_per_rho = 4.0 / 3.0 / PI * sf * rf.powf(3.0) * (phi * PI / 180.0) * omega * cf;
    bf_per_rho / (lpp * brth.powf(3.0) * draft * cb) * (brth / 2.0 / 9.81).sqrt()
}

/// Wave damping at zero speed `B^_W0`.
fn wave_hat_zero_speed(bd: f64, cb: f64, cmid: f64, ogd: f64, omegahat: f64) -> f64 {
    let x1 = bd;
    let x2 = cb;
    let x3 = cmid;
    let x5 = omegahat;
    let x4 = 1.0 - ogd;
    let a111 = -0.002222 * x1.powf(3.0) + 0.040871 * x1.powf(2.0) - 0.286866 * x1 + 0.599424;
    let a112 = 0.010185 * x1.powf(3.0) - 0.161176 * x1.powf(2.0) + 0.904989 * x1 - 1.641389;
    let a113 = -0.015422 * x1.powf(3.0) + 0.220371 * x1.powf(2.0) - 1.084987 * x1 + 1.834167;
    let a121 = -0.0628667 * x1.powf(4.0) + 0.4989259 * x1.powf(3.0) + 0.52735 * x1.powf(2.0)
        - 10.7918672 * x1
        + 16.616327;
    let a122 = 0.1140667 * x1.powf(4.0) - 0.8108963 * x1.powf(3.0) - 2.2186833 * x1.powf(2.0)
        + 25.1269741 * x1
        - 37.7729778;
    let a123 = -0.0589333 * x1.powf(4.0) + 0.2639704 * x1.powf(3.0) + 3.1949667 * x1.powf(2.0)
        - 21.8126569 * x1
        + 31.4113508;
    let a124 = 0.0107667 * x1.powf(4.0) + 0.0018704 * x1.powf(3.0) - 1.2494083 * x1.powf(2.0)
        + 6.9427931 * x1
        - 10.2018992;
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
    let a31 = -7686.0287 * x2.powf(6.0) + 30131.5678 * x2.powf(5.0) - 49048.9664 * x2.powf(4.0)
        + 42480.7709 * x2.powf(3.0)
        - 20665.147 * x2.powf(2.0)
        + 5355.2035 * x2
        - 577.8827;
    let a32 = 61639.9103 * x2.powf(6.0) - 241201.0598 * x2.powf(5.0) + 392579.5937 * x2.powf(4.0)
        - 340629.4699 * x2.powf(3.0)
        + 166348.6917 * x2.powf(2.0)
        - 43358.7938 * x2
        + 4714.7918;
    let a33 = -130677.4903 * x2.powf(6.0) + 507996.2604 * x2.powf(5.0)
        - 826728.7127 * x2.powf(4.0)
        + 722677.104 * x2.powf(3.0)
        - 358360.7392 * x2.powf(2.0)
        + 95501.4948 * x2
        - 10682.8619;
    let a34 = -110034.6584 * x2.powf(6.0) + 446051.22 * x2.powf(5.0) - 724186.4643 * x2.powf(4.0)
        + 599411.9264 * x2.powf(3.0)
        - 264294.7189 * x2.powf(2.0)
        + 58039.7328 * x2
        - 4774.6414;
    let a35 = 709672.0656 * x2.powf(6.0) - 2803850.2395 * x2.powf(5.0)
        + 4553780.5017 * x2.powf(4.0)
        - 3888378.9905 * x2.powf(3.0)
        + 1839829.259 * x2.powf(2.0)
        - 457313.6939 * x2
        + 46600.823;
    let a36 = -822735.9289 * x2.powf(6.0) + 3238899.7308 * x2.powf(5.0)
        - 5256636.5472 * x2.powf(4.0)
        + 4500543.147 * x2.powf(3.0)
        - 2143487.3508 * x2.powf(2.0)
        + 538548.1194 * x2
        - 55751.1528;
    let a37 = 299122.8727 * x2.powf(6.0) - 1175773.1606 * x2.powf(5.0)
        + 1907356.1357 * x2.powf(4.0)
        - 1634256.8172 * x2.powf(3.0)
        + 780020.9393 * x2.powf(2.0)
        - 196679.7143 * x2
        + 20467.0904;
    let aa311 = (-17.102 * x2.powf(3.0) + 41.495 * x2.powf(2.0) - 33.234 * x2 + 8.8007) * x4
        + 36.566 * x2.powf(3.0)
        - 89.203 * x2.powf(2.0)
        + 71.8 * x2
        - 18.108;
    let aa31 = (-0.3767 * x1.powf(3.0) + 3.39 * x1.powf(2.0) - 10.356 * x1 + 11.588) * aa311;
    let aa32 = -0.0727 * x1.powf(2.0) + 0.7 * x1 - 1.2818;
    let xx4 = x4 - aa32;
    let aa3 = aa31
        * (-1.05584 * xx4.powf(9.0) + 12.688 * xx4.powf(8.0) - 63.70534 * xx4.powf(7.0)
            + 172.84571 * xx4.powf(6.0)
            - 274.05701 * xx4.powf(5.0)
            + 257.68705 * xx4.powf(4.0)
            - 141.40915 * xx4.powf(3.0)
            + 44.13177 * xx4.powf(2.0)
            - 7.1654 * xx4
            - 0.0495 * x1.powf(2.0)
            + 0.4518 * x1
            - 0.61655);
    let a3 = a31 * x4.powf(6.0)
        + a32 * x4.powf(5.0)
        + a33 * x4.powf(4.0)
        + a34 * x4.powf(3.0)
        + a35 * x4.powf(2.0)
        + a36 * x4
        + a37
        + aa3;
    a1 / x5 * (-a2 * (x5.ln() - a3).powf(2.0) / 1.44).exp()
}

/// Eddy damping at zero speed `B^_E0`. `phi` in degrees.
fn eddy_hat_zero_speed(bd: f64, cb: f64, cmid: f64, ogd: f64, omegahat: f64, phi: f64) -> f64 {
    let fe1 = (-0.0182 * cb + 0.0155) * (bd - 1.8).powf(3.0);
    let fe2 = -79.414 * cb.powf(4.0) + 215.695 * cb.powf(3.0) - 215.883 * cb.powf(2.0)
        + 93.894 * cb
        - 14.848;
    let ae = fe1 + fe2;
    let be1 = (3.98 * cb - 5.1525)
        * (-0.2 * bd + 1.6)
        * ogd
        * ((0.9717 * cb.powf(2.0) - 1.55 * cb + 0.723) * ogd + 0.04567 * cb + 0.9408);
    let be2 = (0.25 * ogd + 0.95) * ogd - 219.2 * cb.powf(3.0) + 443.7 * cb.powf(2.0) - 283.3 * cb
        + 59.6;
    let be3 = -15.0 * cb * bd + 46.5 * cb + 11.2 * bd - 28.6;
    let cr = ae * (be1 + be2 * cmid.powf(be3)).exp();
    4.0 * omegahat * phi * PI / 180.0 / (3.0 * PI * cb * bd.powf(3.0)) * cr
}

/// Bilge-keel damping `B^_BK` for a non-zero bilge-keel length. `phi` in degrees.
#[allow(clippy::too_many_arguments)]
fn bilge_keel_hat(
    bbkb: f64,
    bd: f64,
    cb: f64,
    cmid: f64,
    lbkl: f64,
    ogd: f64,
    omegahat: f64,
    phi: f64,
) -> f64 {
    let fbk1 = (-0.3651 * cb + 0.3907) * (bd - 2.83).powf(2.0) - 2.21 * cb + 2.632;
    let fbk2 = 0.00255 * phi.powf(2.0) + 0.122 * phi + 0.4794;
    let fbk3 = (-0.8913 * bbkb.powf(2.0) - 0.0733 * bbkb) * lbkl.powf(2.0)
        + (5.2857 * bbkb.powf(2.0) - 0.01185 * bbkb + 0.00189) * lbkl;
    let abk = fbk1 * fbk2 * fbk3;
    let bbk1 = (5.0 * bbkb + 0.3 * bd - 0.2 * lbkl + 0.00125 * phi.powf(2.0) - 0.0425 * phi - 1.86)
        * ogd;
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
    0.5 * (a2
        + 1.0
        + (a2 - 1.0) * (20.0 * tau - b).tanh()
        + (2.0 * a1 - a2 - 1.0) * (-150.0 * (tau - 0.25).powf(2.0)).exp())
}

/// Hull-lift damping `B^_L` (Journee & Adegeest), nondimensionalised with `disp` [m^3]. The density cancels.
fn hull_lift_hat(v: f64, b: f64, d: f64, og: f64, l: f64, c_mid: f64, disp: f64) -> f64 {
    let lo = 0.3 * d;
    let lr = 0.5 * d;
    let k = 106.0 * (c_mid - 0.91).powf(2.0) - 700.0 * (c_mid - 0.91).powf(3.0);
    let kn = 2.0 * PI * d / l + k * (4.1 * b / l - 0.045);
    let b44l_per_rho =
        1.0 / 2.0 * v * l * d * kn * lo * lr * (1.0 - 1.4 * og / lr + 0.7 * og.powf(2.0) / (lo * lr));
    b44l_per_rho * ((b / (2.0 * GRAVITY_M_S2)).sqrt() / (disp * b.powf(2.0)))
}
