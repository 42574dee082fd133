//! No heap allocation inside `fmi2DoStep` after initialization: a counting global
//! allocator counts the allocations this thread makes across many doSteps through the C API,
//! with the elevator input changing every step (the first-stage cache missed), a 1 deg doublet,
//! TPS updates and structure checks every 0.1 s, and mode re-solutions forced by zero re-solve
//! thresholds in a copied vehicle.json. Expected count: 0 (the target itself). The same for the
//! FMI 3.0 face: fmi3SetFloat64, fmi3DoStep, and fmi3GetFloat64/Int32/Boolean of every variable
//! (arrays whole, `time` among them).
//!
//! To find an allocation: `HV_ALLOC_BACKTRACE=1 cargo test --test no_alloc -- --nocapture`
//! prints the backtrace of the first few allocations counted.

mod support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use support::fmu::{self, Fmu, H, OK};
use support::fmu3::{vr3, vrs_of, Fmu3};
use HypersonicVehicle::fmi3;

thread_local! {
    /// Whether this thread's allocations are counted now.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    /// Allocations counted on this thread.
    static COUNT: Cell<u64> = const { Cell::new(0) };
    /// Inside the backtrace printer (its own allocations are not counted).
    static REPORTING: Cell<bool> = const { Cell::new(false) };
}

/// Whether to print backtraces (read from the environment before counting starts: reading it
/// allocates).
static BACKTRACE: AtomicBool = AtomicBool::new(false);

/// How many backtraces the debug mode prints.
const BACKTRACES: u64 = 200;

struct Counting;

impl Counting {
    fn note(&self) {
        let counting = COUNTING.try_with(Cell::get).unwrap_or(false);
        let reporting = REPORTING.try_with(Cell::get).unwrap_or(true);
        if !counting || reporting {
            return;
        }
        let n = COUNT.with(|c| {
            c.set(c.get() + 1);
            c.get()
        });
        if n <= BACKTRACES && BACKTRACE.load(Ordering::Relaxed) {
            REPORTING.with(|r| r.set(true));
            eprintln!(
                "allocation {n}:\n{}",
                std::backtrace::Backtrace::force_capture()
            );
            REPORTING.with(|r| r.set(false));
        }
    }
}

