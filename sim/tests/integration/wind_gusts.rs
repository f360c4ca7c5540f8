//! Gusts (`[environment] wind = { …, gusts = "npd" | "harris", seed = n }`, `wind/gusts.rs`):
//! the spectra at a point against hand values, the realised records against the spectra
//! (variance, Welch bands, hourly means), the seeds, and a gusty run in the world (bit-identical
//! twice, the CSV's speed, `set_wind` keeping the gusts).

use std::f64::consts::PI;

use tugsim_sim::command::Command;
use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;
use tugsim_sim::units::kn_to_m_s;
use tugsim_sim::wind::gusts::{
    GUST_COMPONENTS, GUST_F_HI_HZ, GUST_F_LO_HZ, GustConditions, GustSpectrum, Gusts, harris_density, harris_kappa, npd_density,
};

use crate::common::asset;

/// 30 kn, the example: the 1-hour mean at 10 m [m/s].
fn u30() -> f64 {
    kn_to_m_s(30.0)
}

/// ∫ S df over [lo, hi] by Simpson's rule in ln f (S·f d ln f), 4000 panels: independent of the
/// gust module's own discretisation.
fn band_integral(spectrum: GustSpectrum, mean: f64, lo: f64, hi: f64) -> f64 {
    let n = 4000;
    let (a, b) = (lo.ln(), hi.ln());
    let h = (b - a) / n as f64;
    let g = |x: f64| {
        let f = x.exp();
        spectrum.density(f, mean) * f
    };
    let mut s = g(a) + g(b);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * g(a + i as f64 * h);
    }
    s * h / 3.0
}

/// The fluctuation u(t) sampled every `dt` for `duration` seconds.
fn record(g: &Gusts, dt: f64, duration: f64) -> Vec<f64> {
    let n = (duration / dt).round() as usize;
    (0..n).map(|i| g.fluctuation_m_s(i as f64 * dt)).collect()
}

fn mean_and_variance(x: &[f64]) -> (f64, f64) {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    (m, x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / x.len() as f64)
}

/// In-place radix-2 FFT (length a power of two).
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (s, c) = (ang * k as f64).sin_cos();
                let (a, b) = (start + k, start + k + len / 2);
                let (tr, ti) = (re[b] * c - im[b] * s, re[b] * s + im[b] * c);
                re[b] = re[a] - tr;
                im[b] = im[a] - ti;
                re[a] += tr;
                im[a] += ti;
            }
        }
        len <<= 1;
    }
}

/// Welch's one-sided density [m²/s²/Hz] of `x` sampled every `dt`: Hann window, segments of
/// `seg` samples, 50 % overlap, mean removed per segment. Returns (df, psd).
fn welch(x: &[f64], dt: f64, seg: usize) -> (f64, Vec<f64>) {
    let w: Vec<f64> = (0..seg).map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / seg as f64).cos()).collect();
    let u: f64 = w.iter().map(|v| v * v).sum();
    let mut psd = vec![0.0; seg / 2 + 1];
    let mut count = 0;
    let mut start = 0;
    while start + seg <= x.len() {
        let s = &x[start..start + seg];
        let m = s.iter().sum::<f64>() / seg as f64;
        let mut re: Vec<f64> = s.iter().zip(&w).map(|(v, w)| (v - m) * w).collect();
        let mut im = vec![0.0; seg];
        fft(&mut re, &mut im);
        for (k, p) in psd.iter_mut().enumerate() {
            let fold = if k == 0 || 2 * k == seg { 1.0 } else { 2.0 };
            *p += fold * (re[k] * re[k] + im[k] * im[k]) * dt / u;
        }
        count += 1;
        start += seg / 2;
    }
    for p in &mut psd {
        *p /= count as f64;
    }
    (1.0 / (seg as f64 * dt), psd)
}

