//! Waves in the dynamics (`[environment] waves`, `set_waves`): the ship and the tug in one
//! coherent sea, the ship's wave-frequency motion superposed, the tug's through its own
//! equations, and the towline between them carrying the wave-frequency load.

use tugsim_sim::command::{Command, WinchAction};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::{Scenario, TimedCommand, read_scenario};
use tugsim_sim::units::{GRAVITY, TONNE_FORCE, kn_to_m_s};
use tugsim_sim::waves::{SpectrumKind, WaveConditions};

use crate::common::asset;

fn standby(seconds: f64) -> Scenario {
    let mut s = read_scenario(&asset("scenarios/escort_standby_waves_10kn.toml")).expect("scenario");
    s.duration_s = seconds;
    s
}

fn sea(seed: u64) -> WaveConditions {
    WaveConditions { from_deg: 0.0, seed, ..WaveConditions::new(SpectrumKind::Jonswap, 2.0, 8.0) }
}

/// Runs `s`, calling `each` after every step.
fn run(s: &Scenario, mut each: impl FnMut(&Run)) -> Run {
    let mut r = Run::new(s).expect("world");
    while !r.done() {
        r.step().expect("step");
        each(&r);
    }
    r
}

fn std_dev(v: &[f64]) -> f64 {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / v.len() as f64).sqrt()
}

/// The tanker hardly moves in an escort sea and the tug a great deal: the tug's heave is of the
/// order of the sea's (σ_η = Hs/4 = 0.5 m), the tanker's under a twentieth of the tug's; the
/// same seed gives the same sea and run bit for bit, another seed another.
#[test]
fn the_tug_moves_in_the_sea_and_the_tanker_hardly_and_seeds_repeat() {
    let s = standby(300.0);
    let (mut tanker, mut tug, mut sea_at_tug) = (Vec::new(), Vec::new(), Vec::new());
    let a = run(&s, |r| {
        if r.world.time_s() > 60.0 {
            tanker.push(r.world.wave_motion(0).disp[2]);
            tug.push(r.world.vessel_state(1)[2]);
            sea_at_tug.push(r.world.wave_elevation_m(1));
        }
    });
    let (s_tanker, s_tug, s_sea) = (std_dev(&tanker), std_dev(&tug), std_dev(&sea_at_tug));
    assert!((s_sea - 0.5).abs() < 0.1, "the sea at the tug: σ_η {s_sea:.3} m for Hs 2 m");
    assert!(s_tug > 0.25 && s_tug < 0.8, "the tug heaves with the sea: σ {s_tug:.3} m");
    assert!(s_tanker < 0.05 * s_tug, "the tanker hardly: σ {s_tanker:.4} m against the tug's {s_tug:.3} m");
    let b = run(&s, |_| {});
    assert_eq!(a.world.vessel_state(1), b.world.vessel_state(1), "the same seed, the same run");
    let mut other = s.clone();
    other.environment.waves = Some(sea(4));
    let c = run(&other, |_| {});
    assert_ne!(a.world.vessel_state(1), c.world.vessel_state(1), "another seed, another sea");
}

/// The line's tension swings at the frequency at which the tug, making 10 kn into the sea, meets
/// the waves: its spectrum peaks at the encounter frequency of the sea's peak,
/// ω_e = ω_p + k_p U (head seas), not at ω_p itself.
#[test]
fn the_tension_swings_at_the_encounter_frequency() {
    let s = standby(600.0);
    let dt = s.dt_s;
    let mut tension = Vec::new();
    run(&s, |r| {
        if r.world.time_s() > 60.0 {
            tension.push(r.world.line_states()[0].max_tension_n());
        }
    });
    let mean = tension.iter().sum::<f64>() / tension.len() as f64;
    let power = |w: f64| {
        let (mut c, mut sn) = (0.0, 0.0);
        for (k, t) in tension.iter().enumerate() {
            let (s, co) = (w * k as f64 * dt).sin_cos();
            c += (t - mean) * co;
            sn += (t - mean) * s;
        }
        c * c + sn * sn
    };
    // The periodogram smoothed over ±0.05 rad/s, from 0.3 to 2.5 rad/s.
    let grid: Vec<f64> = (0..=220).map(|i| 0.3 + 0.01 * f64::from(i)).collect();
    let raw: Vec<f64> = grid.iter().map(|w| power(*w)).collect();
    let smooth = |i: usize| raw[i.saturating_sub(5)..(i + 6).min(raw.len())].iter().sum::<f64>();
    let peak = (0..grid.len()).max_by(|a, b| smooth(*a).total_cmp(&smooth(*b))).map(|i| grid[i]).unwrap();
    let wp = std::f64::consts::TAU / 8.0;
    let we = wp + wp * wp / GRAVITY * kn_to_m_s(10.0);
    assert!((peak - we).abs() < 0.25 * we, "the tension's spectrum peaks at {peak:.2} rad/s; ω_e {we:.2}, ω_p {wp:.2}");
    assert!((peak - we).abs() < (peak - wp).abs(), "nearer the encounter frequency than the wave's");
}

