//! The integrators against a converged reference on the default experiment (the 1 deg elevator
//! doublet of the golden run, the autopilot on): classical RK4 at `integrator_step` 5e-4 s is the
//! reference, and each method at the default 0.01 s step is measured against it as
//! the largest error over the run divided by the reference's excursion (max - min). With
//! `dynamic_propulsion` the reference is RK4 at 1e-5 s, too slow to run each time: it
//! is recorded in `tests/data/dynamic_propulsion_rk4_1e-5.txt` by
//! `BLESS=1 cargo test --release --test integrators -- --ignored reference_file`.

mod support;

use support::fmu::{self, H};
use HypersonicVehicle::model::config::DEFAULT_VEHICLE_JSON;
use HypersonicVehicle::model::vehicle::{default_scenario, Inputs, Scenario, Simulation, Words};

/// Communication steps of the default experiment to its stop time (modelDescription.xml).
const STEPS: usize = 2000;

/// The third mode no worse than RK4 at 0.01 s (its 1.3e-2 of its excursion; measured
/// 4.5e-4 with the exponential integrator, 3.0e-3 with RK4 on this vehicle with its default
/// actuators, which smooth the doublet's steps; 4.1e-4 and 3.4e-2 with the ideal actuators).
const MODE3_TARGET: f64 = 1.3e-2;
/// The rigid-body states within 3e-5 of their excursions (RK4 at 0.01 s with the ideal
/// actuators: 3.0e-5 on pitch rate; the exponential integrators, measured with the default
/// actuators: 2.7e-6 (alpha) to 2.1e-5 (Q), with the ideal ones 2.3e-7 (h) to 2.2e-6 (Q); at
/// 0.01 s communication steps the error-controlled one is the fixed-step one bit for bit).
const RIGID_TARGET: f64 = 3e-5;

/// Every how many communication points the dynamic-propulsion reference is recorded.
const RECORD_EVERY: usize = 5;
const DYNAMIC_REFERENCE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/dynamic_propulsion_rk4_1e-5.txt"
);

/// The quantities compared: rigid body, modal coordinates and (dynamic propulsion) the duct.
const NAMES: [&str; 11] = [
    "V", "gamma", "h", "alpha", "Q", "eta_1", "eta_2", "eta_3", "rho_s", "mdot", "rho_s*Tt",
];
type Row = [f64; 11];

fn scenario(method: i32, step: f64, dynamic: bool) -> Scenario {
    let mut sc = default_scenario();
    sc.integrator_method = method;
    sc.integrator_step = step;
    sc.dynamic_propulsion = dynamic;
    sc
}

/// The compared quantities at every communication point of the default experiment.
fn run(method: i32, step: f64, dynamic: bool) -> Vec<Row> {
    run_with(method, step, dynamic, |_| 0.0)
}

/// A 0.2 deg, 0.5 Hz elevator sine sampled at every communication point (rad) at step `k`: an
/// input that changes every step, as a controller in the loop makes it.
fn every_step(k: usize) -> f64 {
    0.2f64.to_radians() * (std::f64::consts::TAU * 0.5 * k as f64 * H).sin()
}

/// [`run`] with `extra(k)` (rad) added to the doublet's elevator at communication step `k`.
fn run_with(method: i32, step: f64, dynamic: bool, extra: impl Fn(usize) -> f64) -> Vec<Row> {
    run_scenario(&scenario(method, step, dynamic), 1, extra)
}

/// The default experiment of `sc` at communication steps of `every` times `H` (the doublet's
/// times are multiples of it), with `extra(k)` (rad) added to the elevator at step `k` (in
/// units of `H`): the compared quantities at every communication point.
fn run_scenario(sc: &Scenario, every: usize, extra: impl Fn(usize) -> f64) -> Vec<Row> {
    let dynamic = sc.dynamic_propulsion;
    let mut sim = Simulation::new(DEFAULT_VEHICLE_JSON, sc, 0.0).expect("initialization");
    let pick = |sim: &Simulation| {
        let (o, x) = (sim.outputs(), sim.state());
        let n = x.len();
        let duct = if dynamic {
            [x[n - 3], x[n - 2], x[n - 1]]
        } else {
            [0.0; 3]
        };
        [
            o.velocity,
            o.flight_path_angle,
            o.altitude,
            o.alpha,
            o.pitch_rate,
            o.eta[0],
            o.eta[1],
            o.eta[2],
            duct[0],
            duct[1],
            duct[2],
        ]
    };
    let mut out = vec![pick(&sim)];
    for k in (0..STEPS).step_by(every) {
        let inp = Inputs {
            delta_elevator: fmu::doublet_elevator_rad(k as f64 * H) + extra(k),
            ..Inputs::default()
        };
        sim.do_step(k as f64 * H, every as f64 * H, &inp)
            .expect("step");
        out.push(pick(&sim));
    }
    out
}

