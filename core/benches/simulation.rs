//! Criterion benchmarks: one law evaluation, one RK4 step, Fig. 5 to convergence, a basin map,
//! and the two elementary-function floors of a step.
#![allow(missing_docs, clippy::unwrap_used)]

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use pathmanifold::{bench, Gains, KimMinor, PolarError, Pose, RefMotion, Scene, Simulation};
use std::hint::black_box;

fn law(c: &mut Criterion) {
    let law = KimMinor::new(Gains { k1: 0.5, k2: 0.69 }, 1.0 / 3.0);
    let p = PolarError { e: 1.3, theta: 2.1, alpha: -0.4 };
    c.bench_function("kim_minor evaluate", |b| b.iter(|| black_box(law.evaluate(black_box(&p), RefMotion::default()))));
}

fn step(c: &mut Criterion) {
    let scene = Scene::posture(Pose::new(0.0, 0.0, 0.0)).unwrap();
    let start = Simulation::new(&scene, Pose::new(2.0, 0.0, 0.0)).unwrap().without_samples();
    c.bench_function("rk4 step (posture, Fig. 5 worst case)", |b| {
        b.iter_batched_ref(|| start.clone(), |sim| black_box(sim.step()), criterion::BatchSize::SmallInput)
    });
}

fn scenarios(c: &mut Criterion) {
    let mut g = c.benchmark_group("scenarios");
    g.sample_size(10);
    for (name, doc) in [("fig5 dt=1ms", bench::fig5(0.001, 10)), ("fig5 dt=10ms", bench::fig5(0.01, 2))] {
        g.throughput(Throughput::Elements(bench::run_scenario(&doc)));
        g.bench_function(name, |b| b.iter(|| black_box(bench::run_scenario(&doc))));
    }
    g.throughput(Throughput::Elements(64 * 64));
    g.bench_function("basin map 64x64 dt=10ms", |b| b.iter(|| black_box(bench::run_sweep(None))));
    g.finish();
}

fn floors(c: &mut Criterion) {
    let mut g = c.benchmark_group("floors");
    g.throughput(Throughput::Elements(10_000));
    g.bench_function("A: 24 libm calls per step", |b| b.iter(|| black_box(bench::transcendental_floor(10_000))));
    g.bench_function("B: the step's own functions", |b| b.iter(|| black_box(bench::elementary_floor(10_000))));
    g.finish();
}

criterion_group!(benches, law, step, scenarios, floors);
criterion_main!(benches);
