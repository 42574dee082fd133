//! The physics at the edges, through the C API: every parameter at and beyond the limits the model
//! documents (modelDescription.xml declares no max, and a min for initial_soak_time alone; the
//! limits are those of the parameter descriptions and of the model's checks), extreme inputs,
//! and trims at 200 random points of the
//! envelope. Each run must end in one of three ways (FMI 2.0.4 section 4.2.3):
//! - finite outputs throughout;
//! - fmi2Discard with a message, fmi2Terminated true and fmi2LastSuccessfulTime inside the step;
//! - an initialization error with its reason logged.
//!
//! No Real is ever NaN or infinite. `cargo test --release --test physics_edges -- --ignored
//! --nocapture` prints the table of the manual's "Runs at the edges" (docs/manual/robustness.md).

mod support;

use support::fmu::{self, Fmu, CAPTURES_LOG, DISCARD, H, OK};
use HypersonicVehicle::fmi2;

/// Length of each run (s): long enough for the short-period and first bending responses.
const RUN_S: f64 = 2.0;
const DEG: f64 = std::f64::consts::PI / 180.0;

#[derive(Debug, Clone, Copy)]
enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// How a run ended.
enum Outcome {
    Finite,
    Discard { t: f64, why: String },
    InitError(String),
}

fn set(f: &Fmu, name: &str, v: Value) -> i32 {
    let vr = fmu::vr(name);
    unsafe {
        match v {
            Value::Real(x) => fmi2::fmi2SetReal(f.c, &vr, 1, &x) as i32,
            Value::Integer(i) => fmi2::fmi2SetInteger(f.c, &vr, 1, &i) as i32,
            Value::Boolean(b) => fmi2::fmi2SetBoolean(f.c, &vr, 1, &i32::from(b)) as i32,
        }
    }
}

fn last_message(f: &Fmu) -> String {
    let m = f.log.lock().unwrap();
    m.iter()
        .rev()
        .find(|(s, _)| *s != OK)
        .map(|(_, t)| t.clone())
        .unwrap_or_default()
}

/// Instantiates, sets `params` before initialization and `inputs` after it, runs [`RUN_S`].
fn run(params: &[(&str, Value)], inputs: &[(&str, f64)], run_s: f64) -> Outcome {
    let mut f = Fmu::instantiate("edge", None).expect("instantiate");
    assert_eq!(f.setup(0.0), OK);
    for (name, v) in params {
        let s = set(&f, name, *v);
        if s != OK {
            // Refused at the set (not finite): that is the initialization refusing it.
            assert!(!CAPTURES_LOG || !last_message(&f).is_empty());
            return Outcome::InitError(last_message(&f));
        }
    }
    assert_eq!(unsafe { fmi2::fmi2EnterInitializationMode(f.c) as i32 }, OK);
    if unsafe { fmi2::fmi2ExitInitializationMode(f.c) as i32 } != OK {
        let why = last_message(&f);
        assert!(
            !CAPTURES_LOG || !why.is_empty(),
            "initialization error without a reason"
        );
        return Outcome::InitError(why);
    }
    for (name, x) in inputs {
        assert_eq!(set(&f, name, Value::Real(*x)), OK);
    }
    let all = fmu::real_vrs("");
    let steps = (run_s / H).round() as usize;
    for _ in 0..=steps {
        let (s, v) = f.get_real(&all);
        assert_eq!(s, OK);
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            panic!(
                "{params:?} {inputs:?}: Real vr {} is {} at t = {}",
                all[i], v[i], f.t
            );
        }
        if f.t >= run_s - 1e-9 {
            break;
        }
        let t_c = f.t;
        match f.step(H) {
            OK => {}
            DISCARD => {
                let (mut last, mut term) = (f64::NAN, 0);
                unsafe {
                    fmi2::fmi2GetRealStatus(f.c, 2, &mut last);
                    fmi2::fmi2GetBooleanStatus(f.c, 3, &mut term);
                }
                assert!(
                    (t_c..=t_c + H).contains(&last),
                    "last successful time {last}"
                );
                assert_eq!(term, 1);
                let why = last_message(&f);
                assert!(!CAPTURES_LOG || !why.is_empty(), "discard without a reason");
                let (s, v) = f.get_real(&all);
                assert_eq!(s, OK);
                assert!(
                    v.iter().all(|x| x.is_finite()),
                    "non-finite after a discard"
                );
                return Outcome::Discard { t: last, why };
            }
            s => panic!("{params:?} {inputs:?}: doStep gave {s}: {}", f.log_text()),
        }
    }
    Outcome::Finite
}

fn describe(o: &Outcome) -> String {
    let short = |s: &str| {
        let s = s.replace('|', "/");
        match s.char_indices().nth(110) {
            Some((i, _)) => format!("{}...", &s[..i]),
            None => s,
        }
    };
    match o {
        Outcome::Finite => format!("finite for {RUN_S} s"),
        Outcome::Discard { t, why } => format!("discard at t = {t:.2} s: {}", short(why)),
        Outcome::InitError(why) => format!("init error: {}", short(why)),
    }
}