/// Largest error relative to the reference's excursion, per quantity (a quantity without
/// excursion gives NaN).
fn errors<'a>(run: impl Iterator<Item = &'a Row>, reference: &[Row]) -> Row {
    let mut worst = [0.0f64; 11];
    for (a, b) in run.zip(reference) {
        for q in 0..11 {
            worst[q] = worst[q].max((a[q] - b[q]).abs());
        }
    }
    let mut e = [0.0; 11];
    for (q, e) in e.iter_mut().enumerate() {
        let (lo, hi) = reference
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), r| (a.min(r[q]), b.max(r[q])));
        *e = worst[q] / (hi - lo);
    }
    e
}

fn show(name: &str, e: &Row, count: usize) {
    let shown: Vec<String> = NAMES
        .iter()
        .zip(e)
        .take(count)
        .map(|(n, v)| format!("{n} {v:.2e}"))
        .collect();
    println!("{name} at {H} s, error / excursion: {}", shown.join(", "));
}

fn assert_targets(e: &Row) {
    for (n, v) in NAMES.iter().zip(e).take(5) {
        assert!(*v < RIGID_TARGET, "{n}: {v:.3e} of its excursion");
    }
    assert!(e[7] < MODE3_TARGET, "eta_3: {:.3e} of its excursion", e[7]);
}

#[test]
#[ignore = "slow: 40 000 reference RK4 steps; run with cargo test --release -- --ignored"]
fn ref_exponential_integrator_meets_the_accuracy_targets() {
    let reference = run(4, 5e-4, false);
    for (name, method) in [("RK4", 4), ("exponential", 6), ("error-controlled", 7)] {
        let e = errors(run(method, H, false).iter(), &reference);
        show(name, &e, 8);
        if method != 4 {
            assert_targets(&e);
        }
    }
}

/// The error-controlled exponential integrator (the default) at communication steps of 0.05
/// and 0.1 s, where its steps grow beyond integrator_step between the doublet's input steps,
/// against the RK4 reference at the common points: the same targets (measured at
/// integrator_tolerance 1e-6 with the default actuators: rigid body 4.5e-6 (alpha) to 2.0e-5
/// (Q) at 0.05 s, 4.5e-6 (alpha) to 1.7e-5 (h) at 0.1 s, eta_3 2.6e-4; with the ideal ones
/// 1.0e-6 (V) to 3.6e-6 (Q) at 0.05 s, 8.4e-7 to 2.8e-6 at 0.1 s, eta_3 4.7e-4; the
/// fixed-step method at integrator_step 0.05 s: Q 2.5e-4).
#[test]
#[ignore = "slow: 40 000 reference RK4 steps; run with cargo test --release -- --ignored"]
fn ref_error_controlled_exponential_meets_the_targets_at_long_communication_steps() {
    let reference = run(4, 5e-4, false);
    for every in [5, 10] {
        let r = run_scenario(&default_scenario(), every, |_| 0.0);
        let e = errors(
            r.iter(),
            &reference.iter().step_by(every).copied().collect::<Vec<_>>(),
        );
        show(
            &format!("error-controlled, communication step {}", every as f64 * H),
            &e,
            8,
        );
        assert_targets(&e);
    }
}

/// The same targets with an input that changes at every communication point (the doublet plus
/// [`every_step`]): the exponential integrator moves its history onto each new input instead
/// of restarting (measured with the default actuators: rigid body 2.9e-6 (alpha) to 2.1e-5
/// (Q), eta_3 4.5e-4 of the excursions, RK4 2.3e-6 (Q), 2.7e-3; with the ideal ones 6e-7
/// (alpha) to 2.4e-6 (h), eta_3 4.0e-4, RK4 2.6e-5 (Q), 3.3e-2).
#[test]
#[ignore = "slow: 40 000 reference RK4 steps; run with cargo test --release -- --ignored"]
fn ref_exponential_integrator_meets_the_targets_with_an_input_changing_every_step() {
    let reference = run_with(4, 5e-4, false, every_step);
    for (name, method) in [("RK4", 4), ("exponential", 6), ("error-controlled", 7)] {
        let e = errors(run_with(method, H, false, every_step).iter(), &reference);
        show(name, &e, 8);
        if method != 4 {
            assert_targets(&e);
        }
    }
}

