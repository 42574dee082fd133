//! The default experiment recorded bit for bit (`regress_*`: a golden file generated on purpose).
//!
//! `tests/data/default_experiment.golden` holds every Real variable of the FMU at every tenth
//! communication point of the default experiment (0-20 s, h = 0.01 s, the shipped
//! `resources/vehicle.json`) with the default scenario's 1 deg elevator doublet
//! (`scripts/scenario.py`: +1 deg from t = 2 s, -1 deg from 3 s, zero from 4 s), the default
//! actuator dynamics on; `tests/data/default_experiment_ideal_actuators.golden` is the same run
//! with the ideal actuators (`actuator_dynamics = false`, the papers' model). Refactorings must
//! leave both unchanged to the last bit. A change that alters results on purpose (physics, integrator)
//! re-records it in the same commit with
//!
//! ```sh
//! BLESS=1 cargo test --test golden
//! ```
//!
//! and says so in its commit message.

mod support;

use support::fmu::{self, Fmu, H, OK};

/// Communication steps of the default experiment to its stop time (modelDescription.xml).
const STEPS: usize = 2000;
/// Rows are written at every RECORD_EVERY-th communication point.
const RECORD_EVERY: usize = 10;
/// The doublet of `scripts/scenario.py`, as communication-step indices and amplitude.
const DOUBLET_UP: usize = 200;
const DOUBLET_DOWN: usize = 300;
const DOUBLET_END: usize = 400;
const DOUBLET_RAD: f64 = std::f64::consts::PI / 180.0;

const GOLDEN: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/default_experiment.golden"
);
/// The same experiment with the ideal actuators (`actuator_dynamics = false`): the commanded
/// controls act at once, the model without actuator states bit for bit.
const GOLDEN_IDEAL: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/default_experiment_ideal_actuators.golden"
);

/// The run as text (the default actuator dynamics, or the ideal actuators): a header of variable
/// names, then `time v1 v2 ...` rows, each number in Rust's shortest round-trip form (so equal
/// text means equal bits).
fn run_default_experiment(ideal_actuators: bool) -> String {
    let names: Vec<String> = fmu::variables()
        .into_iter()
        .filter(|v| v.ty == "Real")
        .map(|v| v.name)
        .collect();
    let vrs: Vec<u32> = names.iter().map(|n| fmu::vr(n)).collect();
    let elevator = fmu::vr("delta_elevator");
    let uri = fmu::resource_uri();
    let mut f = Fmu::instantiate("golden", Some(&uri)).expect("instantiate");
    if ideal_actuators {
        assert_eq!(f.set_boolean(&[fmu::vr("actuator_dynamics")], &[false]), OK);
    }
    f.initialize(0.0);
    let mut out = String::from("time ");
    out.push_str(&names.join(" "));
    out.push('\n');
    let mut values = vec![0.0; vrs.len()];
    for k in 0..=STEPS {
        if k % RECORD_EVERY == 0 {
            assert_eq!(f.get_real_into(&vrs, &mut values), OK);
            out.push_str(&format!("{:?}", k as f64 * H));
            for v in &values {
                out.push_str(&format!(" {v:?}"));
            }
            out.push('\n');
        }
        if k == STEPS {
            break;
        }
        let de = match k {
            _ if (DOUBLET_UP..DOUBLET_DOWN).contains(&k) => DOUBLET_RAD,
            _ if (DOUBLET_DOWN..DOUBLET_END).contains(&k) => -DOUBLET_RAD,
            _ => 0.0,
        };
        assert_eq!(f.set_real(&[elevator], &[de]), OK);
        // The communication point is t0 + k h, never accumulated.
        let t = k as f64 * H;
        f.t = t;
        assert_eq!(f.step(H), OK, "{}", f.log_text());
    }
    out
}

#[test]
fn regress_default_experiment_bit_identical() {
    let now = run_default_experiment(false);
    if std::env::var_os("BLESS").is_some() {
        std::fs::create_dir_all(std::path::Path::new(GOLDEN).parent().unwrap()).unwrap();
        std::fs::write(GOLDEN, &now).unwrap();
        return;
    }
    compare(GOLDEN, &now);
}

/// The default experiment with the ideal actuators, recorded (BLESS=1 re-records it with the
/// default golden).
#[test]
fn regress_default_experiment_with_ideal_actuators_bit_identical() {
    let now = run_default_experiment(true);
    if std::env::var_os("BLESS").is_some() {
        std::fs::write(GOLDEN_IDEAL, &now).unwrap();
        return;
    }
    compare(GOLDEN_IDEAL, &now);
}

/// Panics unless `now` equals the golden file `path` row by row, naming the first differences.
fn compare(path: &str, now: &str) {
    let then = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{path}: {e} (record it with BLESS=1)"));
    let (a, b): (Vec<&str>, Vec<&str>) = (then.lines().collect(), now.lines().collect());
    assert_eq!(
        a[0], b[0],
        "the set of Real variables changed: re-record on purpose"
    );
    assert_eq!(a.len(), b.len(), "row count");
    let header: Vec<&str> = a[0].split(' ').collect();
    for (row, (x, y)) in a.iter().zip(&b).enumerate().skip(1) {
        if x != y {
            let diff: Vec<String> = x
                .split(' ')
                .zip(y.split(' '))
                .zip(&header)
                .filter(|((p, q), _)| p != q)
                .take(5)
                .map(|((p, q), n)| format!("{n}: {p} -> {q}"))
                .collect();
            panic!(
                "row {row} differs from the golden run (first: {}); if on purpose, re-record with BLESS=1",
                diff.join(", ")
            );
        }
    }
}
