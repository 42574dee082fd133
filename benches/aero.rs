//! One full aerodynamic evaluation at Mach 8, 85 000 ft, with a flexible deflection, piston
//! theory and skin friction (the call the vehicle makes at every derivative evaluation), and the
//! forebody call that precedes it.

#[path = "../tests/support/published.rs"]
mod published;

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use HypersonicVehicle::model::aero::{Aero, AeroInputs, AeroOutputs, PistonTheory};
use HypersonicVehicle::model::atmosphere::us76;
use HypersonicVehicle::model::config::{parse, DEFAULT_VEHICLE_JSON};
use HypersonicVehicle::model::constants::M_PER_FT;
use HypersonicVehicle::model::deformation::{BeamDeformation, BeamPoint};

/// A smooth bending deflection of a few centimetres with a rate.
struct Bent;

impl BeamDeformation for Bent {
    fn at(&self, s_m: f64) -> BeamPoint {
        let x = s_m / 30.48 - 0.5;
        BeamPoint {
            w_m: 0.05 * x * x,
            slope: 0.1 * x / 30.48,
            w_dot_m_s: 0.02 * x * x,
            slope_dot: 0.04 * x / 30.48,
        }
    }
}

fn bench(c: &mut Criterion) {
    let aero = Aero::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
    let fs = us76(85_000.0 * M_PER_FT).unwrap().flow_at_mach(8.0);
    let alpha = published::ALPHA_DEG.to_radians();
    let wall = aero.default_wall();
    let mut out = AeroOutputs::default();
    c.bench_function("aero_forebody_plus_evaluate", |b| {
        b.iter(|| {
            let fb = aero
                .forebody(black_box(&fs), black_box(alpha), &Bent)
                .unwrap();
            let inp = AeroInputs {
                freestream: fs,
                alpha_rad: alpha,
                q_rad_s: 0.01,
                elevator_rad: 0.2,
                canard_rad: 0.0,
                cg_station_m: 55.0 * M_PER_FT,
                deformation: &Bent,
                forebody: &fb,
                engine_exit: None,
                wall: &wall,
                piston: PistonTheory::Linear,
                piston_reference_m_s: None,
            };
            aero.evaluate(&inp, &mut out).unwrap();
            black_box(out.moment_nm_per_m)
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
