//! `tugsim waves`: realises a sea from its spectrum (`sim/src/waves/`), records the elevation
//! at the origin and prints what the record holds: the realised significant wave height
//! Hs = 4√m0 (m0 the variance of the record) and peak period Tp (the peak of its Welch
//! spectrum), beside the requested ones; the PNG shows the target spectrum and the realised one.
//!
//! The realised spectrum is Welch's (1967) averaged periodogram, "The use of fast Fourier
//! transform for the estimation of power spectra", IEEE Trans. Audio Electroacoust. 15(2):
//! segments of about 16 peak periods [A] (a power of two of samples), a Hann window, 50 %
//! overlap, each segment's mean removed; one-sided, scaled so that its integral is the
//! variance. Sixteen peak periods make the frequency resolution (1/16 of the peak frequency)
//! about twice the spacing of 100 components, so the estimate is a spectrum rather than a comb
//! of lines.
//!
//! Its peak is located by fitting the requested family's shape to it (least squares on ln S,
//! Hs and Tp free, γ held: [`tugsim_sim::waves::fitted_peak_period`]): `tp_s`. The highest bin
//! alone, refined by a parabola through its neighbours, is printed too (`tp_welch_peak_s`);
//! for the flat-topped Pierson–Moskowitz shape it wanders with the ripple that 100 jittered
//! components leave in the estimate (40 seeds of a 3-hour Hs 2 m, Tp 8 s record: a scatter of
//! 4.6 %, 12 % at worst, against 0.3 % and 1.2 % for the fit) [A].

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;
use serde_json::json;
use tugsim_sim::waves::{DEFAULT_COMPONENTS, ENERGY_FRACTION, SpectrumKind, WaveConditions, WaveError, WaveField, fitted_peak_period};

use crate::plot::{Figure, Marker, Panel, Series, Style, save_png};

/// Shortest record accepted, in peak periods [A].
pub const MIN_RECORD_PEAK_PERIODS: f64 = 10.0;
/// Most samples in a record [A] (80 MB of elevations).
pub const MAX_SAMPLES: usize = 10_000_000;
/// Welch segment length, in peak periods [A].
pub const WELCH_SEGMENT_PEAK_PERIODS: f64 = 16.0;

/// The spectral family on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SpectrumArg {
    /// JONSWAP (DNV-RP-C205), peak enhancement --gamma.
    Jonswap,
    /// Pierson-Moskowitz in Hs and Tp.
    Pm,
    /// ITTC 1978 two-parameter, its mean period T1 = 0.772 Tp.
    Ittc,
}

impl From<SpectrumArg> for SpectrumKind {
    fn from(s: SpectrumArg) -> Self {
        match s {
            SpectrumArg::Jonswap => SpectrumKind::Jonswap,
            SpectrumArg::Pm => SpectrumKind::PiersonMoskowitz,
            SpectrumArg::Ittc => SpectrumKind::Ittc,
        }
    }
}

/// The options of `tugsim waves`.
#[derive(clap::Args, Debug, Clone)]
pub struct WavesArgs {
    /// Significant wave height Hs [m].
    #[arg(long, allow_negative_numbers = true)]
    pub hs: f64,
    /// Peak period Tp [s] (for ittc the mean period is T1 = 0.772 Tp).
    #[arg(long, allow_negative_numbers = true)]
    pub tp: f64,
    /// Spectrum.
    #[arg(long, value_enum, default_value = "jonswap")]
    pub spectrum: SpectrumArg,
    /// JONSWAP peak enhancement factor, 1 to 7 (default 3.3).
    #[arg(long, allow_negative_numbers = true)]
    pub gamma: Option<f64>,
    /// Direction the waves come from [deg], nautical (0 from north, 90 from east).
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.0)]
    pub from_deg: f64,
    /// Short-crested sea: cos-2s spreading exponent s (10 wind sea, 75 long swell); long-crested without.
    #[arg(long, allow_negative_numbers = true)]
    pub spreading_s: Option<f64>,
    /// Number of wave components.
    #[arg(long, default_value_t = DEFAULT_COMPONENTS)]
    pub components: usize,
    /// Record length [s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 10_800.0)]
    pub duration_s: f64,
    /// Sampling step of the record [s].
    #[arg(long, allow_negative_numbers = true, default_value_t = 0.5)]
    pub dt_s: f64,
    /// Seed of the frequencies, phases and directions.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Spectrum plot (default runs/waves_<spectrum>_hs<H>_tp<T>.png).
    #[arg(long, value_name = "FILE.png")]
    pub png: Option<PathBuf>,
    /// One JSON object on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The default plot file of a sea state.
