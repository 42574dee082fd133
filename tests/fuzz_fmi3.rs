//! Call-sequence fuzzer of the FMI 3.0 entry points, in-process through the C ABI: a seeded
//! generator drives random sequences of the FMI 3.0 Co-Simulation functions over a pool of
//! instances: calls in wrong orders; NaN, infinite and negative times and steps; value-reference
//! arrays with unknown references, arrays, `time`, wrong value counts and NULL; the functions of
//! the capabilities this FMU does not have; FMU states saved, serialized, bit-flipped and
//! restored.
//!
//! Invariants checked after every call (`ref_fmi3_*`: FMI 3.0, section 4.2, the Co-Simulation
//! state machine without Event Mode):
//! - no crash, and no panic reaching the boundary (fmi3Fatal is never returned);
//! - every non-OK status comes with a logged message;
//! - a call is refused as an illegal call sequence exactly when the state machine forbids it in
//!   the instance's state (a refused call changes no state);
//! - every Float64 read with fmi3OK is finite.
//!
//! `cargo test --test fuzz_fmi3` runs [`DEFAULT_CALLS`] calls for each of [`DEFAULT_SEEDS`];
//! `HV_FUZZ_CALLS`, `HV_FUZZ_SEEDS` change them (scripts/test_memcheck.sh replays a few under
//! valgrind).

mod support;

use support::rng::Rng;

use std::ffi::CString;
use support::fmu3::{vr3, Fmu3};
use HypersonicVehicle::fmi3;

const DEFAULT_CALLS: u64 = 20_000;
const DEFAULT_SEEDS: [u64; 2] = [1, 2];
const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;
const FATAL: i32 = 4;

/// The states of the FMI 3.0 Co-Simulation state machine this FMU enters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    Step,
    /// Step Mode after a step that stopped the model (terminateSimulation): no further step.
    Stopped,
    Terminated,
}

use St::*;

/// The states in which each kind of call is legal (FMI 3.0 section 4.2).
fn legal(call: &str, s: St) -> bool {
    match call {
        "enter_init" => s == Instantiated,
        "exit_init" => s == Init,
        "do_step" => s == Step,
        "terminate" => matches!(s, Step | Stopped),
        "get" | "directional" => matches!(s, Init | Step | Stopped | Terminated),
        "set" => matches!(s, Instantiated | Init | Step),
        _ => true, // reset, FMU states, logging, the answers of missing capabilities
    }
}

/// FMI 3.0 value references: real ones, arrays, `time`, an array's hidden element, unknown.
fn some_vrs(r: &mut Rng) -> (Vec<u32>, usize) {
    let pool = [
        vr3("altitude"),
        vr3("mach"),
        vr3("delta_elevator"),
        vr3("surface_temperature"),
        vr3("thermal_station"),
        vr3("time"),
        vr3("surface_temperature") + 3,
        vr3("sas_enabled"),
        9_999_999,
    ];
    let n = r.below(4);
    let vrs: Vec<u32> = (0..n).map(|_| r.pick(&pool)).collect();
    let values: usize = vrs
        .iter()
        .map(|v| {
            fmi3::FMI3_VARS
                .iter()
                .find(|x| x.vr == *v)
                .map_or(1, |x| x.len as usize)
        })
        .sum();
    let off = r.pick(&[0i64, 0, 0, -1, 1]);
    (vrs, (values as i64 + off).max(0) as usize)
}

