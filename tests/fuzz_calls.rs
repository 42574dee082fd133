//! Call-sequence fuzzer through the C ABI, in-process, on stable Rust: a seeded generator drives
//! random sequences of all 34 fmi2 functions over a pool of instances: calls in wrong orders;
//! NULL, NaN, infinite, huge and negative arguments; value-reference arrays with unknown and
//! duplicate references; states saved by the instances, serialized, mutated (bit flips, truncation,
//! splices, with and without a repaired checksum) and restored.
//!
//! Invariants checked after every call (`ref_fmi2_*`: FMI 2.0.4 sections 2.1.3 and 4.2.4):
//! - no crash, and no panic reaching the boundary (fmi2Fatal is never returned);
//! - every non-OK status of a live instance comes with a logged message;
//! - a call is refused as an illegal call sequence exactly when the state machine of section 4.2.4
//!   forbids it in the instance's state (this FMU rejects a bad call without changing state, so
//!   after an error the state is the one before it);
//! - every Real read with fmi2OK is finite;
//! - a mutated state is either rejected or restores a state that steps with finite outputs (or
//!   discards the step with a message and an fmi2LastSuccessfulTime inside the step).
//!
//! `cargo test --test fuzz_calls` runs [`DEFAULT_CALLS`] calls per seed for [`DEFAULT_SEEDS`];
//! `HV_FUZZ_CALLS=20000000 HV_FUZZ_SEEDS=1,2,3 cargo test --release --test fuzz_calls -- --nocapture`
//! runs more (the manual's longer command, docs/manual/robustness.md). scripts/test_memcheck.sh replays a few seeds under
//! valgrind.
//!
//! Here: the generator, the model of the FMI 2.0 call table, the layout helpers of serialized
//! states, the test and the regression tests of the fuzzer's findings; the fuzzer itself is in
//! `fuzz/`: `fuzzer.rs` (pool, run loop, invariants), `dispatch.rs` (the calls), `states.rs`
//! (FMU states and their mutations).

mod support;

use support::rng::Rng;
use support::state_mutation::{repair_checksum, saved_mode, NASTY};

use std::ffi::{c_char, CStr, CString};
use support::fmu::{self, Fmu, CAPTURES_LOG, DISCARD, ERROR, OK};
use HypersonicVehicle::fmi2;

/// Calls per seed of the default run, and its seeds: 1.2e6 calls in all.
const DEFAULT_CALLS: u64 = 300_000;
const DEFAULT_SEEDS: [u64; 4] = [1, 2, 3, 4];
const FATAL: i32 = 4;
/// Instances in the pool, and FMU states the fuzzer keeps at a time.
const SLOTS: usize = 3;
const MAX_STATES: usize = 6;

/// The states of FMI 2.0.4 section 4.2.4 this FMU can be in (a restored mutated state may put
/// it in the error state).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}
use Mode::*;

/// The functions that take a component, with the states in which section 4.2.4 allows them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedSize,
    Serialize,
    DeSerialize,
    DirectionalDerivative,
    SetInputDerivatives,
    GetOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}
use Call::*;

const ALL: [Mode; 6] = [
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const GETTABLE: [Mode; 5] = [Init, StepComplete, StepFailed, Terminated, Error];

/// FMI 2.0.4 section 4.2.4, the table of allowed calls (Co-Simulation).
fn allowed(call: Call) -> &'static [Mode] {
    match call {
        SetDebugLogging | FreeInstance | Reset => &ALL,
        GetFMUstate | SetFMUstate | FreeFMUstate | SerializedSize | Serialize | DeSerialize => &ALL,
        SetupExperiment | EnterInit => &[Instantiated],
        ExitInit => &[Init],
        Terminate => &[StepComplete, StepFailed, Error],
        GetReal | GetInteger | GetBoolean | GetString | DirectionalDerivative => &GETTABLE,
        SetReal | SetInteger | SetBoolean | SetString | SetInputDerivatives => {
            &[Instantiated, Init, StepComplete]
        }
        GetOutputDerivatives => &[StepComplete, StepFailed, Terminated, Error],
        DoStep => &[StepComplete],
        CancelStep => &[], // stepInProgress only, which a synchronous FMU never enters
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
            &[StepComplete, StepFailed, Terminated]
        }
    }
}