pub fn default_png(spectrum: SpectrumKind, hs_m: f64, tp_s: f64) -> PathBuf {
    PathBuf::from("runs").join(format!("waves_{}_hs{hs_m}_tp{tp_s}.png", spectrum.name()))
}

/// A one-sided spectrum estimate: density [m²/Hz] at the frequencies k·df [Hz], k = 0 … L/2.
#[derive(Clone, Debug, PartialEq)]
pub struct Welch {
    /// Bin spacing [Hz].
    pub df_hz: f64,
    /// Density per bin [m²/Hz].
    pub psd: Vec<f64>,
    /// Segment length [samples].
    pub segment: usize,
    /// Segments averaged.
    pub segments: usize,
}

impl Welch {
    /// The frequency of the peak [Hz], refined by a parabola through the highest bin (above
    /// zero frequency) and its neighbours.
    pub fn peak_hz(&self) -> f64 {
        let p = &self.psd;
        let Some(k) = (1..p.len()).max_by(|&a, &b| p[a].total_cmp(&p[b])) else { return f64::NAN };
        if k + 1 >= p.len() {
            return k as f64 * self.df_hz;
        }
        let (a, b, c) = (p[k - 1], p[k], p[k + 1]);
        let den = a - 2.0 * b + c;
        let shift = if den < 0.0 { (0.5 * (a - c) / den).clamp(-0.5, 0.5) } else { 0.0 };
        (k as f64 + shift) * self.df_hz
    }

    /// The integral of the density, Σ psd·df [m²] (the variance of the record).
    pub fn m0(&self) -> f64 {
        self.psd.iter().sum::<f64>() * self.df_hz
    }

    /// The mean period Tm01 = m0/m1 [s] (m1 = Σ f·psd·df).
    pub fn mean_period_s(&self) -> f64 {
        let m1: f64 = self.psd.iter().enumerate().map(|(k, p)| k as f64 * self.df_hz * p).sum::<f64>() * self.df_hz;
        self.m0() / m1
    }

    /// The estimate as S(ω) [m²·s/rad] at ω = 2π·k·df [rad/s].
    pub fn omega_density(&self) -> Vec<(f64, f64)> {
        self.psd.iter().enumerate().map(|(k, p)| (2.0 * PI * k as f64 * self.df_hz, p / (2.0 * PI))).collect()
    }
}

/// Welch's averaged periodogram of `x` sampled every `dt_s`, segments of `segment` samples
/// (Hann window, 50 % overlap, mean removed per segment). `segment` must be at least 4 and at
/// most `x.len()`.
pub fn welch(x: &[f64], dt_s: f64, segment: usize) -> Result<Welch> {
    if segment < 4 || segment > x.len() {
        bail!("a Welch segment of {segment} samples does not fit a record of {} samples", x.len());
    }
    let fs = 1.0 / dt_s;
    let window: Vec<f64> = (0..segment).map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos()).collect();
    let u: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::<f64>::new().plan_fft_forward(segment);
    let mut buf = vec![Complex::new(0.0, 0.0); segment];
    let mut psd = vec![0.0; segment / 2 + 1];
    let hop = (segment / 2).max(1);
    let mut segments = 0usize;
    let mut start = 0;
    while start + segment <= x.len() {
        let seg = &x[start..start + segment];
        let mean = seg.iter().sum::<f64>() / segment as f64;
        for ((b, v), w) in buf.iter_mut().zip(seg).zip(&window) {
            *b = Complex::new((v - mean) * w, 0.0);
        }
        fft.process(&mut buf);
        for (k, p) in psd.iter_mut().enumerate() {
            // One-sided: the negative frequencies folded in, except at 0 and Nyquist.
            let fold = if k == 0 || 2 * k == segment { 1.0 } else { 2.0 };
            *p += fold * buf[k].norm_sqr() / (fs * u);
        }
        segments += 1;
        start += hop;
    }
    for p in &mut psd {
        *p /= segments as f64;
    }
    Ok(Welch { df_hz: fs / segment as f64, psd, segment, segments })
}