/// A tug pulling astern on the brake in the head sea snatches its stiff HMPE line (the chord
/// changes with its bow's heave and pitch at some 290 t/m); rendering at 70 ± 15 t pays out on the
/// peaks and lowers the significant tension (the mean of the highest third of the peaks). The
/// mean pull stays that of calm water.
#[test]
fn the_winchs_render_mode_lowers_the_tension_peaks() {
    let mut pull = standby(400.0);
    for unit in 0..2 {
        pull.events.push(TimedCommand { t_s: 5.0, command: Command::SetAzimuth { vessel: "tug".into(), unit, deg: 180.0 } });
        pull.events.push(TimedCommand { t_s: 10.0, command: Command::SetThrottle { vessel: "tug".into(), unit, frac: 0.35 } });
    }
    pull.events.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    let mut calm = pull.clone();
    calm.environment.waves = None;
    let mut render = pull.clone();
    render.events.push(TimedCommand {
        t_s: 10.0,
        command: Command::Winch { line: "towline".into(), action: WinchAction::Render { set_tension_t: 70.0, dead_band_t: 15.0 } },
    });
    // The statistics once the pull has settled (after 150 s): the mean, and the mean of the
    // highest third of the peaks of the tension at every step.
    let stats = |s: &Scenario| {
        let mut t = Vec::new();
        let r = run(s, |r| {
            if r.world.time_s() > 150.0 {
                t.push(r.world.line_states()[0].max_tension_n() / TONNE_FORCE);
            }
        });
        let mean = t.iter().sum::<f64>() / t.len() as f64;
        let mut peaks: Vec<f64> = t.windows(3).filter(|w| w[1] > w[0] && w[1] >= w[2]).map(|w| w[1]).collect();
        peaks.sort_by(|a, b| b.total_cmp(a));
        let n = peaks.len().div_ceil(3);
        // A record with no peak (a steady pull settling monotonically) has its largest value.
        let significant = if n == 0 { t.iter().copied().fold(0.0, f64::max) } else { peaks[..n].iter().sum::<f64>() / n as f64 };
        (mean, significant, r.world.run_stats().line_broken)
    };
    let (calm_mean, calm_sig, _) = stats(&calm);
    let (brake_mean, brake_sig, brake_broken) = stats(&pull);
    let (render_mean, render_sig, render_broken) = stats(&render);
    assert!(calm_sig < 1.2 * calm_mean, "calm water: no snatch ({calm_mean:.1} t mean, {calm_sig:.1} t significant)");
    assert!(brake_sig > 2.0 * brake_mean, "on the brake the line snatches: {brake_sig:.1} t significant, {brake_mean:.1} t mean");
    assert!(render_sig < 0.9 * brake_sig, "rendering lowers the peaks: {render_sig:.1} t against {brake_sig:.1} t");
    assert!(!brake_broken && !render_broken);
    assert!((brake_mean / calm_mean - 1.0).abs() < 0.2, "the mean pull stays: {brake_mean:.1} t against {calm_mean:.1} t calm");
    assert!(render_mean > 0.5 * calm_mean, "{render_mean:.1} t");
}

/// `set_waves` raises a sea in calm water (elevation and wave-frequency heave) and a zero height
/// calms it again.
#[test]
fn set_waves_raises_and_calms_the_sea() {
    let mut s = standby(60.0);
    s.environment.waves = None;
    let set = |t_s: f64, hs_m: f64| TimedCommand {
        t_s,
        command: Command::SetWaves { hs_m, tp_s: 8.0, from_deg: 0.0, spectrum: "jonswap".into(), gamma: None, seed: 3 },
    };
    s.events.push(set(10.0, 2.0));
    s.events.push(set(40.0, 0.0));
    let (mut before, mut during, mut after) = (0.0f64, 0.0f64, 0.0f64);
    run(&s, |r| {
        let e = r.world.wave_elevation_m(1).abs() + r.world.wave_motion(1).disp[2].abs();
        let t = r.world.time_s();
        // A command at t applies before the step that starts at t.
        match t {
            t if t <= 10.0 + 1e-9 => before = before.max(e),
            t if t <= 40.0 + 1e-9 => during = during.max(e),
            _ => after = after.max(e),
        }
    });
    assert_eq!(before, 0.0);
    assert!(during > 0.5, "a sea of Hs 2 m: largest elevation {during:.2} m");
    assert_eq!(after, 0.0);
}

/// The mean drift: head on it pushes the ship astern, on the beam along with the waves (a sea
/// from the east sets her to port, west); on the ship it is that of the WAMIT tanker's
/// coefficients Froude-scaled to her 320 m, and on the 30 m tug a small fraction of it.
#[test]
fn the_mean_drift_pushes_the_hulls_along_with_the_waves() {
    let head = standby(5.0);
    let r = run(&head, |_| {});
    let ship = r.world.wave_motion(0).drift;
    let x = r.world.vessel_state(0);
    let expected = tugsim_sim::waves::drift::mean_drift_n(r.world.sea().components(), 320.0, x[5]);
    assert!(ship[0] < 0.0 && (ship[0] - expected.0).abs() < 1e-6 * expected.0.abs(), "{ship:?} against {expected:?}");
    assert!(ship[1].abs() < 0.05 * ship[0].abs(), "head on, hardly any sway drift: {ship:?}");
    let tug = r.world.wave_motion(1).drift;
    assert!(tug[0] < 0.0 && tug[0].abs() < 0.1 * ship[0].abs(), "the tug's drift is small: {tug:?} against the ship's {ship:?}");
    let mut beam = standby(5.0);
    beam.environment.waves = Some(WaveConditions { from_deg: 90.0, ..sea(3) });
    let r = run(&beam, |_| {});
    let ship = r.world.wave_motion(0).drift;
    assert!(ship[1] < 0.0 && ship[1].abs() > 5.0 * ship[0].abs(), "a sea from the east sets her to port: {ship:?}");
}