/// Relative frequency of each call (most are cheap; doStep and initialization cost ms).
const WEIGHTS: [(Call, u32); 31] = [
    (SetDebugLogging, 30),
    (FreeInstance, 1),
    (SetupExperiment, 20),
    (EnterInit, 20),
    (ExitInit, 3),
    (Terminate, 4),
    (Reset, 4),
    (GetReal, 200),
    (GetInteger, 40),
    (GetBoolean, 40),
    (GetString, 30),
    (SetReal, 150),
    (SetInteger, 30),
    (SetBoolean, 30),
    (SetString, 20),
    (GetFMUstate, 30),
    (SetFMUstate, 8),
    (FreeFMUstate, 25),
    (SerializedSize, 20),
    (Serialize, 20),
    (DeSerialize, 20),
    (DirectionalDerivative, 10),
    (SetInputDerivatives, 10),
    (GetOutputDerivatives, 10),
    (DoStep, 8),
    (CancelStep, 10),
    (GetStatus, 20),
    (GetRealStatus, 20),
    (GetIntegerStatus, 20),
    (GetBooleanStatus, 20),
    (GetStringStatus, 20),
];

#[path = "fuzz/fuzzer.rs"]
mod fuzzer;
use fuzzer::Fuzzer;

fn count(ty: &str) -> u32 {
    fmu::variables()
        .iter()
        .filter(|v| v.ty == ty)
        .map(|v| v.vr + 1)
        .max()
        .unwrap_or(0)
}

/// The mode a serialized state was saved in.
fn blob_mode(bytes: &[u8]) -> Option<Mode> {
    use fmi2_export::machine::Mode as M;
    Some(match saved_mode(bytes)? {
        M::Instantiated => Instantiated,
        M::InitializationMode => Init,
        M::StepComplete => StepComplete,
        M::StepFailed => StepFailed,
        M::Terminated => Terminated,
        M::Error => Error,
        M::StepInProgress | M::StepCanceled | M::Fatal => return None,
    })
}