/// The Welch segment for a record of `samples` at `dt_s` and a peak period `tp_s`: the power
/// of two of samples nearest to 16 peak periods, no longer than the record.
pub fn welch_segment(samples: usize, tp_s: f64, dt_s: f64) -> usize {
    let target = (WELCH_SEGMENT_PEAK_PERIODS * tp_s / dt_s).max(4.0);
    let nearest = 2f64.powf(target.log2().round()).min(f64::from(u32::MAX)) as usize;
    let fits = if samples >= 4 { 1usize << (usize::BITS - 1 - samples.leading_zeros()) } else { 4 };
    nearest.clamp(4, fits.max(4))
}

/// What `tugsim waves` found.
#[derive(Clone, Debug)]
pub struct Realised {
    /// The sea.
    pub field: WaveField,
    /// The record's Hs = 4√(variance) [m].
    pub hs_m: f64,
    /// The record's Tp, the peak of the family's spectrum fitted to its Welch spectrum [s].
    pub tp_s: f64,
    /// The period of the Welch spectrum's highest bin, refined by a parabola [s].
    pub tp_welch_peak_s: f64,
    /// The record's Welch spectrum.
    pub welch: Welch,
}

fn option_of(field: &str) -> &'static str {
    match field {
        "hs_m" => "--hs",
        "tp_s" => "--tp",
        "gamma" => "--gamma",
        "from_deg" => "--from-deg",
        "spreading_s" => "--spreading-s",
        "components" => "--components",
        _ => "option",
    }
}

/// Checks the options, realises the sea and analyses its record at the origin.
pub fn realise(a: &WavesArgs) -> Result<Realised> {
    let kind = SpectrumKind::from(a.spectrum);
    if a.gamma.is_some() && kind != SpectrumKind::Jonswap {
        bail!("--gamma applies to the JONSWAP spectrum only (--spectrum jonswap), not to --spectrum {}", kind.name());
    }
    let conditions = WaveConditions {
        spectrum: kind,
        hs_m: a.hs,
        tp_s: a.tp,
        gamma: a.gamma,
        from_deg: a.from_deg,
        spreading_s: a.spreading_s,
        components: a.components,
        seed: a.seed,
    };
    let field = WaveField::new(&conditions).map_err(|e| match e {
        WaveError::Field { field, value, expected } => anyhow!("{} {value}: expected {expected}", option_of(field)),
    })?;
    let min_duration = MIN_RECORD_PEAK_PERIODS * a.tp;
    if !(a.duration_s.is_finite() && a.duration_s >= min_duration) {
        bail!("--duration-s {}: expected a record of at least {MIN_RECORD_PEAK_PERIODS} peak periods ({min_duration} s)", a.duration_s);
    }
    let (_, omega_hi) = field.omega_range();
    let dt_max = PI / omega_hi;
    if !(a.dt_s.is_finite() && a.dt_s > 0.0 && a.dt_s <= dt_max) {
        bail!(
            "--dt-s {}: expected a sampling step above 0 s that resolves the shortest wave component ({omega_hi:.3} rad/s): at most {dt_max:.3} s",
            a.dt_s
        );
    }
    let samples = (a.duration_s / a.dt_s).round();
    if samples > MAX_SAMPLES as f64 {
        bail!("--duration-s {} at --dt-s {}: {samples} samples, expected at most {MAX_SAMPLES}", a.duration_s, a.dt_s);
    }
    let samples = samples as usize;
    let record: Vec<f64> = (0..samples).map(|i| field.elevation(0.0, 0.0, i as f64 * a.dt_s)).collect();
    let mean = record.iter().sum::<f64>() / samples as f64;
    let variance = record.iter().map(|e| (e - mean) * (e - mean)).sum::<f64>() / samples as f64;
    let welch = welch(&record, a.dt_s, welch_segment(samples, a.tp, a.dt_s))?;
    let tp_welch_peak_s = 1.0 / welch.peak_hz();
    let spectrum = field.spectrum().copied().ok_or_else(|| anyhow!("no sea was realised"))?;
    let tp_s = fitted_peak_period(spectrum.kind(), spectrum.gamma(), &welch.omega_density())
        .ok_or_else(|| anyhow!("the record's spectrum has no peak to fit (a record of {} s every {} s)", a.duration_s, a.dt_s))?;
    Ok(Realised { field, hs_m: 4.0 * variance.sqrt(), tp_s, tp_welch_peak_s, welch })
}

