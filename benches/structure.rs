//! Criterion benchmarks of the assumed-modes structure: the eigen-solution (slow path, re-run
//! as fuel and temperature change) and the per-derivative shape evaluations (hot path).
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use HypersonicVehicle::model::deformation::BeamDeformation;
use HypersonicVehicle::model::structure::{ModalDeformation, Structure, TemperatureProfile};

fn bench_structure(c: &mut Criterion) {
    let s = Structure::default_vehicle().expect("shipped configuration");
    let fuel = 0.7 * s.fuel_capacity_kg_per_m();
    let l = s.length_m();
    let temp = TemperatureProfile::new(vec![0.0, l], vec![300.0, 450.0]).expect("profile");
    let previous = s.solve_modes(fuel, &temp, None).expect("modes");
    c.bench_function("structure/solve_modes (12 basis, 3 modes)", |b| {
        b.iter(|| s.solve_modes(black_box(fuel), &temp, None))
    });
    c.bench_function("structure/solve_modes tracked", |b| {
        b.iter(|| s.solve_modes(black_box(fuel * 0.999), &temp, Some(&previous)))
    });
    c.bench_function("structure/mass_properties", |b| {
        b.iter(|| s.mass_properties(black_box(fuel)))
    });
    let eta = [0.01, -0.003, 0.001];
    let eta_dot = [0.02, 0.01, -0.01];
    let def = ModalDeformation::new(&previous, &eta, &eta_dot);
    let stations: Vec<f64> = (0..100).map(|k| (k as f64 + 0.5) * l / 100.0).collect();
    c.bench_function("structure/deformation at 100 stations", |b| {
        b.iter(|| {
            stations
                .iter()
                .map(|st| def.at(black_box(*st)).w_m)
                .sum::<f64>()
        })
    });
    let panels: Vec<(f64, f64, f64)> = stations.iter().map(|st| (*st, l / 100.0, 1e4)).collect();
    let mut out = [0.0; 3];
    c.bench_function("structure/generalized_forces 100 panels + 2 points", |b| {
        b.iter(|| {
            previous.generalized_forces(black_box(&panels), &[(25.0, 1e5), (28.0, -5e4)], &mut out)
        })
    });
}

criterion_group!(benches, bench_structure);
criterion_main!(benches);