/// The recorded RK4 1e-5 s run with the duct dynamics (see the module doc): rows of every
/// `RECORD_EVERY`-th communication point.
fn dynamic_reference() -> Vec<Row> {
    let text = std::fs::read_to_string(DYNAMIC_REFERENCE).expect("reference file");
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let v: Vec<f64> = l.split(' ').map(|t| t.parse().expect("number")).collect();
            v[1..].try_into().expect("11 values after the time")
        })
        .collect()
}

/// `dynamic_propulsion = true` at the default 0.01 s step: RK4 there stops at 0.03 s (the duct's
/// millisecond dynamics are beyond its stability limit); both exponential integrators meet the
/// accuracy rule of the default step (3e-5 of the rigid-body excursions) against RK4 at
/// 1e-5 s (measured with the default actuators: rigid body 2.7e-6 (alpha) to 1.9e-5 (Q), eta_3
/// 2.6e-4 of the excursions; with the ideal ones 2.3e-7 (h) to 2.0e-6 (Q), eta_3 4.3e-4; the
/// error-controlled one at 0.05 s communication steps the same within 1.3e-6 (h), with steps of 0.01 s through the doublet's response, 2-6 s, and of
/// 0.025-0.05 s before and after it).
#[test]
#[ignore = "release: 20 s of the default experiment; run with cargo test --release -- --ignored"]
fn ref_dynamic_propulsion_at_the_default_step() {
    let reference = dynamic_reference();
    for method in [6, 7] {
        let r = run(method, H, true);
        let e = errors(r.iter().step_by(RECORD_EVERY), &reference);
        show(&format!("method {method}, dynamic propulsion"), &e, 11);
        assert_targets(&e);
        // The duct states themselves (no acceptance bound; measured 2.0e-5 to 4.0e-5 of
        // their excursions with the default actuators, 1.3e-4 to 1.8e-4 with the ideal ones,
        // the largest just after the doublet's steps; this bound guards that level).
        for (n, v) in NAMES.iter().zip(&e).skip(8) {
            assert!(*v < 4e-4, "{n}: {v:.3e} of its excursion");
        }
    }
    // The error-controlled default at 0.05 s communication steps (the reference's points),
    // where its steps grow: the same targets and duct bound.
    let r = run_scenario(&scenario(7, H, true), RECORD_EVERY, |_| 0.0);
    let e = errors(r.iter(), &reference);
    show(
        "method 7, dynamic propulsion, communication step 0.05",
        &e,
        11,
    );
    assert_targets(&e);
    for (n, v) in NAMES.iter().zip(&e).skip(8) {
        assert!(*v < 4e-4, "{n}: {v:.3e} of its excursion");
    }
}

/// Recomputes the recorded dynamic-propulsion reference (2 million RK4 steps, minutes in
/// release) and checks the file against it; `BLESS=1` writes the file instead.
#[test]
#[ignore = "very slow: 2 million RK4 steps; run with cargo test --release -- --ignored reference_file"]
fn ref_dynamic_propulsion_reference_file_is_current() {
    let r = run(4, 1e-5, true);
    let rows: Vec<&Row> = r.iter().step_by(RECORD_EVERY).collect();
    if std::env::var_os("BLESS").is_some() {
        let mut text = String::from(
            "# The default experiment with dynamic_propulsion = true, classical RK4 at integrator_step\n\
             # 1e-5 s (tests/integrators.rs, ref_dynamic_propulsion_reference_file_is_current, BLESS=1).\n\
             # time V gamma h alpha Q eta_1 eta_2 eta_3 rho_s mdot rho_s*Tt (SI, duct per m span)\n",
        );
        for (k, row) in rows.iter().enumerate() {
            text.push_str(&format!("{:?}", (k * RECORD_EVERY) as f64 * H));
            for v in row.iter() {
                text.push_str(&format!(" {v:?}"));
            }
            text.push('\n');
        }
        std::fs::write(DYNAMIC_REFERENCE, text).expect("write reference");
        return;
    }
    let recorded = dynamic_reference();
    assert_eq!(recorded.len(), rows.len());
    let e = errors(rows.into_iter(), &recorded);
    // Equal up to round-off of another build (the reference's own error is far larger).
    for (n, v) in NAMES.iter().zip(&e) {
        assert!(
            *v < 1e-9,
            "{n}: the recorded reference is stale by {v:.3e} of its excursion"
        );
    }
}