/// `tugsim waves`.
pub fn waves(a: &WavesArgs) -> Result<()> {
    let r = realise(a)?;
    let Some(spectrum) = r.field.spectrum().copied() else { bail!("no sea was realised") };
    let kind = spectrum.kind();
    let png = a.png.clone().unwrap_or_else(|| default_png(kind, a.hs, a.tp));
    if let Some(dir) = png.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| anyhow!("creating {}: {e}", dir.display()))?;
    }
    write_png(&r, a, &png)?;
    let (lo, hi) = r.field.omega_range();
    let gamma = spectrum.gamma();
    // The target's mean period over the discretised range (the components hold no more).
    let target_tm01 = 2.0 * PI * spectrum.moment_between(0, lo, hi) / spectrum.moment_between(1, lo, hi);
    if a.json {
        let j = json!({
            "hs_m": r.hs_m,
            "tp_s": r.tp_s,
            "hs_requested_m": a.hs,
            "tp_requested_s": a.tp,
            "tp_welch_peak_s": r.tp_welch_peak_s,
            "tm01_s": r.welch.mean_period_s(),
            "tm01_target_s": target_tm01,
            "spectrum": kind.name(),
            "gamma": gamma,
            "ittc_t1_s": spectrum.ittc_t1_s(),
            "from_deg": a.from_deg,
            "spreading_s": a.spreading_s,
            "seed": a.seed,
            "components": a.components,
            "omega_min_rad_s": lo,
            "omega_max_rad_s": hi,
            "energy_fraction": ENERGY_FRACTION,
            "m0_target_m2": spectrum.moment(0),
            "m0_components_m2": r.field.m0(),
            "m0_record_m2": r.hs_m * r.hs_m / 16.0,
            "duration_s": a.duration_s,
            "dt_s": a.dt_s,
            "welch_segment_s": r.welch.segment as f64 * a.dt_s,
            "welch_segments": r.welch.segments,
            "png": png.display().to_string(),
        });
        println!("{}", serde_json::to_string_pretty(&j)?);
        return Ok(());
    }
    let shape = match kind {
        SpectrumKind::Jonswap => format!("{}, gamma {gamma}", kind.title()),
        SpectrumKind::Ittc => format!("{}, T1 {:.3} s", kind.title(), spectrum.ittc_t1_s().unwrap_or(f64::NAN)),
        SpectrumKind::PiersonMoskowitz => kind.title().to_string(),
    };
    let crests = a.spreading_s.map_or_else(|| "long-crested".to_string(), |s| format!("short-crested, cos-2s spreading s = {s}"));
    println!("{shape}: Hs {} m, Tp {} s, waves from {}° ({crests})", a.hs, a.tp, a.from_deg);
    println!(
        "  {} components over {lo:.3}-{hi:.3} rad/s ({:.1} % of m0), seed {}; record at the origin: {} s every {} s",
        a.components,
        100.0 * ENERGY_FRACTION,
        a.seed,
        a.duration_s,
        a.dt_s
    );
    let pct = |v: f64, w: f64| 100.0 * (v / w - 1.0);
    println!(
        "  realised: hs_m {:.3} ({:+.1} %), tp_s {:.2} ({:+.1} %; the highest Welch bin {:.2} s), Tm01 {:.2} s (target {:.2} s over the range)",
        r.hs_m,
        pct(r.hs_m, a.hs),
        r.tp_s,
        pct(r.tp_s, a.tp),
        r.tp_welch_peak_s,
        r.welch.mean_period_s(),
        target_tm01
    );
    let k = a.tp / a.hs.sqrt();
    if kind == SpectrumKind::Jonswap && !(3.6..=5.0).contains(&k) {
        println!("  note: Tp/sqrt(Hs) = {k:.2}, outside 3.6-5 where DNV-RP-C205 takes JONSWAP as a reasonable model");
    }
    println!("  spectrum plot: {}", png.display());
    Ok(())
}

