//! Call-sequence fuzzer of the FMI 3.0 entry points, in-process through the C ABI: a seeded
//! generator drives random sequences of the FMI 3.0 Co-Simulation functions over a pool of
//! instances: calls in wrong orders; NaN, infinite and negative times and steps; value-reference
//! arrays with unknown references, arrays, `time`, wrong value counts and NULL; the functions of
//! the capabilities this FMU does not have; FMU states saved, serialized, mutated (bit flips,
//! truncation, appended bytes, splices, nasty words, with and without a repaired checksum: the
//! FMI 2.0 fuzzer's mutations, `support::state_mutation`) and restored.
//!
//! Invariants checked after every call (`ref_fmi3_*`: FMI 3.0, section 4.2, the Co-Simulation
//! state machine without Event Mode):
//! - no crash, and no panic reaching the boundary (fmi3Fatal is never returned);
//! - every non-OK status comes with a logged message, and no message names an FMI 2.0 function;
//! - a call is refused as an illegal call sequence exactly when the state machine forbids it in
//!   the instance's state (a refused call changes no state; a restored mutated state puts the
//!   instance in the mode it holds);
//! - every Float64 read with fmi3OK is finite (`time` included);
//! - a serialized state the FMU wrote deserializes and restores; a mutated one is refused or
//!   restores a state whose reads are finite. As in the FMI 2.0 fuzzer (tests/fuzz/states.rs), a
//!   restored mutated state in Step Mode is stepped once, when one step is cheap: it steps with
//!   finite reads, or stops or refuses with a message; it then takes no further step until a
//!   reset or a valid state (a mutated state may be legal and slow to fly).
//!
//! `cargo test --test fuzz_fmi3` runs [`DEFAULT_CALLS`] calls for each of [`DEFAULT_SEEDS`];
//! `HV_FUZZ_CALLS`, `HV_FUZZ_SEEDS` change them (scripts/test_memcheck.sh replays a few under
//! valgrind).

mod support;

use support::rng::Rng;
use support::state_mutation::{mutate, saved_mode};

use fmi3_export::vars::Kind;
use std::ffi::CString;
use support::fmu3::{vr3, vrs_of, Fmu3};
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
    /// The error state a restored mutated state may hold: getters, terminate, reset, states.
    Failed,
}

use St::*;