/// The error control itself, on the default vehicle at 0.1 s communication steps: the level
/// rises while the trimmed vehicle flies steadily (2 s), falls to 0 at the 1 deg elevator step
/// and stays below its steady value while the short-period response rings (the next 0.5 s);
/// in a steady cruise at 1 s communication steps (constant mass) it rises to at least 4 (steps
/// of about 0.16 s and longer; measured 5, 0.25 s steps).
#[test]
fn adaptive_level_falls_at_an_input_step_and_rises_in_a_cruise() {
    let sc = scenario(7, H, false);
    let mut sim = Simulation::new(DEFAULT_VEHICLE_JSON, &sc, 0.0).expect("initialization");
    let elevator = |deg: f64| Inputs {
        delta_elevator: deg.to_radians(),
        ..Inputs::default()
    };
    for k in 0..20 {
        sim.do_step(k as f64 * 0.1, 0.1, &elevator(0.0))
            .expect("step");
    }
    let steady = sim.integrator_level();
    assert!(steady >= 3, "level {steady} after 2 s of steady flight");
    for k in 20..25 {
        sim.do_step(k as f64 * 0.1, 0.1, &elevator(1.0))
            .expect("step");
        let level = sim.integrator_level();
        assert!(
            level < steady,
            "level {level} at {} s after the input step",
            k - 19
        );
    }
    let mut cruise = sc.clone();
    cruise.constant_mass = true;
    let mut sim = Simulation::new(DEFAULT_VEHICLE_JSON, &cruise, 0.0).expect("initialization");
    for k in 0..30 {
        sim.do_step(k as f64, 1.0, &Inputs::default())
            .expect("step");
    }
    assert!(
        sim.integrator_level() >= 4,
        "level {}",
        sim.integrator_level()
    );
}

/// The error-controlled result converges as integrator_tolerance falls: 6 s of the default
/// experiment (the doublet's first step at 2 s) at 0.1 s communication steps, against the
/// fixed-step exponential method at a tenth of integrator_step (1e-3 s; its own error is 1e3
/// times smaller than at 1e-2 s, order 3). The largest pitch-rate error falls as the
/// tolerance falls from 1e-4 to 1e-8, down to the error of the fixed step at integrator_step
/// (the shortest step the method takes; within 10 % of it at 1e-8) from more than 5 times it
/// at 1e-4 (measured: 2.6e-6, 3.6e-7, 4.3e-8, 9.7e-9, 9.1e-9 rad/s at 1e-4..1e-8; the fixed
/// step 9.9e-9).
#[test]
fn adaptive_result_converges_as_the_tolerance_falls() {
    let q_of = |sc: &Scenario| -> Vec<f64> {
        let mut sim = Simulation::new(DEFAULT_VEHICLE_JSON, sc, 0.0).expect("initialization");
        (0..60)
            .map(|k| {
                let de = if k >= 20 { 1f64.to_radians() } else { 0.0 };
                let inp = Inputs {
                    delta_elevator: de,
                    ..Inputs::default()
                };
                sim.do_step(k as f64 * 0.1, 0.1, &inp).expect("step");
                sim.outputs().pitch_rate
            })
            .collect()
    };
    // the ideal actuators, for which the numbers above were measured (with actuator dynamics
    // the errors fall as well, to 2.3e-8 against the fixed step's 2.1e-8)
    let actuators = false;
    let with = |mut sc: Scenario| {
        sc.actuator_dynamics = actuators;
        sc
    };
    let reference = q_of(&with(scenario(6, H / 10.0, false)));
    let error = |q: Vec<f64>| {
        q.iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    let fixed = error(q_of(&with(scenario(6, H, false))));
    let errors: Vec<f64> = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8]
        .iter()
        .map(|&tol| {
            let mut sc = scenario(7, H, false);
            sc.integrator_tolerance = tol;
            sc.actuator_dynamics = actuators;
            error(q_of(&sc))
        })
        .collect();
    let shown: Vec<String> = errors.iter().map(|d| format!("{d:.2e}")).collect();
    println!("pitch-rate error at tolerances 1e-4..1e-8: {shown:?}; fixed step {fixed:.2e}");
    for w in errors.windows(2) {
        assert!(w[1] <= w[0] * 1.05, "{shown:?}");
    }
    assert!(errors[0] > 5.0 * fixed, "{shown:?}, fixed step {fixed:e}");
    assert!(errors[4] < 1.1 * fixed, "{shown:?}, fixed step {fixed:e}");
}

