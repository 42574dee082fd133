//! The performance table (manual, "Performance"), measured through the C API (no Python):
//! `cargo run --release --example perf_table`. For the default experiment (20 s, 1 deg elevator
//! doublet at 2-4 s, autopilot on) at communication steps 0.005-0.1 s: the real-time factor
//! (median of 3 runs) and the error against classical RK4 at `integrator_step` 5e-4 (largest
//! deviation at the common 0.1 s points, relative to the reference's excursion), and the
//! initialization time (instantiate to the end of initialization, trim included, median of 7).
//! Also: the cost of one derivative evaluation (in-process, at the trim), the per-evaluation
//! cost against the retained modes (1 to 10) and the cost of a 1 s TPS step against the nodes per
//! layer (32 to 256), each with its fitted exponent, and the machine (CPU model, logical cores);
//! the wall time of a two-hour cruise (1 s communication steps, one run, with the default and
//! with the fixed-step exponential method); and the 0.01 s rows again with inputs that change
//! at every step as a controller in the loop makes them (a sine on the doublet's elevator, then
//! on the equivalence ratio as well), against RK4 at the reference step with the same inputs.
//! The README's "Performance" table is this program's output.

#[path = "../tests/support/fmu.rs"]
mod fmu;

use fmu::{Fmu, OK};
use std::time::Instant;
use HypersonicVehicle::model::aero::PistonTheory;
use HypersonicVehicle::model::config::{parse, DEFAULT_VEHICLE_JSON};
use HypersonicVehicle::model::constants::W_M2_PER_BTU_FT2_S;
use HypersonicVehicle::model::thermal::{ConstantFlux, Thermal};
use HypersonicVehicle::model::vehicle::coupling::SlowModels;
use HypersonicVehicle::model::vehicle::plant::{
    Controls, Layout, Plant, PlantOptions, Scratch, SlowState, Vehicle,
};
use HypersonicVehicle::model::vehicle::{default_scenario, Inputs, Simulation};

const STOP_S: f64 = 20.0;
/// The long cruise (s).
const CRUISE_S: f64 = 7200.0;
const REFERENCE_STEP_S: f64 = 5e-4;
const COMPARED: [&str; 6] = [
    "velocity",
    "altitude",
    "alpha",
    "pitch_rate",
    "eta_1",
    "eta_3",
];

/// Classical Runge-Kutta's `integrator_method` (the reference, and an option).
const RK4: i32 = 4;
/// The fixed-step exponential method's `integrator_method` (an option; the default before the
/// error-controlled one, method 7).
const FIXED_EXPONENTIAL: i32 = 6;

/// The inputs of a run: the experiment's doublet, with a sine sampled at every communication
/// point added to the elevator (0.2 deg, 0.5 Hz) and to the equivalence ratio (0.005, 0.3 Hz),
/// inputs that change at every step as a controller in the loop makes them.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Input {
    Doublet,
    ElevatorEveryStep,
    ElevatorAndFuelEveryStep,
}

impl Input {
    /// (elevator (rad), equivalence-ratio increment) at time `t` (s).
    fn at(self, t: f64) -> (f64, f64) {
        let doublet = fmu::doublet_elevator_rad(t);
        let sine = |amplitude: f64, hz: f64| amplitude * (std::f64::consts::TAU * hz * t).sin();
        match self {
            Input::Doublet => (doublet, 0.0),
            Input::ElevatorEveryStep => (doublet + sine(0.2f64.to_radians(), 0.5), 0.0),
            Input::ElevatorAndFuelEveryStep => {
                (doublet + sine(0.2f64.to_radians(), 0.5), sine(0.005, 0.3))
            }
        }
    }

    fn label(self) -> &'static str {
        match self {
            Input::Doublet => "",
            Input::ElevatorEveryStep => ", elevator changing every step",
            Input::ElevatorAndFuelEveryStep => {
                ", elevator and equivalence ratio changing every step"
            }
        }
    }
}

/// Runs the experiment at communication step `h` (with `integrator_method` and
/// `integrator_step`, if given); returns the wall time (s) and the compared outputs at every
/// 0.1 s.
fn run(h: f64, method: Option<i32>, integrator_step: Option<f64>) -> (f64, Vec<Vec<f64>>) {
    run_input(h, method, integrator_step, Input::Doublet)
}

