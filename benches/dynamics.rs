//! Criterion benchmarks of the coupled vehicle: one derivative evaluation (atmosphere, forebody,
//! scramjet, aerodynamics, modal forces, equations of motion) and a 1-second doStep of the
//! default scenario (RK4 at 0.01 s plus one TPS and one structure update); a full linearization
//! at the trim (A, B, C, D by central differences: 2 (n + m) = 32 derivative evaluations with
//! the default actuators, 14 states and 2 inputs).
use criterion::{criterion_group, criterion_main, Criterion};
use HypersonicVehicle::model::config::DEFAULT_VEHICLE_JSON;
use HypersonicVehicle::model::vehicle::{default_scenario, Inputs, Simulation};

fn bench(c: &mut Criterion) {
    let sim0 = Simulation::new(DEFAULT_VEHICLE_JSON, &default_scenario(), 0.0).expect("trim");
    let mut sim = sim0.clone();
    c.bench_function("vehicle_derivative", |b| {
        b.iter(|| {
            sim.state_derivative(&Inputs::default()).expect("eval");
        })
    });
    c.bench_function("vehicle_linearize", |b| {
        b.iter(|| sim0.linearize().expect("linearize"))
    });
    c.bench_function("vehicle_trim_and_init", |b| {
        b.iter(|| Simulation::new(DEFAULT_VEHICLE_JSON, &default_scenario(), 0.0).expect("trim"))
    });
    let mut group = c.benchmark_group("slow");
    group.sample_size(20);
    group.bench_function("vehicle_do_step_1s", |b| {
        b.iter_batched(
            || sim0.clone(),
            |mut s| s.do_step(0.0, 1.0, &Inputs::default()).expect("step"),
            criterion::BatchSize::LargeInput,
        )
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