#[test]
fn the_npd_and_harris_spectra_at_one_point_are_the_hand_computed_values() {
    // NPD, U0 = 20 m/s, z = 10 m, f = 0.01 Hz:
    //   f̃ = 172 · 0.01 · 2^(−0.75) = 1.72 · 0.594604 = 1.022718
    //   f̃^0.468 = exp(0.468 · ln 1.022718) = exp(0.468 · 0.022464) = 1.010569
    //   (1 + 1.010569)^(5/(3·0.468)) = 2.010569^3.561254 = exp(3.561254 · 0.698418) = 12.02806
    //   S = 320 · 2² · 1 / 12.02806 = 1280 / 12.02806 = 106.418 m²/s²/Hz
    let s = npd_density(0.01, 20.0, 10.0);
    assert!((s - 106.418).abs() < 1e-3, "NPD S(0.01 Hz; 20 m/s, 10 m) = {s}");
    // At 40 m the height factors enter: (z/10)^0.45 = 4^0.45 = 1.866066 on the level and
    // (z/10)^(2/3) = 4^(2/3) = 2.519842 on f̃ = 1.022718 · 2.519842 = 2.577088;
    // f̃^0.468 = exp(0.468 · 0.946660) = 1.557430; 2.557430^3.561254 = exp(3.561254 · 0.939003)
    // = 28.33300; S = 1280 · 1.866066 / 28.33300 = 84.303 m²/s²/Hz.
    let s40 = npd_density(0.01, 20.0, 40.0);
    assert!((s40 - 84.303).abs() < 1e-3, "NPD S(0.01 Hz; 20 m/s, 40 m) = {s40}");
    // Harris, U10 = 20 m/s, f = 0.01 Hz: κ = (0.4/ln(10/0.001))² = (0.4/9.210340)² = 1.886117e-3,
    //   x = 1800 · 0.01 / 20 = 0.9, (2 + 0.81)^(5/6) = 2.365494,
    //   S = 4 · 1.886117e-3 · 1800 · 20 / 2.365494 = 271.6008 / 2.365494 = 114.818 m²/s²/Hz
    assert!((harris_kappa() - 1.886117e-3).abs() < 1e-9);
    let h = harris_density(0.01, 20.0);
    assert!((h - 114.818).abs() < 1e-3, "Harris S(0.01 Hz; 20 m/s) = {h}");
    // The NPD variance over all frequencies, in closed form 320·(U0/10)^2.75·B(1/n, 2/(3n))/(172n)
    // = 1.0553·(U0/10)^2.75 (Γ(2.13675)·Γ(1.42450)/Γ(3.56125) = 1.06575 · 0.88620 / 3.55787 =
    // 0.26546), against the quadrature.
    let all = band_integral(GustSpectrum::Npd, 20.0, 1e-9, 1e5);
    let closed = 1.0553 * 2f64.powf(2.75);
    assert!((all / closed - 1.0).abs() < 2e-3, "∫S df = {all}, closed form {closed}");
}

#[test]
fn the_realised_variance_is_the_spectrum_s_over_the_modelled_band() {
    // 48 hours every 0.5 s (Nyquist 1 Hz, above the 0.5 Hz top of the gusts), against ∫S df over
    // the modelled band by quadrature. A record's variance is Σ a²/2 plus the cross terms of
    // component pairs closer in frequency than about 1/T (5.8e-6 Hz for 48 h): only the lowest
    // few are (their spacing is 1.0e-5 Hz at 1/3600 Hz), and the discretisation Σ S(f_k)Δf_k
    // itself is an unbiased estimate of the band. Measured over six records: below 0.3 %; 2 %.
    for spectrum in [GustSpectrum::Npd, GustSpectrum::Harris] {
        let target = band_integral(spectrum, u30(), GUST_F_LO_HZ, GUST_F_HI_HZ);
        for seed in [1, 7, 12345] {
            let g = Gusts::new(GustConditions { spectrum, seed }, u30());
            let (_, var) = mean_and_variance(&record(&g, 0.5, 48.0 * 3600.0));
            let ratio = var / target;
            println!("{}: seed {seed}: variance {var:.4} m²/s², ∫S df {target:.4}, ratio {ratio:.4}", spectrum.name());
            assert!((ratio - 1.0).abs() < 0.02, "{} seed {seed}: variance {var} against ∫S df {target}", spectrum.name());
            // The discretisation itself, Σ S(f_k)Δf_k, is an unbiased estimate of the band.
            assert!((g.variance() / target - 1.0).abs() < 0.01, "Σ a²/2 = {} against {target}", g.variance());
        }
    }
    // NPD at 30 kn: σ_u over the band, and the point variance the band leaves out.
    let band = band_integral(GustSpectrum::Npd, u30(), GUST_F_LO_HZ, GUST_F_HI_HZ);
    let all = band_integral(GustSpectrum::Npd, u30(), 1e-9, 1e5);
    println!("NPD 30 kn: σ_u {:.3} m/s over the band ({:.1} % of the point variance {all:.3})", band.sqrt(), 100.0 * band / all);
}

