//! The gas-dynamic kernels the shock-expansion march calls per panel: the small turns of a bent
//! outline (series / Newton-polished shock, `gas::turning`) against the exact solvers, and the
//! Prandtl-Meyer inverse. Turns at Mach 8, gamma 1.4: 1e-3 rad (small, eps = 0.008) and 0.05 rad
//! (beyond the small-turn domain at Mach 8); and the large turns of the default vehicle at trim,
//! which take the exact solvers: the bow shock (Mach 8, 0.145 rad), the elevator's windward
//! face (Mach 7.44, 0.306 rad), the expansions at Mach 6.23 (0.107 rad) and Mach 4.0
//! (0.306 rad); and the fifth root of the friction law (a Reynolds number per metre).

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use HypersonicVehicle::model::boundary_layer::inv_fifth_root;
use HypersonicVehicle::model::gas::prandtl_meyer::{mach_from_nu, nu};
use HypersonicVehicle::model::gas::turning::{exact, turn};

fn bench(c: &mut Criterion) {
    let (m, g) = (8.0, 1.4);
    for (name, theta) in [
        ("compression_1e-3", 1e-3),
        ("expansion_1e-3", -1e-3),
        ("compression_5e-2", 5e-2),
        ("expansion_5e-2", -5e-2),
    ] {
        c.bench_function(&format!("turn_{name}"), |b| {
            b.iter(|| turn(black_box(m), black_box(theta), g).unwrap())
        });
        c.bench_function(&format!("exact_{name}"), |b| {
            b.iter(|| exact(black_box(m), black_box(theta), g).unwrap())
        });
    }
    for (name, m1, theta) in [
        ("bow_shock_m8_0.145", 8.0, 0.144_749_328_581_944_3),
        (
            "elevator_shock_m7.44_0.306",
            7.443_442_980_139_823,
            0.305_965_452_602_921_6,
        ),
        (
            "expansion_m6.23_0.107",
            6.233_715_522_749_809,
            -0.106_765_134_602_775_8,
        ),
        (
            "expansion_m4.0_0.306",
            3.995_479_849_849_259,
            -0.305_965_452_602_921_6,
        ),
    ] {
        c.bench_function(&format!("exact_vehicle_{name}"), |b| {
            b.iter(|| exact(black_box(m1), black_box(theta), g).unwrap())
        });
    }
    c.bench_function("inv_fifth_root_re_per_m_1e7", |b| {
        b.iter(|| inv_fifth_root(black_box(1.234e7)))
    });
    let target = nu(8.0, g);
    c.bench_function("prandtl_meyer_inverse_mach8", |b| {
        b.iter(|| mach_from_nu(black_box(target), g).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(30)
        .warm_up_time(std::time::Duration::from_millis(300))
        .measurement_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