// SAFETY: forwards every call to the system allocator unchanged; the bookkeeping touches only
// const-initialized thread-locals (which do not allocate).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        self.note();
        System.alloc(layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        self.note();
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        self.note();
        System.realloc(ptr, layout, new_size)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Steps counted: 6 s of flight, through the doublet at 2-4 s.
const STEPS: usize = 600;
/// TPS update and structure check interval of this run (s): 60 of each while counting.
const SLOW_INTERVAL_S: f64 = 0.1;

/// A resources folder whose vehicle.json re-solves the modes at every structure check (zero
/// thresholds, no minimum interval beyond the check interval).
fn resolving_folder() -> CString {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("hv-no-alloc-{}/resources", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let shipped = include_str!("../resources/vehicle.json");
    let changed = shipped
        .replacen("\"min_interval_s\": 1.0", "\"min_interval_s\": 0.0", 1)
        .replacen(
            "\"fuel_change_kg_per_m\": 5.0",
            "\"fuel_change_kg_per_m\": 0.0",
            1,
        )
        .replacen(
            "\"temperature_change_k\": 2.0",
            "\"temperature_change_k\": 0.0",
            1,
        );
    assert_eq!(
        changed.matches("_s\": 0.0,").count(),
        1,
        "min_interval_s replaced"
    );
    std::fs::write(dir.join("vehicle.json"), changed).unwrap();
    CString::new(format!("file://{}", dir.display())).unwrap()
}

/// The allocations made on this thread while `f` runs.
fn allocations_in(f: impl FnOnce()) -> u64 {
    let wanted = std::env::var_os("HV_ALLOC_BACKTRACE").is_some();
    BACKTRACE.store(wanted, Ordering::Relaxed);
    COUNT.with(|c| c.set(0));
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    COUNT.with(Cell::get)
}

#[test]
fn do_step_allocates_nothing_after_initialization() {
    let folder = resolving_folder();
    let mut f = Fmu::instantiate("no_alloc", Some(&folder)).expect("instantiate");
    let slow = [
        fmu::vr("thermal_update_interval"),
        fmu::vr("structure_update_interval"),
    ];
    assert_eq!(f.set_real(&slow, &[SLOW_INTERVAL_S; 2]), OK);
    f.initialize(0.0);
    let elevator = fmu::vr("delta_elevator");
    let omega = fmu::vr("omega_1");
    let outputs = fmu::real_vrs("output");
    let mut values = vec![0.0; outputs.len()];
    let (_, omega_start) = f.get_real(&[omega]);
    // Buffers and first-call caches settle in one step before counting.
    assert_eq!(f.step(H), OK, "{}", f.log_text());
    let mut status = Vec::with_capacity(3 * STEPS);
    let n = allocations_in(|| {
        for k in 1..=STEPS {
            let t = k as f64 * H;
            let doublet = fmu::doublet_elevator_rad(t);
            // A small input that changes every step, as an external controller's does.
            let u = doublet + 1e-4 * (0.3 * k as f64).sin();
            status.push(f.set_real(&[elevator], &[u]));
            status.push(f.step(H));
            status.push(f.get_real_into(&outputs, &mut values));
        }
    });
    assert!(status.iter().all(|s| *s == OK), "{}", f.log_text());
    // The modes were re-solved while counting (the frequency moved with fuel and temperature).
    let (_, omega_end) = f.get_real(&[omega]);
    assert_ne!(omega_start, omega_end, "no mode re-solution happened");
    assert_eq!(n, 0, "allocations in {STEPS} doSteps");
}

/// The error-controlled exponential steps (the default method) change their length at 0.1 s
/// communication steps: levels rise in steady flight and fall at the doublet's input steps
/// (`adaptive_level_falls_at_an_input_step_and_rises_in_a_cruise` in tests/integrators.rs), so
/// the phi functions of several step sizes are computed while counting (into the slots sized at
/// the first step). 20 s with the default slow-model intervals: expected count 0.
#[test]
fn error_controlled_steps_allocate_nothing() {
    const LONG_H: f64 = 0.1;
    let uri = fmu::resource_uri();
    let mut f = Fmu::instantiate("no_alloc_levels", Some(&uri)).expect("instantiate");
    f.initialize(0.0);
    let elevator = fmu::vr("delta_elevator");
    assert_eq!(f.step(LONG_H), OK, "{}", f.log_text());
    let mut status = Vec::with_capacity(400);
    let n = allocations_in(|| {
        for k in 1..200 {
            let t = k as f64 * LONG_H;
            let u = fmu::doublet_elevator_rad(t);
            status.push(f.set_real(&[elevator], &[u]));
            status.push(f.step(LONG_H));
        }
    });
    assert!(status.iter().all(|s| *s == OK), "{}", f.log_text());
    assert_eq!(n, 0, "allocations in 199 doSteps of {LONG_H} s");
}

/// The FMI 3.0 face adds no allocation to the model's (the call's arrays of value references
/// and converted values are on the stack: fmi3_export::scratch): 600 steps with the changing
/// input of `do_step_allocates_nothing_after_initialization`, reading every Float64 (arrays
/// whole, `time` included), Int32 and Boolean variable after each. Expected count: 0.
#[test]
fn fmi3_get_set_and_do_step_allocate_nothing() {
    use fmi3_export::vars::Kind;
    let mut f = Fmu3::instantiate("no_alloc3").expect("instantiate");
    assert_eq!(f.initialize(0.0), OK, "{}", f.log_text());
    let (reals, n_reals) = vrs_of(&[Kind::Float64, Kind::Time]);
    let (ints, n_ints) = vrs_of(&[Kind::Int32]);
    let (bools, n_bools) = vrs_of(&[Kind::Boolean]);
    assert!(n_reals > reals.len(), "arrays are read whole");
    let mut values = vec![0.0; n_reals];
    let mut int_values = vec![0i32; n_ints];
    let mut bool_values = vec![false; n_bools];
    let elevator = [vr3("delta_elevator")];
    assert_eq!(f.step(H).0, OK, "{}", f.log_text());
    let mut status = Vec::with_capacity(5 * STEPS);
    let n = allocations_in(|| {
        for k in 1..=STEPS {
            let t = k as f64 * H;
            let u = fmu::doublet_elevator_rad(t) + 1e-4 * (0.3 * k as f64).sin();
            status.push(f.set(&elevator, &[u]));
            status.push(f.step(H).0);
            status.push(f.get_into(&reals, &mut values));
            // SAFETY: a live instance; arrays of the stated lengths.
            unsafe {
                status.push(fmi3::fmi3GetInt32(
                    f.c,
                    ints.as_ptr(),
                    ints.len(),
                    int_values.as_mut_ptr(),
                    n_ints,
                ) as i32);
                status.push(fmi3::fmi3GetBoolean(
                    f.c,
                    bools.as_ptr(),
                    bools.len(),
                    bool_values.as_mut_ptr(),
                    n_bools,
                ) as i32);
            }
        }
    });
    assert!(status.iter().all(|s| *s == OK), "{}", f.log_text());
    assert!(values.iter().all(|v| v.is_finite()));
    // The place of `time` among the values: the elements of the variables before it.
    let before = reals.iter().take_while(|&&v| v != vr3("time"));
    let at: usize = before
        .map(|&v| fmi3::FMI3_VARS.iter().find(|x| x.vr == v).unwrap().len as usize)
        .sum();
    assert_eq!(values[at], f.t, "time read at its place");
    assert_eq!(n, 0, "allocations in {STEPS} FMI 3.0 steps, sets and gets");
}
