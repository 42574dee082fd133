//! The performance table of issue 11, measured through the C API (no Python):
//! `cargo run --release --example perf_table`. For the default experiment (20 s, 1 deg elevator
//! doublet at 2-4 s, autopilot on) at communication steps 0.005-0.1 s: the real-time factor
//! (median of 3 runs) and the error against classical RK4 at `integrator_step` 5e-4 (largest
//! deviation at the common 0.1 s points, relative to the reference's excursion), and the
//! initialization time (instantiate to the end of initialization, trim included, median of 7).
//! Not yet here: the cost per evaluation and the scaling exponents in modes and TPS nodes
//! (`benches/thermal.rs` prints the TPS one).

#[path = "../tests/support/fmu.rs"]
mod fmu;

use fmu::{Fmu, OK};
use std::time::Instant;
use HypersonicVehicle::model::config::DEFAULT_VEHICLE_JSON;
use HypersonicVehicle::model::vehicle::{default_scenario, Inputs, Simulation};

const STOP_S: f64 = 20.0;
const REFERENCE_STEP_S: f64 = 5e-4;
const COMPARED: [&str; 6] = [
    "velocity",
    "altitude",
    "alpha",
    "pitch_rate",
    "eta_1",
    "eta_3",
];

/// Runs the experiment at communication step `h` (with `integrator_step`, if given); returns
/// the wall time (s) and the compared outputs at every 0.1 s.
fn run(h: f64, integrator_step: Option<f64>) -> (f64, Vec<Vec<f64>>) {
    let uri = fmu::resource_uri();
    let elevator = fmu::vr("delta_elevator");
    let vrs: Vec<u32> = COMPARED.iter().map(|n| fmu::vr(n)).collect();
    let mut f = Fmu::instantiate("perf", Some(&uri)).expect("instantiate");
    if let Some(step) = integrator_step {
        assert_eq!(f.set_real(&[fmu::vr("integrator_step")], &[step]), OK);
    }
    f.initialize(0.0);
    let steps = (STOP_S / h).round() as usize;
    let every = (0.1 / h).round() as usize;
    let mut rows = Vec::new();
    let mut values = vec![0.0; vrs.len()];
    let t0 = Instant::now();
    for k in 0..=steps {
        if k % every == 0 {
            assert_eq!(f.get_real_into(&vrs, &mut values), OK);
            rows.push(values.clone());
        }
        if k == steps {
            break;
        }
        let t = k as f64 * h;
        let de = if (2.0..3.0).contains(&(t + 1e-9)) {
            1f64.to_radians()
        } else if (3.0..4.0).contains(&(t + 1e-9)) {
            -1f64.to_radians()
        } else {
            0.0
        };
        assert_eq!(f.set_real(&[elevator], &[de]), OK);
        f.t = t;
        assert_eq!(f.step(h), OK, "{}", f.log_text());
    }
    (t0.elapsed().as_secs_f64(), rows)
}

/// Evaluations per timed batch of [`evaluation_cost_s`].
const EVALS_PER_BATCH: usize = 2000;

/// One derivative evaluation of the coupled vehicle at the trim, default fidelity (s): median
/// over 9 batches.
fn evaluation_cost_s() -> f64 {
    let mut sim = Simulation::new(DEFAULT_VEHICLE_JSON, &default_scenario(), 0.0).expect("trim");
    let inputs = Inputs::default();
    median(
        (0..9)
            .map(|_| {
                let t0 = Instant::now();
                for _ in 0..EVALS_PER_BATCH {
                    std::hint::black_box(sim.state_derivative(&inputs).expect("eval"));
                }
                t0.elapsed().as_secs_f64() / EVALS_PER_BATCH as f64
            })
            .collect(),
    )
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    if std::env::args().any(|a| a == "--evaluations") {
        // For a profiler: only the evaluation loop.
        println!(
            "one derivative evaluation: {:.2} us",
            evaluation_cost_s() * 1e6
        );
        return;
    }
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    println!("machine: {cpu}, {cores} logical cores (shared: medians of several runs)");
    let init = median(
        (0..7)
            .map(|_| {
                let uri = fmu::resource_uri();
                let t0 = Instant::now();
                let mut f = Fmu::instantiate("init", Some(&uri)).expect("instantiate");
                f.initialize(0.0);
                t0.elapsed().as_secs_f64()
            })
            .collect(),
    );
    println!(
        "initialization (instantiate .. exitInitializationMode, trim included): {:.2} ms",
        init * 1e3
    );
    println!(
        "one derivative evaluation (default fidelity, at the trim): {:.2} us",
        evaluation_cost_s() * 1e6
    );
    let (_, reference) = run(0.01, Some(REFERENCE_STEP_S));
    let excursion: Vec<f64> = (0..COMPARED.len())
        .map(|j| {
            let col = reference.iter().map(|r| r[j]);
            col.clone().fold(f64::NEG_INFINITY, f64::max) - col.fold(f64::INFINITY, f64::min)
        })
        .collect();
    print!("| communication step (s) | real-time factor |");
    for n in COMPARED {
        print!(" {n} error / excursion |");
    }
    println!();
    for h in [0.005, 0.01, 0.02, 0.05, 0.1] {
        let mut rows = Vec::new();
        let times: Vec<f64> = (0..3)
            .map(|_| {
                let (t, r) = run(h, None);
                rows = r;
                t
            })
            .collect();
        print!("| {h} | {:.0} |", STOP_S / median(times));
        for j in 0..COMPARED.len() {
            let err = rows
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a[j] - b[j]).abs())
                .fold(0.0, f64::max);
            print!(" {:.1e} |", err / excursion[j]);
        }
        println!();
    }
}