/// [`run`] with the inputs `input`.
fn run_input(
    h: f64,
    method: Option<i32>,
    integrator_step: Option<f64>,
    input: Input,
) -> (f64, Vec<Vec<f64>>) {
    let uri = fmu::resource_uri();
    let controls = [
        fmu::vr("delta_elevator"),
        fmu::vr("delta_equivalence_ratio"),
    ];
    let vrs: Vec<u32> = COMPARED.iter().map(|n| fmu::vr(n)).collect();
    let mut f = Fmu::instantiate("perf", Some(&uri)).expect("instantiate");
    if let Some(step) = integrator_step {
        assert_eq!(f.set_real(&[fmu::vr("integrator_step")], &[step]), OK);
    }
    if let Some(m) = method {
        let vr = fmu::vr("integrator_method");
        assert_eq!(
            unsafe { HypersonicVehicle::fmi2::fmi2SetInteger(f.c, &vr, 1, &m) as i32 },
            OK
        );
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
        let (de, dphi) = input.at(t);
        assert_eq!(f.set_real(&controls, &[de, dphi]), OK);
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

/// One evaluation of the vehicle with `modes` retained modes (s, median of 9 batches), at the
/// default trim's flight condition and controls (from the 3-mode simulation `x3`, `ctl`), the
/// modal coordinates at rest. The FMU reports 3 modes at most; the plant takes up to 10.
fn evaluation_cost_with_modes_s(modes: usize, x3: &[f64], ctl: &Controls) -> f64 {
    let mut doc = parse(DEFAULT_VEHICLE_JSON).expect("config");
    doc["structure"]["retained_modes"] = serde_json::json!(modes);
    let plant = Plant::from_config(&doc).expect("plant");
    let models = SlowModels::new(
        &plant,
        plant.thermal.initial_state(300.0),
        x3[Layout::FUEL],
        0.0,
        1.0,
    )
    .expect("slow models");
    let mut slow = SlowState::new(models.wall(&plant));
    models
        .solve_modes_in_force(&plant, &mut slow, false)
        .expect("modes");
    let layout = Layout {
        modes,
        duct: false,
        actuators: false,
    };
    let vehicle = Vehicle {
        plant,
        opts: PlantOptions {
            piston: PistonTheory::Linear,
            dynamic_propulsion: false,
            constant_mass: false,
            piston_reference_m_s: None,
        },
        layout,
    };
    let mut x = vec![0.0; layout.len()];
    x[..=Layout::FUEL].copy_from_slice(&x3[..=Layout::FUEL]);
    let (mut dx, mut scratch) = (vec![0.0; x.len()], Scratch::default());
    median(
        (0..9)
            .map(|_| {
                let t0 = Instant::now();
                for _ in 0..EVALS_PER_BATCH {
                    scratch.forget_kept(); // each one in full
                    let d = vehicle.derivatives(&slow, 0.0, &x, ctl, &mut dx, &mut scratch);
                    std::hint::black_box(d.expect("eval"));
                }
                t0.elapsed().as_secs_f64() / EVALS_PER_BATCH as f64
            })
            .collect(),
    )
}

/// A 1 s step of one TPS station with `n` nodes per layer under Doman's (2007) case-1 flux (s,
/// median of 7), the default scheme.
fn tps_step_cost_s(n: usize) -> f64 {
    let mut doc = parse(DEFAULT_VEHICLE_JSON).expect("config");
    let t = &mut doc["thermal"];
    t["stations"] = serde_json::json!([{ "surface": "lower", "station_ft": 50.0 }]);
    t["min_stable_step_s"] = serde_json::json!(1e-9);
    for l in 0..3 {
        t["layers"][l]["nodes"] = serde_json::json!(n);
    }
    let th = Thermal::from_config(&doc).expect("thermal");
    let heating = ConstantFlux(15.0 * W_M2_PER_BTU_FT2_S);
    let mut warm = th.initial_state(300.0);
    th.step(&mut warm, 60.0, &heating).expect("warm-up");
    median(
        (0..7)
            .map(|_| {
                let mut st = warm.clone();
                let t0 = Instant::now();
                std::hint::black_box(th.step(&mut st, 1.0, &heating).expect("step"));
                t0.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

/// Least-squares slope of ln(cost) against ln(size).
fn exponent(points: &[(usize, f64)]) -> f64 {
    let p: Vec<(f64, f64)> = points
        .iter()
        .map(|(n, c)| ((*n as f64).ln(), c.ln()))
        .collect();
    let k = p.len() as f64;
    let mx = p.iter().map(|q| q.0).sum::<f64>() / k;
    let my = p.iter().map(|q| q.1).sum::<f64>() / k;
    p.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum::<f64>()
        / p.iter().map(|q| (q.0 - mx).powi(2)).sum::<f64>()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The options (`--help` lists them).
#[derive(clap::Parser)]
#[command(about = "Times the FMU's evaluation, initialization and steps for the README's table")]
struct Cli {
    /// For a profiler: only the evaluation loop
    #[arg(long)]
    evaluations: bool,
    /// For a profiler: 20 in-process initializations (trim included)
    #[arg(long)]
    initializations: bool,
}

fn main() {
    let args = <Cli as clap::Parser>::parse();
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    if args.evaluations {
        // For a profiler: only the evaluation loop.
        println!(
            "one derivative evaluation: {:.2} us",
            evaluation_cost_s() * 1e6
        );
        return;
    }
    if args.initializations {
        // For a profiler: 20 in-process initializations (trim included).
        for _ in 0..20 {
            let s = Simulation::new(DEFAULT_VEHICLE_JSON, &default_scenario(), 0.0);
            std::hint::black_box(s.expect("trim"));
        }
        return;
    }
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    println!(
        "* machine: {cpu}, {cores} logical cores, shared with other work (medians of several \
         runs)"
    );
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
        "* initialization (fmi2Instantiate to the end of fmi2ExitInitializationMode, trim \
         included): {:.2} ms",
        init * 1e3
    );
    println!(
        "* one derivative evaluation of the coupled vehicle (default fidelity, at the trim): \
         {:.1} us",
        evaluation_cost_s() * 1e6
    );
    let mut sim = Simulation::new(DEFAULT_VEHICLE_JSON, &default_scenario(), 0.0).expect("trim");
    if let Some((_, msg)) = sim
        .drain_events()
        .into_iter()
        .find(|(_, m)| m.starts_with("trim converged"))
    {
        println!("* {msg}");
    }
    let o = sim.outputs();
    let ctl = Controls {
        elevator_rad: o.elevator,
        canard_rad: 0.0,
        equivalence_ratio: o.equivalence_ratio,
        diffuser_area_ratio: o.diffuser_area_ratio,
        gust_up_m_s: 0.0,
        gust_forward_m_s: 0.0,
    };
    let modes: Vec<(usize, f64)> = (1..=10)
        .map(|n| (n, evaluation_cost_with_modes_s(n, sim.state(), &ctl)))
        .collect();
    print!("* one evaluation against the retained modes (us):");
    for (n, c) in &modes {
        print!(" {n}: {:.1}", c * 1e6);
    }
    println!("; fitted exponent {:.2}", exponent(&modes));
    let tps: Vec<(usize, f64)> = [32, 64, 128, 256]
        .iter()
        .map(|&n| (n, tps_step_cost_s(n)))
        .collect();
    print!("* 1 s TPS step of one station against the nodes per layer (us):");
    for (n, c) in &tps {
        print!(" {n}: {:.0}", c * 1e6);
    }
    println!("; fitted exponent {:.2}", exponent(&tps));
    println!();
    let (cruise_s, track) = cruise(None);
    let (cruise_fixed, track_fixed) = cruise(Some(FIXED_EXPONENTIAL));
    let worst = |i: usize| {
        track
            .iter()
            .zip(&track_fixed)
            .map(|(a, b)| (a[i] - b[i]).abs())
            .fold(0.0, f64::max)
    };
    println!(
        "* two-hour cruise (the default scenario at constant mass, autopilot on, 1 s communication \
         steps, in process, one run each): {cruise_s:.1} s at the default settings; \
         {cruise_fixed:.1} s with the fixed-step exponential method (integrator_method \
         {FIXED_EXPONENTIAL}) at the default integrator_step, which differs from the default by \
         at most {:.1e} in Mach, {:.1e} m in altitude, {:.1e} rad/s in omega_1",
        worst(0),
        worst(1),
        worst(2)
    );
    let (_, reference) = run(0.01, Some(RK4), Some(REFERENCE_STEP_S));
    let excursion = excursions(&reference);
    // a blank line: the table is a table of its own, not the list item above
    println!();
    print!("| communication step (s) | integrator | real-time factor |");
    for n in COMPARED {
        print!(" {n} error / excursion |");
    }
    println!();
    println!("|---|---|---|{}", "---|".repeat(COMPARED.len()));
    for (h, method) in [0.005, 0.01, 0.02, 0.05, 0.1]
        .into_iter()
        .flat_map(|h| [(h, None), (h, Some(FIXED_EXPONENTIAL)), (h, Some(RK4))])
    {
        timed_row(h, method, Input::Doublet, &reference, &excursion);
    }
    // Inputs changing at every step, against RK4 at the reference step with the same inputs.
    for input in [Input::ElevatorEveryStep, Input::ElevatorAndFuelEveryStep] {
        let (_, reference) = run_input(0.01, Some(RK4), Some(REFERENCE_STEP_S), input);
        let excursion = excursions(&reference);
        for method in [None, Some(FIXED_EXPONENTIAL), Some(RK4)] {
            timed_row(0.01, method, input, &reference, &excursion);
        }
    }
}

/// Three runs of [`run_input`] at communication step `h` with `method` (None: the default),
/// printed as one table row against `reference`.
fn timed_row(h: f64, method: Option<i32>, input: Input, reference: &[Vec<f64>], excursion: &[f64]) {
    let mut rows = Vec::new();
    let times: Vec<f64> = (0..3)
        .map(|_| {
            let (t, r) = run_input(h, method, None, input);
            rows = r;
            t
        })
        .collect();
    let name = match method {
        Some(RK4) => "RK4 (option)",
        Some(_) => "exponential Adams, fixed step (option)",
        None => "exponential Adams, error-controlled (default)",
    };
    print_row(
        &format!("| {h} | {name}{} |", input.label()),
        &times,
        &rows,
        reference,
        excursion,
    );
}

/// The two-hour cruise at 1 s communication steps with `integrator_method` (None: the
/// default), at constant mass: the wall time (s) and (Mach, altitude m, omega_1 rad/s) at every
/// minute.
fn cruise(method: Option<i32>) -> (f64, Vec<[f64; 3]>) {
    let mut sc = default_scenario();
    // the README's two-hour cruise: the configured fuel lasts about 36 minutes
    sc.constant_mass = true;
    if let Some(m) = method {
        sc.integrator_method = m;
    }
    let mut sim = Simulation::new(DEFAULT_VEHICLE_JSON, &sc, 0.0).expect("trim");
    let mut track = Vec::new();
    let t0 = Instant::now();
    for k in 0..CRUISE_S as usize {
        sim.do_step(k as f64, 1.0, &Inputs::default())
            .expect("cruise step");
        if (k + 1) % 60 == 0 {
            let o = sim.outputs();
            track.push([o.mach, o.altitude, o.omega[0]]);
        }
    }
    (t0.elapsed().as_secs_f64(), track)
}

/// Each compared output's excursion (max - min) over the reference run.
fn excursions(reference: &[Vec<f64>]) -> Vec<f64> {
    (0..COMPARED.len())
        .map(|j| {
            let col = reference.iter().map(|r| r[j]);
            col.clone().fold(f64::NEG_INFINITY, f64::max) - col.fold(f64::INFINITY, f64::min)
        })
        .collect()
}

/// One table row: `head`, the real-time factor of the median wall time of `times`, and each
/// output's largest deviation from `reference` relative to its excursion.
fn print_row(
    head: &str,
    times: &[f64],
    rows: &[Vec<f64>],
    reference: &[Vec<f64>],
    excursion: &[f64],
) {
    print!("{head} {:.0} |", STOP_S / median(times.to_vec()));
    for j in 0..COMPARED.len() {
        let err = rows
            .iter()
            .zip(reference)
            .map(|(a, b)| (a[j] - b[j]).abs())
            .fold(0.0, f64::max);
        print!(" {:.1e} |", err / excursion[j]);
    }
    println!();
}
