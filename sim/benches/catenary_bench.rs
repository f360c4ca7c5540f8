//! Elastic catenary solver timing (models.md 6.4): time per solve, cold (Peyrot-Goulois seed),
//! warm-started from the previous time step's (H, V) (a neighbour perturbed by up to 0.02 m in
//! span, height and length), and `predicted`: `solve_next` from the previous step's solution (its
//! first-order prediction, and the curvature from its Jacobian for the convergence test; both
//! inside the timing), over two fixed seeded sets. Seeds and previous solutions are prepared
//! before the timed loop, which holds the solves alone (each result consumed by `black_box` of
//! a reference to it: written once to memory, not copied again, not stored):
//!
//! * `random`: the property-test ranges (L 10-300 m, chord 0.1-1.2 L, h within +-0.5 L and |h| <= chord,
//!   |W| 5-500 N/m log-uniform with random sign, EA 1e6-1e10 N log-uniform);
//! * `escort`: 80 mm HMPE (W = 31.1 N/m in air or -1.60 N/m in water, EA = 2.265e8 N),
//!   L 40-120 m, chord 0.95-1.005 L, h -15 to +5 m.
//!
//! Before the criterion groups it runs the property test at 10^6 cases (random and extended sets,
//! not in CI) and prints, per set and mode, the median (and minimum) over repeated passes of the
//! time per solve and the mean Newton iterations per solve.

#![allow(clippy::expect_used, clippy::unwrap_used)] // a benchmark that cannot set up is a failed run

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use tugsim_sim::towline::catenary::{CatenaryInput, CatenarySolution, jacobian, residual, solve, solve_next};
use tugsim_sim::towline::random_cases::{SplitMix64 as Rng, case_from_chord, extended_case, property_case};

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

/// What the timed loop is given, prepared before it: the seeds of `solve` (cold: none; warm: the
/// previous step's (H, V)), or the previous step's solutions for `solve_next` (first-order
/// prediction and curvature from its Jacobian, inside the timing).
enum Prepared {
    Seeds(Vec<Option<(f64, f64)>>),
    Next(Vec<CatenarySolution>),
}

fn prepare(prev: &[Option<CatenarySolution>], mode: &str) -> Prepared {
    match mode {
        "cold" => Prepared::Seeds(vec![None; prev.len()]),
        "warm" => Prepared::Seeds(prev.iter().map(|p| p.as_ref().and_then(CatenarySolution::warm_start)).collect()),
        _ => Prepared::Next(prev.iter().map(|p| p.expect("previous solution")).collect()),
    }
}

/// The timed loop: the solves alone, each result consumed by `black_box` and dropped.
#[inline(never)]
fn solve_all(cases: &[CatenaryInput], prepared: &Prepared) {
    match prepared {
        Prepared::Seeds(seeds) => {
            for (c, w) in cases.iter().zip(seeds) {
                black_box(&solve(black_box(c), black_box(*w)));
            }
        }
        Prepared::Next(prev) => {
            for (c, p) in cases.iter().zip(prev) {
                black_box(&solve_next(black_box(c), black_box(p)));
            }
        }
    }
}

/// The same solves, kept: for the iteration counts (untimed).
fn solutions(cases: &[CatenaryInput], prepared: &Prepared) -> Vec<Option<CatenarySolution>> {
    match prepared {
        Prepared::Seeds(seeds) => cases.iter().zip(seeds).map(|(c, w)| solve(c, *w).ok()).collect(),
        Prepared::Next(prev) => cases.iter().zip(prev).map(|(c, p)| solve_next(c, p).ok()).collect(),
    }
}

/// Median and minimum over passes of the time per solve (ns), mean iterations per solve and the
/// number of solves not converged (counted in a separate, untimed pass).
fn median_ns(cases: &[CatenaryInput], prepared: &Prepared) -> (f64, f64, f64, usize) {
    let sols = solutions(cases, prepared);
    let iterations: u64 = sols.iter().flatten().map(|s| u64::from(s.iterations)).sum();
    let failures = sols.iter().filter(|s| !s.is_some_and(|s| s.converged)).count();
    let passes = 301;
    let mut per_solve: Vec<f64> = (0..passes)
        .map(|_| {
            let t0 = Instant::now();
            solve_all(cases, prepared);
            t0.elapsed().as_secs_f64() * 1e9 / cases.len() as f64
        })
        .collect();
    per_solve.sort_by(f64::total_cmp);
    (per_solve[passes / 2], per_solve[0], iterations as f64 / cases.len() as f64, failures)
}

/// The property test at 10^6 cases (not in CI): the random set and the extended set (EA up to
/// 1e20 N, |W| down to 1e-9 N/m) all converge, with position residual below tolerance and the
/// Newton correction J^-1 F at the returned (H, V) below 1e-9 of the peak tension.
fn property_million() {
    for (name, gen_) in [("random", property_case as fn(&mut Rng) -> CatenaryInput), ("extended", extended_case)] {
        let mut rng = Rng(0x5EED_1E06);
        let n = 1_000_000;
        let (mut iterations, mut worst) = (0u64, 0.0_f64);
        for _ in 0..n {
            let i = gen_(&mut rng);
            let s = solve(&i, None).expect("valid input");
            assert!(s.converged && !s.is_fallback(), "{name}: not converged for {i:?}: {s:?}");
            iterations += u64::from(s.iterations);
            if s.horizontal_tension > 0.0 && s.warm_start().is_some() {
                let f = residual(&i, s.horizontal_tension, s.vertical_tension_b);
                assert!(f[0].abs().max(f[1].abs()) < i.tolerance(), "{name}: residual {f:?} for {i:?}");
                let j = jacobian(&i, s.horizontal_tension, s.vertical_tension_b);
                let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
                let dh = (j[1][1] * f[0] - j[0][1] * f[1]) / det;
                let dv = (j[0][0] * f[1] - j[1][0] * f[0]) / det;
                let e = dh.abs().max(dv.abs()) / s.max_tension();
                assert!(e < 1e-9, "{name}: tension correction {e:e} of the peak for {i:?}: {s:?}");
                worst = worst.max(e);
            }
        }
        println!(
            "catenary property {name:>8}: {n} cases converged, {:.2} iterations/solve, worst Newton correction {worst:.1e} of the peak tension",
            iterations as f64 / n as f64
        );
    }
}

fn bench(c: &mut Criterion) {
    property_million();
    let sets = [("random", random_set(0x5EED_0001)), ("escort", escort_set(0x5EED_0002))];
    for (name, cases) in &sets {
        let prev = previous_solutions(cases, 0x5EED_0003);
        let all: Vec<_> = ["cold", "warm", "predicted"].into_iter().map(|m| (m, prepare(&prev, m))).collect();
        for (mode_name, prepared) in &all {
            let (median, min, iterations, failures) = median_ns(cases, prepared);
            println!(
                "catenary {name:>6} {mode_name:>9}: median {median:6.1} ns/solve (min {min:6.1}), {iterations:.2} iterations/solve, {failures} not converged"
            );
        }
        let mut group = c.benchmark_group(format!("catenary_{name}"));
        group.throughput(Throughput::Elements(cases.len() as u64));
        for (mode_name, prepared) in &all {
            group.bench_function(*mode_name, |b| b.iter(|| solve_all(cases, prepared)));
        }
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