/// The states in which each kind of call is legal (FMI 3.0 section 4.2).
fn legal(call: &str, s: St) -> bool {
    match call {
        "enter_init" => s == Instantiated,
        "exit_init" => s == Init,
        "do_step" => s == Step,
        "terminate" => matches!(s, Step | Stopped | Failed),
        // FMI 3.0 section 2.3.2: start values may be read in Instantiated
        "get" => matches!(
            s,
            Instantiated | Init | Step | Stopped | Terminated | Failed
        ),
        "directional" => matches!(s, Init | Step | Stopped | Terminated | Failed),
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

/// The state of the machine a serialized state holds (FMI 3.0's names for the FMI 2.0 modes the
/// export layer keeps).
fn saved_state(bytes: &[u8]) -> Option<St> {
    use fmi2_export::machine::Mode as M;
    Some(match saved_mode(bytes)? {
        M::Instantiated => Instantiated,
        M::InitializationMode => Init,
        M::StepComplete => Step,
        M::StepFailed => Stopped,
        M::Terminated => Terminated,
        M::Error => Failed,
        M::StepInProgress | M::StepCanceled | M::Fatal => return None,
    })
}

/// Serialized states the instance wrote: the bytes, the state of the machine and the time.
type Blobs = Vec<(Vec<u8>, St, f64)>;

/// What a run did with serialized states: mutated ones deserialized, refused (by the envelope
/// or the contents) and restored.
#[derive(Debug, Default)]
struct Tally {
    mutated: u64,
    mutated_refused: u64,
    mutated_restored: u64,
    /// Restored mutated states in Step Mode that took a step.
    mutated_stepped: u64,
    valid_restored: u64,
}

fn fuzz(seed: u64, calls: u64) -> Tally {
    let mut r = Rng(seed);
    let mut f = Fmu3::instantiate("fuzz").expect("instantiated");
    let mut st = Instantiated;
    let mut states: Vec<(*mut std::ffi::c_void, St, f64)> = Vec::new();
    let mut blobs: Blobs = Vec::new();
    let mut tally = Tally::default();
    // Holds a restored mutated state: not stepped until reset or a valid state restored.
    let mut tainted = false;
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
        let call = if call == "do_step" && tainted {
            "get"
        } else {
            call
        };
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
                    tainted = false;
                }
                s
            }
            "get" => {
                let (vrs, n) = some_vrs(&mut r);
                let (s, y) = f.get(&vrs, n);
                if s == OK {
                    assert!(
                        y.iter().all(|v| v.is_finite()),
                        "seed {seed} call {i}: {vrs:?} read {y:?} in {st:?}"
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
                // SAFETY: a live instance; the states are this instance's.
                let (s, restored) =
                    unsafe { fuzz_state(&mut r, &f, &mut states, &mut blobs, st, &mut tally) };
                if let Some((to, t, valid)) = restored {
                    st = to;
                    f.t = t;
                    tainted = !valid;
                }
                s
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
        if let Some((_, m)) = log[logged_before..]
            .iter()
            .find(|(_, m)| m.contains("fmi2"))
        {
            panic!("seed {seed} call {i} ({call}): an FMI 3.0 message names FMI 2.0: {m}");
        }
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
    tally
}

/// One FMU-state call: save a state, serialize one into the pool of blobs, or deserialize and
/// restore a blob of the pool as written or mutated. Returns the status and, when a state was
/// restored, the machine's state, the time, and whether the state was one the FMU wrote.
///
/// # Safety
/// `f` is live; `states` hold states of it.
unsafe fn fuzz_state(
    r: &mut Rng,
    f: &Fmu3,
    states: &mut Vec<(*mut std::ffi::c_void, St, f64)>,
    blobs: &mut Blobs,
    st: St,
    tally: &mut Tally,
) -> (i32, Option<(St, f64, bool)>) {
    match r.below(3) {
        0 => {
            // A new state while the pool has room, then into one of the pool's (FMI 3.0 section
            // 2.2.6.6 lets the FMU overwrite the state it is given), so that states of every
            // mode keep entering the pool.
            let k = (states.len() == 4).then(|| r.below(4));
            let mut p = k.map_or(std::ptr::null_mut(), |k| states[k].0);
            // SAFETY: a live instance; out pointer valid, NULL or a state of this instance.
            let s = unsafe { fmi3::fmi3GetFMUState(f.c, &mut p) } as i32;
            if s == OK {
                match k {
                    Some(k) => {
                        assert_eq!(
                            p, states[k].0,
                            "fmi3GetFMUState reuses the state it is given"
                        );
                        states[k] = (p, st, f.t);
                    }
                    None => states.push((p, st, f.t)),
                }
            }
            (s, None)
        }
        1 if !states.is_empty() => {
            let (p, saved, t) = states[r.below(states.len())];
            let mut size = 0;
            // SAFETY: a live instance and a state of it.
            let s = unsafe { fmi3::fmi3SerializedFMUStateSize(f.c, p, &mut size) } as i32;
            assert_eq!(s, OK, "the size of a state of this FMU");
            let mut bytes = vec![0u8; size];
            // SAFETY: `bytes` has `size` bytes.
            let s = unsafe { fmi3::fmi3SerializeFMUState(f.c, p, bytes.as_mut_ptr(), size) } as i32;
            assert_eq!(s, OK, "a state of this FMU serializes");
            if blobs.len() < 8 {
                blobs.push((bytes, saved, t));
            } else {
                blobs[r.below(8)] = (bytes, saved, t);
            }
            (s, None)
        }
        _ if !blobs.is_empty() => {
            let valid = r.below(4) == 0;
            let (bytes, saved, t) = if valid {
                blobs[r.below(blobs.len())].clone()
            } else {
                let pool: Vec<&[u8]> = blobs.iter().map(|b| b.0.as_slice()).collect();
                (mutate(r, &pool), Failed, f64::NAN)
            };
            tally.mutated += u64::from(!valid);
            let mut q = std::ptr::null_mut();
            // SAFETY: `bytes` has its length; out pointer valid.
            let s =
                unsafe { fmi3::fmi3DeserializeFMUState(f.c, bytes.as_ptr(), bytes.len(), &mut q) }
                    as i32;
            if s != OK {
                assert!(!valid, "a state of this FMU refused: {}", f.log_text());
                tally.mutated_refused += 1;
                return (s, None);
            }
            // SAFETY: a state of this FMU.
            let s = unsafe { fmi3::fmi3SetFMUState(f.c, q) } as i32;
            // SAFETY: freed once.
            unsafe { fmi3::fmi3FreeFMUState(f.c, &mut q) };
            if s != OK {
                assert!(!valid, "a state of this FMU not restored: {}", f.log_text());
                tally.mutated_refused += 1;
                return (s, None);
            }
            if valid {
                tally.valid_restored += 1;
                return (s, Some((saved, t, true)));
            }
            tally.mutated_restored += 1;
            let to = saved_state(&bytes).expect("a restored state holds a known mode");
            // The time the restored state holds, where it can be read.
            let t = match legal("get", to).then(|| f.get(&[vr3("time")], 1)) {
                Some((OK, time)) => time[0],
                _ => 0.0,
            };
            // SAFETY: a live instance.
            if to == Step && unsafe { cheap_to_step(f) } {
                tally.mutated_stepped += 1;
                // SAFETY: a live instance in Step Mode at `t`.
                let (to, t) = unsafe { step_mutated(f, t) };
                return (s, Some((to, t, false)));
            }
            (s, Some((to, t, false)))
        }
        _ => (OK, None),
    }
}

/// Whether one step of 0.01 s of the restored state costs at most about ten sub-steps (the FMI
/// 2.0 fuzzer's rule, tests/fuzz/states.rs): a mutated state may hold an integrator step or an
/// update interval of 1e-300 s, which the FMU honours, or the error-controlled integrator at a
/// tolerance no step meets.
///
/// # Safety
/// `f` is live.
unsafe fn cheap_to_step(f: &Fmu3) -> bool {
    let vrs = [
        "integrator_step",
        "thermal_update_interval",
        "structure_update_interval",
    ]
    .map(vr3);
    let (s, v) = f.get(&vrs, 3);
    let mut method = 0;
    // SAFETY: one value reference, one value.
    let s2 = unsafe { fmi3::fmi3GetInt32(f.c, &vr3("integrator_method"), 1, &mut method, 1) };
    s == OK && s2 as i32 == OK && v.iter().all(|&x| x >= 1e-3) && method != 5
}

/// One step of 0.01 s from `t` of a restored mutated state: OK with every Float64 finite, or a
/// stop (terminateSimulation) or a refusal with a message. Returns the machine's state and the
/// time after it.
///
/// # Safety
/// `f` is live, in Step Mode at `t`.
unsafe fn step_mutated(f: &Fmu3, t: f64) -> (St, f64) {
    let before = f.log.lock().unwrap().len();
    let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
    // SAFETY: a live instance; out pointers valid.
    let s = unsafe {
        fmi3::fmi3DoStep(
            f.c, t, 0.01, false, &mut ev, &mut term, &mut early, &mut last,
        )
    } as i32;
    assert_ne!(
        s,
        FATAL,
        "a restored mutated state stepped: {}",
        f.log_text()
    );
    if s != OK {
        let log = f.log.lock().unwrap();
        assert!(
            log[before..].iter().any(|(_, m)| !m.is_empty()),
            "a restored mutated state stepped with {s} silently"
        );
    }
    if s == OK || s == DISCARD {
        let (vrs, n) = vrs_of(&[Kind::Float64, Kind::Time]);
        let (g, y) = f.get(&vrs, n);
        assert_eq!(g, OK, "every Float64 after a step: {}", f.log_text());
        assert!(
            y.iter().all(|v| v.is_finite()),
            "a restored mutated state stepped to non-finite Float64s"
        );
    }
    match s {
        OK => (Step, t + 0.01),
        DISCARD => {
            assert!(term && last >= t && last <= t + 0.01, "stopped at {last}");
            (Stopped, last)
        }
        _ => (Step, t),
    }
}

/// FMI 3.0 section 4.2: random call sequences keep the invariants of the module (no fatal status,
/// a message with every non-OK status and no FMI 2.0 name in it, illegal calls refused exactly as
/// the state machine says, finite Float64 reads, the FMU's own states restored, mutated ones
/// refused or restored with finite reads).
#[test]
fn ref_fmi3_fuzzed_call_sequences_keep_the_invariants() {
    let (calls, seeds) = support::rng::budget(DEFAULT_CALLS, &DEFAULT_SEEDS);
    let mut all = Tally::default();
    for seed in seeds {
        let t = fuzz(seed, calls);
        eprintln!("seed {seed}: {t:?}");
        all.mutated += t.mutated;
        all.mutated_refused += t.mutated_refused;
        all.mutated_restored += t.mutated_restored;
        all.mutated_stepped += t.mutated_stepped;
        all.valid_restored += t.valid_restored;
    }
    // A short replay (scripts/test_memcheck.sh) may restore no mutated state in Step Mode; the
    // test command's budget always does.
    assert!(
        calls < DEFAULT_CALLS || all.mutated_stepped > 0,
        "no restored mutated state was stepped: {all:?}"
    );
    // The run did what the invariants are about: valid states restored, mutated ones both
    // refused and (checksum repaired, contents plausible) restored.
    assert!(
        all.valid_restored > 0 && all.mutated_refused > 0 && all.mutated_restored > 0,
        "{all:?}"
    );
}
