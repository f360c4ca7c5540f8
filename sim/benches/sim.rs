//! Benchmarks of the physics: one tanker step and the full-scale turning test.
//! Run with `cargo bench -p tugsim-sim --bench sim`; the real-time factor of the turning test is
//! printed after the criterion measurements (simulated seconds per wall-clock second).

#![allow(clippy::expect_used, clippy::unwrap_used)] // a benchmark that cannot set up is a failed run

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;

fn scenario(name: &str) -> tugsim_sim::scenario::Scenario {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets/scenarios").join(name);
    read_scenario(&p).expect("scenario")
}

fn tanker_step(c: &mut Criterion) {
    let s = scenario("kvlcc2_turning_stbd35.toml");
    let mut run = Run::new(&s).expect("run");
    c.bench_function("tanker step (KVLCC2, dt 0.02 s, RK4)", |b| {
        b.iter(|| {
            run.world.step().expect("step");
            black_box(run.world.time_s())
        })
    });
}

fn turning_test(c: &mut Criterion) {
    let s = scenario("kvlcc2_turning_stbd35.toml");
    let mut g = c.benchmark_group("full-scale turning test");
    g.sample_size(10);
    g.bench_function("KVLCC2 35° turning, 1500 s", |b| {
        b.iter(|| {
            let mut run = Run::new(&s).expect("run");
            while !run.done() {
                run.step().expect("step");
            }
            black_box(run.summary())
        })
    });
    g.finish();
    let t0 = Instant::now();
    let mut run = Run::new(&s).expect("run");
    while !run.done() {
        run.step().expect("step");
    }
    let wall = t0.elapsed().as_secs_f64();
    println!("real-time factor of the full-scale turning test: {:.0}x ({} s simulated in {wall:.3} s)", s.duration_s / wall, s.duration_s);
}

criterion_group!(benches, tanker_step, turning_test);
criterion_main!(benches);