#[test]
fn ref_fmi2_fuzzed_call_sequences_keep_the_invariants() {
    let (calls, seeds) = support::rng::budget(DEFAULT_CALLS, &DEFAULT_SEEDS);
    // One thread per seed: the runs are independent, so the 2 cores share them.
    let handles: Vec<_> = seeds
        .into_iter()
        .map(|seed| {
            std::thread::spawn(move || {
                let mut fz = Fuzzer::new(seed);
                fz.run(calls);
                fz.finish()
            })
        })
        .collect();
    let mut failures = Vec::new();
    let mut mutated_stepped = 0;
    for h in handles {
        let t = h.join().expect("fuzzer thread");
        println!("{t:?}");
        mutated_stepped += t.mutated_stepped;
        failures.extend(t.failures);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // A short replay (scripts/test_memcheck.sh runs 10 000 calls) may restore no mutated
    // state in Step Mode; the test command's budget always does.
    assert!(
        calls < 20_000 || mutated_stepped > 0,
        "no restored mutated state was stepped"
    );
}

/// Offset of the simulation's fields in a serialized state, from the layout of
/// `Instance::save_state`: header, 6 words, the Reals, Integers, Booleans and Strings.
fn sim_data_offset(b: &[u8]) -> usize {
    let word = |at: usize| u64::from_le_bytes(b[at..at + 8].try_into().unwrap()) as usize;
    let glen = u32::from_le_bytes(b[12..16].try_into().unwrap()) as usize;
    let mut at = 16 + glen + 8 + 6 * 8;
    at += 8 + 8 * word(at); // reals
    at += 8 + 8 * word(at); // integers (one word each)
    at += 8 + word(at); // booleans
    let ns = word(at);
    at += 8;
    for _ in 0..ns {
        at += 8 + word(at);
    }
    assert_eq!(word(at), 1, "a simulation follows");
    at + 8 // past the flag
}

fn initialized(name: &str) -> Fmu {
    let mut f = Fmu::instantiate(name, None).expect("instantiate");
    f.initialize(0.0);
    f
}

/// Found by the fuzzer (seeds 1-4, first runs): a state saved in initialization mode after a
/// parameter was set to a value that cannot be built (here piston_theory_order = 4) was refused
/// on restore, because the restore rebuilt the simulation for it.
#[test]
fn regress_fuzz_state_saved_with_unbuildable_parameters_restores() {
    let mut f = Fmu::instantiate("unbuildable", None).expect("instantiate");
    assert_eq!(f.setup(0.0), OK);
    assert_eq!(unsafe { fmi2::fmi2EnterInitializationMode(f.c) as i32 }, OK);
    assert_eq!(f.get_real(&[fmu::vr("altitude")]).0, OK); // builds the simulation
    let vr = fmu::vr("piston_theory_order");
    assert_eq!(unsafe { fmi2::fmi2SetInteger(f.c, &vr, 1, &4) as i32 }, OK);
    let (s, st) = f.get_state();
    assert_eq!(s, OK);
    assert_eq!(f.set_state(st), OK, "{}", f.log_text());
    assert_eq!(
        unsafe { fmi2::fmi2ExitInitializationMode(f.c) as i32 },
        ERROR
    );
    if CAPTURES_LOG {
        assert!(
            f.log_text().contains("piston_theory_order"),
            "{}",
            f.log_text()
        );
    }
    assert_eq!(f.free_state(st), OK);
}

/// Found by the fuzzer (seed 3): a state whose checksum was repaired after a word of it was
/// changed restored and then read net_heat_flux_10 = -inf. Every word of the simulation data, set
/// to NaN, infinity or 1e300 in turn, must now be refused or give finite Reals after the restore
/// and after one step (or a discarded step).
#[test]
fn regress_fuzz_mutated_state_words_are_refused_or_stay_finite() {
    let mut f = initialized("words");
    assert_eq!(f.step(0.01), OK);
    let (s, st) = f.get_state();
    assert_eq!(s, OK);
    let (s, blob) = f.serialize(st);
    assert_eq!(s, OK);
    assert_eq!(f.free_state(st), OK);
    let start = sim_data_offset(&blob);
    // Every 8-byte word of the simulation's fields (values and lengths), up to the checksum.
    let n = (blob.len() - 8 - start) / 8;
    let all: Vec<u32> = (0..count("Real")).collect();
    let (mut refused, mut restored) = (0, 0);
    for i in 0..n {
        for v in [f64::NAN, f64::INFINITY, 1e300] {
            let mut b = blob.clone();
            b[start + 8 * i..start + 8 * i + 8].copy_from_slice(&v.to_bits().to_le_bytes());
            repair_checksum(&mut b);
            let (s, st) = f.deserialize(&b);
            assert_eq!(s, OK);
            let s = f.set_state(st);
            assert_eq!(f.free_state(st), OK);
            if s != OK {
                refused += 1;
                continue;
            }
            restored += 1;
            let (g, out) = f.get_real(&all);
            assert_eq!(g, OK);
            assert!(out.iter().all(|x| x.is_finite()), "word {i} = {v}");
            let mut t = 0.0;
            unsafe { fmi2::fmi2GetRealStatus(f.c, 2, &mut t) };
            f.t = t;
            let s = f.step(0.01);
            assert!(s == OK || s == DISCARD, "word {i} = {v}: {s}");
            let (g, out) = f.get_real(&all);
            assert_eq!(g, OK);
            assert!(
                out.iter().all(|x| x.is_finite()),
                "word {i} = {v} after a step"
            );
        }
        // Back to the valid state for the next word.
        let (s, st) = f.deserialize(&blob);
        assert_eq!(s, OK);
        assert_eq!(f.set_state(st), OK);
        assert_eq!(f.free_state(st), OK);
    }
    println!("{n} words x 3 values: {refused} refused, {restored} restored and finite");
    assert!(refused > 0);
}

/// FMI 2.0.4 section 2.1.5: fmi2FreeInstance frees all the memory of the instance. 1000
/// instantiate/free cycles with resources (every 100th initialized, stepped and its state saved
/// and freed); scripts/test_memcheck.sh runs this under valgrind and requires nothing definitely
/// lost.
#[test]
fn ref_fmi2_instantiate_free_cycles() {
    let uri = fmu::resource_uri();
    for i in 0..1000 {
        let mut f = Fmu::instantiate(&format!("cycle{i}"), Some(&uri)).expect("instantiate");
        if i % 100 == 0 {
            f.initialize(0.0);
            assert_eq!(f.step(0.01), OK);
            let (s, st) = f.get_state();
            assert_eq!(s, OK);
            let (s, blob) = f.serialize(st);
            assert_eq!(s, OK);
            let (s, st2) = f.deserialize(&blob);
            assert_eq!(s, OK);
            assert_eq!(f.set_state(st2), OK);
            assert_eq!(f.free_state(st), OK);
            assert_eq!(f.free_state(st2), OK);
        }
    }
}