/// The target spectrum and the record's Welch spectrum on one plot, both in m²·s/rad over ω.
fn write_png(r: &Realised, a: &WavesArgs, path: &Path) -> Result<()> {
    let Some(spectrum) = r.field.spectrum() else { bail!("no sea was realised") };
    let (_, hi) = r.field.omega_range();
    let nyquist = PI / a.dt_s;
    let x_max = (1.25 * hi).max(2.5 * spectrum.peak_omega()).min(nyquist);
    let target: Vec<(f64, f64)> = (0..=600).map(|i| x_max * f64::from(i) / 600.0).map(|w| (w, spectrum.density(w))).collect();
    let realised: Vec<(f64, f64)> = r.welch.omega_density().into_iter().take_while(|(w, _)| *w <= x_max).collect();
    let mut panel = Panel::new("", "ω [rad/s]", "S(ω) [m²·s/rad]");
    panel.x_range = Some((0.0, x_max));
    panel.series.push(Series::new(format!("target {}", spectrum.kind().title()), target, Style::Line));
    panel.series.push(Series::new(
        format!("realised at the origin (Welch, {} segments of {} s)", r.welch.segments, r.welch.segment as f64 * a.dt_s),
        realised,
        Style::Line,
    ));
    let wp = 2.0 * PI / r.tp_s;
    panel.markers.push(Marker::new((wp, spectrum.density(wp)), format!("realised Tp {:.2} s", r.tp_s)));
    let family = match spectrum.kind() {
        SpectrumKind::Jonswap => format!("JONSWAP γ {}", spectrum.gamma()),
        SpectrumKind::PiersonMoskowitz => "PM".to_string(),
        SpectrumKind::Ittc => "ITTC".to_string(),
    };
    let title = format!(
        "{family}, Hs {} m, Tp {} s, seed {}, {} components: realised Hs {:.2} m, Tp {:.2} s over {} s",
        a.hs, a.tp, a.seed, a.components, r.hs_m, r.tp_s, a.duration_s
    );
    save_png(&Figure::new(title, vec![panel]), path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn welch_integrates_to_the_variance_and_finds_a_sine_s_frequency() {
        let dt = 0.5;
        let f0 = 0.1234;
        let x: Vec<f64> = (0..20_000).map(|i| 1.5 * (2.0 * PI * f0 * i as f64 * dt + 0.3).cos()).collect();
        let w = welch(&x, dt, 1024).unwrap();
        // The variance of a sine of amplitude a is a²/2.
        assert!((w.m0() / (1.5 * 1.5 / 2.0) - 1.0).abs() < 0.01, "{}", w.m0());
        assert!((w.peak_hz() / f0 - 1.0).abs() < 0.002, "{}", w.peak_hz());
        assert!(welch(&x, dt, 40_000).is_err());
    }

    #[test]
    fn the_segment_is_about_sixteen_peak_periods_and_fits() {
        assert_eq!(welch_segment(21_600, 8.0, 0.5), 256);
        assert_eq!(welch_segment(100, 8.0, 0.5), 64);
        assert_eq!(welch_segment(21_600, 14.0, 0.5), 512);
    }
}