/// Parameters at and beyond the limits of their descriptions and of the model's checks.
fn parameter_cases() -> Vec<(&'static str, Vec<Value>)> {
    use Value::*;
    let reals = |v: &[f64]| v.iter().map(|&x| Real(x)).collect::<Vec<_>>();
    vec![
        ("trim_mach", reals(&[-1.0, 0.0, 1.0, 4.0, 12.0, 20.0])),
        (
            "trim_altitude",
            reals(&[-100.0, 0.0, 15000.0, 40000.0, 80000.0]),
        ),
        ("trim_flight_path_angle", reals(&[-0.1, 0.1, -1.6, 1.6])),
        ("initial_fuel_fraction", reals(&[-0.01, 0.0, 1.0, 1.01])),
        (
            "reference_diffuser_area_ratio",
            reals(&[-1.0, 0.0, 0.5, 3.0]),
        ),
        ("integrator_step", reals(&[-0.01, 0.0, 1e-3, 0.02, 10.0])),
        ("integrator_tolerance", reals(&[-1.0, 0.0, 1e-12, 0.5, 1.0])),
        ("integrator_max_step", reals(&[-1.0, 0.0, 1e-3, 1e6])),
        ("thermal_update_interval", reals(&[-1.0, 0.0, 0.01, 1e6])),
        ("structure_update_interval", reals(&[-1.0, 0.0, 0.01, 1e6])),
        ("accelerometer_station", reals(&[-10.0, 0.0, 30.48, 100.0])),
        ("sas_k_q", reals(&[-10.0, 0.0, 100.0])),
        ("sas_k_alpha", reals(&[-10.0, 0.0, 100.0])),
        ("turbulence_intensity", reals(&[-1.0, 0.0, 5.0, 1e6])),
        (
            "turbulence_seed",
            vec![Integer(i32::MIN), Integer(-1), Integer(i32::MAX)],
        ),
        ("discrete_gust_amplitude", reals(&[-1e3, 3.0, 1e3])),
        ("discrete_gust_start_time", reals(&[-1e300, 0.0, 1e300])),
        ("integrator_method", (0..=8).map(Integer).collect()),
        ("piston_theory_order", (-1..=4).map(Integer).collect()),
        ("dynamic_propulsion", vec![Boolean(true)]),
        ("hold_flight_condition", vec![Boolean(true)]),
        ("sas_enabled", vec![Boolean(false)]),
    ]
}

/// Extreme inputs, open loop (sas off) so the surfaces and the fuel valve see them unaltered:
/// elevator +-30 deg and equivalence ratio 0 to 1.5 on the trim values (saturated at the
/// configuration's limits), gusts of +-100 m/s.
fn input_cases() -> Vec<(&'static str, f64)> {
    vec![
        ("delta_elevator", 30.0 * DEG),
        ("delta_elevator", -30.0 * DEG),
        ("delta_equivalence_ratio", -2.0),
        ("delta_equivalence_ratio", 1.5),
        ("gust_vertical_velocity", 100.0),
        ("gust_vertical_velocity", -100.0),
        ("delta_diffuser_area_ratio", 5.0),
        ("delta_diffuser_area_ratio", -5.0),
    ]
}

/// SplitMix64 for the random envelope points (fixed seed: the same 200 points each run).
fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
#[ignore = "slow: about a minute in release; run by scripts/test.sh (cargo test --release -- --ignored)"]
fn ref_fmi2_runs_at_the_edges_end_finite_discarded_or_refused() {
    println!("| run | outcome |\n|---|---|");
    for (name, values) in parameter_cases() {
        for v in values {
            let o = run(&[(name, v)], &[], RUN_S);
            let shown = match v {
                Value::Real(x) => format!("{x}"),
                Value::Integer(i) => format!("{i}"),
                Value::Boolean(b) => format!("{b}"),
            };
            println!("| {name} = {shown} | {} |", describe(&o));
        }
    }
    let open_loop = [("sas_enabled", Value::Boolean(false))];
    for (name, x) in input_cases() {
        let o = run(&open_loop, &[(name, x)], RUN_S);
        println!("| {name} = {x:.4} (sas off) | {} |", describe(&o));
    }
}

#[test]
#[ignore = "slow: 200 trims; run by scripts/test.sh (cargo test --release -- --ignored)"]
fn ref_fmi2_trims_at_random_points_of_the_envelope() {
    // The envelope the manual states for the trim (Mach 6-10, 70 000-100 000 ft), flight-path
    // angle +-3 deg.
    let mut seed = 15;
    let (mut trimmed, mut refused, mut discarded) = (0, 0, 0);
    let mut reasons = std::collections::BTreeMap::<String, usize>::new();
    for _ in 0..200 {
        let mach = 6.0 + 4.0 * splitmix(&mut seed);
        let alt = (70_000.0 + 30_000.0 * splitmix(&mut seed)) * 0.3048;
        let gamma = (-3.0 + 6.0 * splitmix(&mut seed)) * DEG;
        let params = [
            ("trim_mach", Value::Real(mach)),
            ("trim_altitude", Value::Real(alt)),
            ("trim_flight_path_angle", Value::Real(gamma)),
        ];
        match run(&params, &[], 0.1) {
            Outcome::Finite => trimmed += 1,
            Outcome::Discard { .. } => discarded += 1,
            Outcome::InitError(why) => {
                refused += 1;
                let head: String = why.chars().take(60).collect();
                *reasons.entry(head).or_default() += 1;
            }
        }
    }
    println!("200 trims: {trimmed} trimmed and stepped, {discarded} discarded, {refused} refused");
    for (why, n) in reasons {
        println!("  {n} x {why}");
    }
    assert_eq!(trimmed + refused + discarded, 200);
}