fn fuzz(seed: u64, calls: u64) {
    let mut r = Rng(seed);
    let mut f = Fmu3::instantiate("fuzz").expect("instantiated");
    let mut st = Instantiated;
    let mut states: Vec<(*mut std::ffi::c_void, St, f64)> = Vec::new();
    for i in 0..calls {
        let logged_before = f.log.lock().unwrap().len();
        let st_prev = st;
        let call = r.pick(&[
            "enter_init",
            "exit_init",
            "do_step",
            "do_step",
            "do_step",
            "terminate",
            "reset",
            "get",
            "get",
            "set",
            "directional",
            "missing",
            "state",
            "logging",
        ]);
        let s: i32 = match call {
            "enter_init" => {
                let start = r.pick(&[0.0, 0.0, 1.0, f64::NAN, -5.0]);
                let stop = r.pick(&[None, Some(30.0), Some(-1.0), Some(f64::INFINITY)]);
                // SAFETY: a live instance.
                let s = unsafe {
                    fmi3::fmi3EnterInitializationMode(
                        f.c,
                        false,
                        0.0,
                        start,
                        stop.is_some(),
                        stop.unwrap_or(0.0),
                    )
                } as i32;
                if s == OK {
                    f.t = start;
                    st = Init;
                }
                s
            }
            "exit_init" => {
                // SAFETY: a live instance.
                let s = unsafe { fmi3::fmi3ExitInitializationMode(f.c) } as i32;
                if s == OK {
                    st = Step;
                }
                s
            }
            "do_step" => {
                let h = r.pick(&[0.01, 0.01, 0.02, 0.005, 0.0, -0.01, f64::NAN, f64::INFINITY]);
                let t = if r.below(8) == 0 { f.t + 1.0 } else { f.t };
                let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
                // SAFETY: a live instance; out pointers valid.
                let s = unsafe {
                    fmi3::fmi3DoStep(f.c, t, h, false, &mut ev, &mut term, &mut early, &mut last)
                } as i32;
                if s == OK {
                    assert!(
                        !ev && !early && !term && last == t + h,
                        "seed {seed} call {i}"
                    );
                    f.t = t + h;
                } else if s == DISCARD {
                    assert!(
                        term && last >= f.t && last <= t + h,
                        "seed {seed} call {i}: {last}"
                    );
                    f.t = last;
                    st = Stopped;
                }
                s
            }
            "terminate" => {
                // SAFETY: a live instance.
                let s = unsafe { fmi3::fmi3Terminate(f.c) } as i32;
                if s == OK {
                    st = Terminated;
                }
                s
            }
            "reset" => {
                // SAFETY: a live instance.
                let s = unsafe { fmi3::fmi3Reset(f.c) } as i32;
                if s == OK {
                    st = Instantiated;
                    f.t = 0.0;
                }
                s
            }
            "get" => {
                let (vrs, n) = some_vrs(&mut r);
                let (s, y) = f.get(&vrs, n);
                if s == OK {
                    assert!(
                        y.iter().all(|v| v.is_finite()),
                        "seed {seed} call {i}: {y:?}"
                    );
                }
                s
            }
            "set" => {
                let (vrs, n) = some_vrs(&mut r);
                let v = r.pick(&[0.0, 0.001, -0.01, f64::NAN, 1e300]);
                f.set(&vrs, &vec![v; n])
            }
            "directional" => {
                let (u, nu) = some_vrs(&mut r);
                let (k, nk) = some_vrs(&mut r);
                let seed_v = vec![1.0; nk];
                let mut out = vec![0.0; nu];
                // SAFETY: a live instance; arrays of the stated lengths.
                let s = unsafe {
                    fmi3::fmi3GetDirectionalDerivative(
                        f.c,
                        u.as_ptr(),
                        u.len(),
                        k.as_ptr(),
                        k.len(),
                        seed_v.as_ptr(),
                        nk,
                        out.as_mut_ptr(),
                        nu,
                    )
                };
                s as i32
            }
            "missing" => {
                let vr = [vr3("altitude")];
                let mut x = [0u64];
                // SAFETY: a live instance; arrays of the stated lengths.
                unsafe {
                    match r.below(4) {
                        0 => fmi3::fmi3EnterStepMode(f.c) as i32,
                        1 => fmi3::fmi3EnterEventMode(f.c) as i32,
                        2 => fmi3::fmi3GetUInt64(f.c, vr.as_ptr(), 1, x.as_mut_ptr(), 1) as i32,
                        _ => fmi3::fmi3EnterConfigurationMode(f.c) as i32,
                    }
                }
            }
            "state" => {
                if states.len() < 4 && r.below(2) == 0 {
                    let mut p = std::ptr::null_mut();
                    // SAFETY: a live instance; out pointer valid.
                    let s = unsafe { fmi3::fmi3GetFMUState(f.c, &mut p) } as i32;
                    if s == OK {
                        states.push((p, st, f.t));
                    }
                    s
                } else if let Some(k) = (!states.is_empty()).then(|| r.below(states.len())) {
                    let (p, saved, t) = states[k];
                    let mut size = 0;
                    // SAFETY: a live instance and a state of it.
                    unsafe { fmi3::fmi3SerializedFMUStateSize(f.c, p, &mut size) };
                    let mut bytes = vec![0u8; size];
                    // SAFETY: `bytes` has `size` bytes.
                    unsafe { fmi3::fmi3SerializeFMUState(f.c, p, bytes.as_mut_ptr(), size) };
                    let flip = r.below(3) == 0 && size > 0;
                    if flip {
                        let at = r.below(size);
                        bytes[at] ^= 1 << r.below(8);
                    }
                    let mut q = std::ptr::null_mut();
                    // SAFETY: as above; out pointer valid.
                    let s =
                        unsafe { fmi3::fmi3DeserializeFMUState(f.c, bytes.as_ptr(), size, &mut q) }
                            as i32;
                    if s == OK {
                        // SAFETY: a state of this FMU.
                        let s2 = unsafe { fmi3::fmi3SetFMUState(f.c, q) } as i32;
                        if s2 == OK {
                            st = saved;
                            f.t = t;
                        }
                        // SAFETY: freed once.
                        unsafe { fmi3::fmi3FreeFMUState(f.c, &mut q) };
                        assert_ne!(s2, FATAL);
                    } else {
                        assert!(flip, "seed {seed} call {i}: an unmutated state refused");
                    }
                    s
                } else {
                    OK
                }
            }
            _ => {
                let cat = CString::new(r.pick(&["logEvents", "logAll", "noSuchCategory"])).unwrap();
                let cats = [cat.as_ptr()];
                // SAFETY: a live instance; one valid string.
                unsafe { fmi3::fmi3SetDebugLogging(f.c, true, 1, cats.as_ptr()) as i32 }
            }
        };
        assert_ne!(s, FATAL, "seed {seed} call {i} ({call}): {}", f.log_text());
        let log = f.log.lock().unwrap();
        if s != OK {
            assert!(
                log.len() > logged_before,
                "seed {seed} call {i} ({call}): status {s} without a message"
            );
        }
        let illegal = log[logged_before..]
            .iter()
            .any(|(_, m)| m.contains("illegal call sequence"));
        let kind = match call {
            "state" | "missing" | "logging" | "reset" => "other",
            k => k,
        };
        assert_eq!(
            illegal,
            !legal(kind, st_prev),
            "seed {seed} call {i} ({call}) in {st_prev:?}: status {s}"
        );
        if illegal {
            assert_eq!(s, ERROR);
        }
    }
    for (mut p, _, _) in states {
        // SAFETY: states of this instance, freed once.
        unsafe { fmi3::fmi3FreeFMUState(f.c, &mut p) };
    }
}

fn env_or<T: std::str::FromStr>(key: &str, default: T) -> T {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// FMI 3.0 section 4.2: random call sequences keep the invariants of the module (no fatal status,
/// a message with every non-OK status, illegal calls refused exactly as the state machine says,
/// finite Float64 reads).
#[test]
fn ref_fmi3_fuzzed_call_sequences_keep_the_invariants() {
    let calls = env_or("HV_FUZZ_CALLS", DEFAULT_CALLS);
    let seeds: Vec<u64> = std::env::var("HV_FUZZ_SEEDS")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| DEFAULT_SEEDS.to_vec());
    for seed in seeds {
        fuzz(seed, calls);
    }
}