#[test]
fn the_realised_spectrum_follows_npd_band_by_band() {
    // Welch (Hann, 2^15 samples = 4.6 h segments, df = 6.1e-5 Hz, 50 % overlap, 20 segments) of
    // 48 h every 0.5 s, summed over 8 bands of 20 log bins each (a factor 2.12 in f) from 1.2e-3
    // to 0.5 Hz, against ∫S df over each band (quadrature): the spectrum's shape over 2.6
    // decades. The band edges are the components' bin edges, so no component's bin straddles
    // one; the lowest 40 bins (below 1.2e-3 Hz) hold only 16 Welch bins and are left to the
    // variance test. What is left is the Hann main lobe (±2 Welch bins, ±1.2e-4 Hz) of a line
    // beside a band edge spilling across it: each line carries about 1/20 of its band, at most
    // half of it spills, so ≤ 2.5 % per edge; below 1.2e-2 Hz lines lie within the lobe's reach
    // of an edge often (their spacing, 0.0375·f, is 2–8 lobe widths) and below 5e-3 Hz they beat
    // within a segment: tolerance 6 % there (measured up to 4.5 % over three seeds). Above
    // 1.2e-2 Hz the spacing is ≥ 4·10⁻⁴ Hz, the lobe a small part of it, so a spill is rare but
    // still bounded by the 2.5 % of one edge: 3 % (measured ≤ 0.2 %). The whole range
    // 1.2e-3–0.5 Hz, where only the two outer edges spill (a line there is 1/160 of it): 1 %
    // (measured ≤ 0.2 %).
    let (dt, seg) = (0.5, 1 << 15);
    let d_ln = (GUST_F_HI_HZ / GUST_F_LO_HZ).ln() / GUST_COMPONENTS as f64;
    let edge = |k: usize| GUST_F_LO_HZ * (k as f64 * d_ln).exp();
    let mut worst: (f64, f64) = (0.0, 0.0);
    for seed in [7, 99, 2024] {
        let g = Gusts::new(GustConditions { spectrum: GustSpectrum::Npd, seed }, u30());
        let (df, psd) = welch(&record(&g, dt, 48.0 * 3600.0), dt, seg);
        let mut total = (0.0, 0.0);
        for b in 2..10 {
            let (lo, hi) = (edge(20 * b), edge(20 * (b + 1)));
            let target = band_integral(GustSpectrum::Npd, u30(), lo, hi);
            // Welch bins whose centre is in [lo, hi) (above 0.5 Hz there is nothing to leak from).
            let hi_bins = if b == 9 { 2.0 * hi } else { hi };
            let got: f64 = psd.iter().enumerate().filter(|(k, _)| (lo..hi_bins).contains(&(*k as f64 * df))).map(|(_, p)| p * df).sum();
            let ratio = got / target;
            total = (total.0 + got, total.1 + target);
            println!("seed {seed}: band {lo:.3e}–{hi:.3e} Hz: Welch {got:.5}, ∫S df {target:.5}, ratio {ratio:.4}");
            let tolerance = if lo < 1.2e-2 { 0.06 } else { 0.03 };
            if lo < 1.2e-2 {
                worst.0 = worst.0.max((ratio - 1.0).abs());
            } else {
                worst.1 = worst.1.max((ratio - 1.0).abs());
            }
            assert!((ratio - 1.0).abs() < tolerance, "seed {seed}, band {lo}–{hi} Hz: Welch {got} against ∫S df {target}");
        }
        println!("seed {seed}: 1.2e-3–0.5 Hz: Welch {:.4}, ∫S df {:.4}, ratio {:.4}", total.0, total.1, total.0 / total.1);
        assert!((total.0 / total.1 - 1.0).abs() < 0.01, "seed {seed}: Welch {} against ∫S df {} over 1.2e-3–0.5 Hz", total.0, total.1);
    }
    println!("worst band: {:.2} % below 1.2e-2 Hz, {:.2} % above", 100.0 * worst.0, 100.0 * worst.1);
}