/// Communication steps `from..to` with a held 0.2 deg elevator input.
fn stepped(from: usize, to: usize, sim: &mut Simulation) {
    let inp = Inputs {
        delta_elevator: 0.2f64.to_radians(),
        ..Inputs::default()
    };
    for k in from..to {
        sim.do_step(k as f64 * H, H, &inp).expect("step");
    }
}

/// Saves `sc` after 50 steps of `input(k)`, restores into a fresh simulation with the input of
/// the next step (as the importer set it before restoring), and checks that 30 more steps of
/// both are bit-identical.
fn assert_restore_continues(sc: &Scenario, input: impl Fn(usize) -> Inputs) {
    let steps = |from: usize, to: usize, sim: &mut Simulation| {
        for k in from..to {
            sim.do_step(k as f64 * H, H, &input(k)).expect("step");
        }
    };
    let mut a = Simulation::new(DEFAULT_VEHICLE_JSON, sc, 0.0).expect("initialization");
    steps(0, 50, &mut a);
    let mut saved = Words::default();
    a.save(&mut saved).expect("save");
    let mut b = Simulation::new(DEFAULT_VEHICLE_JSON, sc, 0.0).expect("initialization");
    b.restore(&mut Words::reading(&saved.words), &input(50))
        .expect("restore");
    steps(50, 80, &mut a);
    steps(50, 80, &mut b);
    assert_eq!(a.outputs(), b.outputs());
    assert_eq!(a.state(), b.state());
}

/// The exponential integrator's history (its Jacobian and previous points) is part of the
/// saved state: a restored run continues bit for bit, and a restore into a fresh simulation
/// gives the same continuation as the original; with and without the duct dynamics, with a
/// held input and with one that changes at every step (the history moved onto each new input).
#[test]
fn repeat_exponential_integrator_restores_bit_for_bit() {
    let held = |_| Inputs {
        delta_elevator: 0.2f64.to_radians(),
        ..Inputs::default()
    };
    let changing = |k| Inputs {
        delta_elevator: every_step(k),
        ..Inputs::default()
    };
    for method in [6, 7] {
        for dynamic in [false, true] {
            assert_restore_continues(&scenario(method, H, dynamic), held);
            assert_restore_continues(&scenario(method, H, dynamic), changing);
        }
    }
}

/// The error-controlled steps' level and unequally spaced history are saved too: at 0.1 s
/// communication steps (levels above 0) a restored run continues bit for bit, through an input
/// step just after the restore.
#[test]
fn repeat_error_controlled_integrator_restores_bit_for_bit() {
    let sc = scenario(7, H, false);
    let input = |k: usize| Inputs {
        delta_elevator: if k >= 25 { 1f64.to_radians() } else { 0.0 },
        ..Inputs::default()
    };
    let steps = |from: usize, to: usize, sim: &mut Simulation| {
        for k in from..to {
            sim.do_step(k as f64 * 0.1, 0.1, &input(k)).expect("step");
        }
    };
    let mut a = Simulation::new(DEFAULT_VEHICLE_JSON, &sc, 0.0).expect("initialization");
    steps(0, 23, &mut a);
    assert!(a.integrator_level() > 0, "level {}", a.integrator_level());
    let mut saved = Words::default();
    a.save(&mut saved).expect("save");
    let mut b = Simulation::new(DEFAULT_VEHICLE_JSON, &sc, 0.0).expect("initialization");
    b.restore(&mut Words::reading(&saved.words), &input(23))
        .expect("restore");
    steps(23, 40, &mut a);
    steps(23, 40, &mut b);
    assert_eq!(a.outputs(), b.outputs());
    assert_eq!(a.state(), b.state());
}

/// Simulations with the exponential integrator on several threads are bit-identical to a
/// serial run (the integrator keeps no shared state).
#[test]
fn repeat_exponential_integrator_is_bit_identical_on_threads() {
    for method in [6, 7] {
        let sc = scenario(method, H, true);
        let go = || {
            let mut s = Simulation::new(DEFAULT_VEHICLE_JSON, &sc, 0.0).expect("initialization");
            stepped(0, 60, &mut s);
            s.state().to_vec()
        };
        let serial = go();
        let parallel: Vec<Vec<f64>> = std::thread::scope(|scope| {
            let hs: Vec<_> = (0..3).map(|_| scope.spawn(go)).collect();
            hs.into_iter().map(|h| h.join().expect("thread")).collect()
        });
        for p in parallel {
            assert_eq!(p, serial);
        }
    }
}
