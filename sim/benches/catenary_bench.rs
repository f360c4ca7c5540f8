//! Elastic catenary solver timing (models.md 6.4): time per solve, cold (Peyrot-Goulois seed),
//! warm-started from the previous time step's (H, V) (a neighbour perturbed by up to 0.02 m in
//! span, height and length), and warm-started from the first-order prediction of
//! `CatenarySolution::predict_warm_start` (prediction included in the time), over two fixed seeded
//! sets:
//!
//! * `random`: the property-test ranges (L 10-300 m, chord 0.1-1.2 L, h within +-0.5 L and |h| <= chord,
//!   |W| 5-500 N/m log-uniform with random sign, EA 1e6-1e10 N log-uniform);
//! * `escort`: 80 mm HMPE (W = 31.1 N/m in air or -1.60 N/m in water, EA = 2.265e8 N),
//!   L 40-120 m, chord 0.95-1.005 L, h -15 to +5 m.
//!
//! Before the criterion groups it prints, per set and mode, the median (and minimum) over repeated
//! passes of the time per solve and the mean Newton iterations per solve.

#![allow(clippy::expect_used, clippy::unwrap_used)] // a benchmark that cannot set up is a failed run

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use tugsim_sim::towline::catenary::{CatenaryInput, CatenarySolution, solve};
use tugsim_sim::towline::random_cases::{SplitMix64 as Rng, case_from_chord, property_case};

/// Cases per set.
const N_CASES: usize = 1000;

fn random_set(seed: u64) -> Vec<CatenaryInput> {
    let mut rng = Rng(seed);
    (0..N_CASES).map(|_| property_case(&mut rng)).collect()
}

fn escort_set(seed: u64) -> Vec<CatenaryInput> {
    let mut rng = Rng(seed);
    (0..N_CASES)
        .map(|_| {
            let length = rng.range(40.0, 120.0);
            let chord = rng.range(0.95, 1.005) * length;
            let height = rng.range(-15.0, 5.0).clamp(-chord, chord);
            let weight = if rng.unit() < 0.5 { 31.1 } else { -1.60 };
            case_from_chord(chord, height, length, weight, 2.265e8)
        })
        .collect()
}

/// Previous-step solutions: a neighbour perturbed by up to 0.02 m in span, height and length (one
/// 0.02 s step at 1 m/s relative speed and winch speed).
fn previous_solutions(cases: &[CatenaryInput], seed: u64) -> Vec<Option<CatenarySolution>> {
    let mut rng = Rng(seed);
    cases
        .iter()
        .map(|c| {
            let d = 0.02;
            let nb = CatenaryInput {
                span: (c.span + rng.range(-d, d)).max(0.0),
                height: c.height + rng.range(-d, d),
                length: c.length + rng.range(-d, d),
                ..*c
            };
            solve(&nb, None).ok()
        })
        .collect()
}

/// How a solve is seeded.
#[derive(Clone, Copy)]
enum Mode {
    /// Peyrot-Goulois seed.
    Cold,
    /// The previous step's (H, V).
    Warm,
    /// The previous step's (H, V) plus the first-order prediction (computed inside the timing).
    Predicted,
}

#[inline(always)]
fn solve_mode(c: &CatenaryInput, prev: &Option<CatenarySolution>, mode: Mode) -> Option<CatenarySolution> {
    let warm = match mode {
        Mode::Cold => None,
        Mode::Warm => prev.as_ref().and_then(|p| p.warm_start()),
        Mode::Predicted => prev.as_ref().and_then(|p| p.predict_warm_start(c)),
    };
    solve(c, warm).ok()
}

/// Median and minimum over passes of the time per solve (ns), and mean iterations per solve.
fn median_ns(cases: &[CatenaryInput], prev: &[Option<CatenarySolution>], mode: Mode) -> (f64, f64, f64, usize) {
    let mut iterations = 0u64;
    let mut failures = 0usize;
    for (c, p) in cases.iter().zip(prev) {
        match solve_mode(c, p, mode) {
            Some(s) => {
                iterations += u64::from(s.iterations);
                failures += usize::from(!s.converged);
            }
            None => failures += 1,
        }
    }
    let passes = 301;
    let mut per_solve: Vec<f64> = (0..passes)
        .map(|_| {
            let t0 = Instant::now();
            for (c, p) in cases.iter().zip(prev) {
                black_box(solve_mode(black_box(c), black_box(p), mode));
            }
            t0.elapsed().as_secs_f64() * 1e9 / cases.len() as f64
        })
        .collect();
    per_solve.sort_by(f64::total_cmp);
    (per_solve[passes / 2], per_solve[0], iterations as f64 / cases.len() as f64, failures)
}

fn bench(c: &mut Criterion) {
    let sets = [("random", random_set(0x5EED_0001)), ("escort", escort_set(0x5EED_0002))];
    let modes = [("cold", Mode::Cold), ("warm", Mode::Warm), ("predicted", Mode::Predicted)];
    for (name, cases) in &sets {
        let prev = previous_solutions(cases, 0x5EED_0003);
        for (mode_name, mode) in modes {
            let (median, min, iterations, failures) = median_ns(cases, &prev, mode);
            println!(
                "catenary {name:>6} {mode_name:>9}: median {median:6.1} ns/solve (min {min:6.1}), {iterations:.2} iterations/solve, {failures} not converged"
            );
        }
        let mut group = c.benchmark_group(format!("catenary_{name}"));
        group.throughput(Throughput::Elements(cases.len() as u64));
        for (mode_name, mode) in modes {
            group.bench_function(mode_name, |b| {
                b.iter(|| {
                    for (c, p) in cases.iter().zip(&prev) {
                        black_box(solve_mode(black_box(c), black_box(p), mode));
                    }
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