#[test]
fn hourly_means_are_the_mean_speed() {
    // The mean of U(t) over an hour T departs from U_mean by the hour's mean of u, whose variance
    // is ∫ S(f)·sinc²(πfT) df over the band (each component's hourly mean is a·sinc(πfT)·cos(…)):
    // σ_T = 0.06 m/s, 0.4 % of 30 kn. Every one of 48 hours within 4 σ_T, their rms within a factor
    // 1.6 of σ_T (a χ² of 48 degrees of freedom: rms/σ_T in [0.8, 1.2] at 99 %; the hours share
    // the slowest components, so wider), the 48-hour mean within 0.2 % of U_mean (its own σ, from
    // sinc² ≤ (π·48)⁻² at 1/3600 Hz, is about 0.02 %).
    let t = 3600.0;
    let g = Gusts::new(GustConditions { spectrum: GustSpectrum::Npd, seed: 7 }, u30());
    let sinc2 = |f: f64| {
        let x = PI * f * t;
        (x.sin() / x).powi(2)
    };
    // ∫ S·sinc² by Simpson in f on a fine grid (sinc² oscillates with period 1/T in f).
    let n = 200_000;
    let h = (GUST_F_HI_HZ - GUST_F_LO_HZ) / n as f64;
    let f_at = |i: usize| GUST_F_LO_HZ + i as f64 * h;
    let integrand = |f: f64| GustSpectrum::Npd.density(f, u30()) * sinc2(f);
    let mut s = integrand(f_at(0)) + integrand(f_at(n));
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * integrand(f_at(i));
    }
    let sigma_t = (s * h / 3.0).sqrt();
    let dt = 0.5;
    let per_hour = (t / dt) as usize;
    let means: Vec<f64> =
        (0..48).map(|hour| (0..per_hour).map(|i| g.speed_m_s(hour as f64 * t + i as f64 * dt)).sum::<f64>() / per_hour as f64).collect();
    let dev: Vec<f64> = means.iter().map(|m| m - u30()).collect();
    let rms = (dev.iter().map(|d| d * d).sum::<f64>() / dev.len() as f64).sqrt();
    let worst = dev.iter().fold(0.0f64, |a, d| a.max(d.abs()));
    let overall = means.iter().sum::<f64>() / means.len() as f64;
    println!("hourly means: σ_T {sigma_t:.4} m/s, rms {rms:.4}, worst {worst:.4}, 48-h mean {overall:.4} (U {:.4})", u30());
    assert!(worst < 4.0 * sigma_t, "an hour's mean {worst} m/s off, σ_T = {sigma_t}");
    assert!(rms > sigma_t / 1.6 && rms < 1.6 * sigma_t, "rms {rms} against σ_T {sigma_t}");
    assert!((overall / u30() - 1.0).abs() < 0.002, "48-h mean {overall} against {}", u30());
    assert!(means.iter().all(|m| m.is_finite()));
}

#[test]
fn identical_seeds_give_identical_gusts_and_different_seeds_differ() {
    let c = |spectrum, seed| GustConditions { spectrum, seed };
    let a = Gusts::new(c(GustSpectrum::Npd, 7), u30());
    let b = Gusts::new(c(GustSpectrum::Npd, 7), u30());
    let other = Gusts::new(c(GustSpectrum::Npd, 8), u30());
    let ra = record(&a, 0.7, 2000.0);
    let rb = record(&b, 0.7, 2000.0);
    let ro = record(&other, 0.7, 2000.0);
    assert!(ra.iter().zip(&rb).all(|(x, y)| x.to_bits() == y.to_bits()), "the same seed must give the same record, bit for bit");
    let diff = ra.iter().zip(&ro).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    assert!(diff > 1.0, "seeds 7 and 8 give records within {diff} m/s");
    // The frequencies and phases belong to the seed, the amplitudes to the spectrum and mean.
    let harris = Gusts::new(c(GustSpectrum::Harris, 7), 2.0 * u30());
    for (p, q) in a.components().iter().zip(harris.components()) {
        assert_eq!((p.f_hz.to_bits(), p.phase_rad.to_bits()), (q.f_hz.to_bits(), q.phase_rad.to_bits()));
    }
    // The gusts do not reuse the waves' random streams: a sea of the same seed has other phases.
    let sea = tugsim_sim::waves::WaveField::new(&tugsim_sim::waves::WaveConditions {
        seed: 7,
        ..tugsim_sim::waves::WaveConditions::new(tugsim_sim::waves::SpectrumKind::Jonswap, 2.0, 8.0)
    })
    .expect("sea");
    assert!(sea.components().iter().zip(a.components()).all(|(w, g)| w.phase.to_bits() != g.phase_rad.to_bits()));
}

