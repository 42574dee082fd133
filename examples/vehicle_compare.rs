//! Trims and linearizes one vehicle configuration and prints the figures of the README's
//! comparison table: trim, pitch stiffness M_alpha = dQdot/dalpha, elevator effectiveness
//! M_de = dQdot/d(elevator), A[Q,V], dV/dt per alpha, and the poles.
//!
//! `cargo run --release --example vehicle_compare -- [--config vehicle_published.json] [--set section.key=JSON]... [--piston 0|1|3]
//! [--velocity-ft-s V] [--altitude-ft H]`; without a velocity it flies the default scenario.
#[path = "support/cli.rs"]
mod cli;

use HypersonicVehicle::model::constants::{M_PER_FT, PA_PER_PSF};
use HypersonicVehicle::model::vehicle::Simulation;

fn main() {
    let cli::Case { doc, scenario } = cli::parse(&mut |a, _| panic!("unknown option {a}"));
    let json = doc.to_string();
    let sim = Simulation::new(&json, &scenario, 0.0).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let o = sim.outputs();
    println!(
        "trim at Mach {:.4}, {:.0} ft: alpha {:.4} deg, elevator {:.4} deg, phi {:.4}, q_bar {:.1} psf",
        scenario.trim_mach,
        scenario.trim_altitude / M_PER_FT,
        o.trim_alpha.to_degrees(),
        o.trim_elevator.to_degrees(),
        o.trim_equivalence_ratio,
        o.dynamic_pressure / PA_PER_PSF
    );
    println!(
        "fuel flow {:.3} kg/(s m), endurance on the load {:.1} min, net force x {:.1} z {:.1} N/m, inlet force x {:.1} z {:.1} N/m, elevator regime {}",
        o.fuel_mass_flow,
        o.fuel_remaining / o.fuel_mass_flow / 60.0,
        o.net_force_x,
        o.net_force_z,
        o.inlet_force_x,
        o.inlet_force_z,
        o.elevator_regime
    );
    let lin = sim.linearize().unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let n = lin.states.len();
    let at = |r: &str, c: &str| {
        let i = lin.states.iter().position(|s| s == r).unwrap();
        let j = lin.states.iter().position(|s| s == c).unwrap();
        lin.a[i * n + j]
    };
    let q = lin.states.iter().position(|s| s == "Q").unwrap();
    println!(
        "M_alpha {:.4} /s^2, M_de {:.4} /s^2, A[Q,V] {:.3e} /(m s), dV/dt per alpha {:.2} ft/s^2/rad, A[gamma,alpha] {:.4} /s",
        at("Q", "alpha"),
        lin.b[q * 2],
        at("Q", "V"),
        at("V", "alpha") / M_PER_FT,
        at("gamma", "alpha")
    );
    let a = nalgebra::DMatrix::from_row_slice(n, n, &lin.a);
    let mut poles: Vec<_> = a.complex_eigenvalues().iter().copied().collect();
    poles.sort_by(|x, y| x.re.total_cmp(&y.re));
    let list: Vec<String> = poles
        .iter()
        .filter(|p| p.im >= 0.0)
        .map(|p| {
            if p.im == 0.0 {
                format!("{:.4e}", p.re)
            } else {
                format!("{:.4e}+-{:.4}j", p.re, p.im)
            }
        })
        .collect();
    println!("poles {}", list.join(", "));
}