/// A one-vessel scenario (the tug, stopped, heading north) with `wind` (TOML inline table body)
/// and `events` (TOML lines).
fn gusty_run(wind: &str, events: &str, tag: &str) -> Run {
    let dir = std::env::temp_dir().join(format!("tugsim-gusts-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = asset("vessels/tugs/rastar_3200w.toml").display().to_string().replace('\\', "/");
    let text = format!(
        "[scenario]\nname = \"gusts\"\nduration_s = 200.0\ndt_s = 0.02\noutput_interval_s = 1.0\n\n\
         [[vessel]]\nname = \"v\"\nfile = \"{file}\"\n[vessel.initial]\nspeed_kn = 0.0\npropeller_rpm = 0.0\n\n\
         [environment]\nwind = {{ {wind} }}\n\n{events}\n"
    );
    let path = dir.join("gusts.toml");
    std::fs::write(&path, text).expect("write");
    Run::new(&read_scenario(&path).expect("scenario")).expect("world")
}

fn run_for(run: &mut Run, t: f64) {
    while run.world.time_s() < t - 1e-9 {
        run.step().expect("step");
    }
}

#[test]
fn a_gusty_run_is_bit_identical_twice_and_its_csv_speed_is_the_gust_speed() {
    let wind = "speed_kn = 35.0, from_deg = 90.0, gusts = \"npd\", seed = 7";
    let mut a = gusty_run(wind, "", "a");
    let mut b = gusty_run(wind, "", "b");
    let mut steady = gusty_run("speed_kn = 35.0, from_deg = 90.0", "", "steady");
    let names = a.world.channel_names();
    let col = names.iter().position(|n| n == "wind_speed_kn").expect("wind_speed_kn column");
    let mut row = Vec::new();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    while a.world.time_s() < 120.0 {
        a.step().expect("step");
        b.step().expect("step");
        steady.step().expect("step");
        a.world.channel_values(&mut row);
        let g = a.world.gusts().expect("gusts");
        let expected = tugsim_sim::units::m_s_to_kn(g.speed_m_s(a.world.time_s()));
        assert_eq!(row[col].to_bits(), expected.to_bits(), "CSV wind speed at {} s", a.world.time_s());
        assert_eq!(a.world.wind_speed_m_s().to_bits(), g.speed_m_s(a.world.time_s()).to_bits());
        lo = lo.min(row[col]);
        hi = hi.max(row[col]);
    }
    let (xa, xb, xs) = (a.world.vessel_state(0), b.world.vessel_state(0), steady.world.vessel_state(0));
    assert!(xa.iter().zip(xb).all(|(p, q)| p.to_bits() == q.to_bits()), "two gusty runs differ: {xa:?} {xb:?}");
    assert!((xa[1] - xs[1]).abs() > 1e-3 || (xa[3] - xs[3]).abs() > 1e-5, "the gusts change nothing: {xa:?} {xs:?}");
    // The mean stays the scenario's; the speed moves about it.
    assert_eq!(a.world.wind(), Some((kn_to_m_s(35.0), 90f64.to_radians())));
    assert!(hi - lo > 1.0 && lo > 0.0, "wind speed in the CSV over 120 s: {lo}–{hi} kn");
    println!("gusty 35 kn over 120 s: {lo:.1}–{hi:.1} kn; drift {:.2} m (steady {:.2} m)", xa[1], xs[1]);
}

#[test]
fn set_wind_keeps_the_gusts_scaled_to_the_new_mean_and_calm_keeps_them_for_later() {
    let mut run = gusty_run("speed_kn = 30.0, from_deg = 45.0, gusts = \"harris\", seed = 3", "", "set");
    let before = run.world.gusts().expect("gusts").clone();
    run_for(&mut run, 5.0);
    run.world.apply_now(Command::SetWind { speed_kn: 15.0, from_deg: 200.0 }).expect("set_wind");
    let after = run.world.gusts().expect("gusts kept").clone();
    assert_eq!(after.conditions(), before.conditions());
    assert!((after.mean_m_s() - kn_to_m_s(15.0)).abs() < 1e-12);
    for (p, q) in before.components().iter().zip(after.components()) {
        assert_eq!((p.f_hz.to_bits(), p.phase_rad.to_bits()), (q.f_hz.to_bits(), q.phase_rad.to_bits()));
        // Harris: S ∝ U at low frequency, so the amplitudes scale with the new mean's spectrum.
        let expected = (2.0 * GustSpectrum::Harris.density(q.f_hz, kn_to_m_s(15.0)) * q.df_hz).sqrt();
        assert!((q.amplitude_m_s - expected).abs() <= 1e-12 * expected.max(1e-9));
    }
    assert!(
        after.variance() < 0.5 * before.variance(),
        "half the mean, less than half the variance (Harris ∝ U²): {} {}",
        after.variance(),
        before.variance()
    );
    // Calm, then wind again: the scenario's gusts come back.
    run.world.apply_now(Command::SetWind { speed_kn: 0.0, from_deg: 0.0 }).expect("calm");
    assert!(run.world.wind().is_none() && run.world.gusts().is_none() && run.world.wind_speed_m_s() == 0.0);
    assert_eq!(run.world.wind_wrench(0), [0.0; 6]);
    run.world.apply_now(Command::SetWind { speed_kn: 30.0, from_deg: 45.0 }).expect("wind again");
    assert_eq!(run.world.gusts().expect("gusts back"), &before);
    // A steady scenario stays steady through set_wind.
    let mut steady = gusty_run("speed_kn = 30.0, from_deg = 45.0", "", "set-steady");
    steady.world.apply_now(Command::SetWind { speed_kn: 20.0, from_deg: 45.0 }).expect("set_wind");
    assert!(steady.world.gusts().is_none());
    assert_eq!(steady.world.wind_speed_m_s(), kn_to_m_s(20.0));
}

#[test]
fn the_wind_table_reads_gusts_and_seed_and_refuses_what_it_cannot_use() {
    let dir = std::env::temp_dir().join(format!("tugsim-gusts-parse-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = asset("vessels/tugs/rastar_3200w.toml").display().to_string().replace('\\', "/");
    let scenario = |name: &str, wind: &str| {
        let p = dir.join(name);
        std::fs::write(
            &p,
            format!(
                "[scenario]\nname = \"g\"\nduration_s = 10.0\ndt_s = 0.02\n\n[[vessel]]\nname = \"v\"\nfile = \"{file}\"\n\
                 [vessel.initial]\nspeed_kn = 0.0\npropeller_rpm = 0.0\n\n[environment]\nwind = {{ {wind} }}\n"
            ),
        )
        .expect("write");
        p
    };
    let read = |name: &str, wind: &str| read_scenario(&scenario(name, wind));
    // The wind table's line in the file, for the location of its problems.
    let wind_line = 14;
    let s = read("npd.toml", "speed_kn = 30.0, from_deg = 45.0, gusts = \"npd\", seed = 7").expect("npd");
    assert_eq!(s.environment.gusts, Some(GustConditions { spectrum: GustSpectrum::Npd, seed: 7 }));
    let s = read("harris.toml", "speed_kn = 30.0, from_deg = 45.0, gusts = \"harris\"").expect("harris");
    assert_eq!(s.environment.gusts, Some(GustConditions { spectrum: GustSpectrum::Harris, seed: 1 }));
    let s = read("none.toml", "speed_kn = 30.0, from_deg = 45.0, gusts = \"none\"").expect("none");
    assert_eq!(s.environment.gusts, None);
    let s = read("steady.toml", "speed_kn = 30.0, from_deg = 45.0").expect("steady");
    assert_eq!(s.environment.gusts, None);
    for (name, wind, said) in [
        (
            "unknown.toml",
            "speed_kn = 30.0, from_deg = 45.0, gusts = \"kaimal\"",
            "unknown value \"kaimal\"; expected one of: none, npd, harris",
        ),
        ("negative.toml", "speed_kn = 30.0, from_deg = 45.0, gusts = \"npd\", seed = -1", "must be in [0, "),
        ("fraction.toml", "speed_kn = 30.0, from_deg = 45.0, gusts = \"npd\", seed = 2.5", "expected a whole number ≥ 0"),
        ("text.toml", "speed_kn = 30.0, from_deg = 45.0, gusts = \"npd\", seed = \"7\"", "expected a number"),
        ("lonely.toml", "speed_kn = 30.0, from_deg = 45.0, seed = 7", "a seed is for the gusts"),
        ("typo.toml", "speed_kn = 30.0, from_deg = 45.0, gust = \"npd\"", "gust"),
    ] {
        let text = read(name, wind).expect_err(name).to_string();
        assert!(text.contains(said), "{name}: {said:?} not in: {text}");
        // file:line:column and the field.
        assert!(
            text.contains(&format!("{name}:{wind_line}:")) && text.contains("environment.wind"),
            "{name}: no location or field in: {text}"
        );
    }
}
