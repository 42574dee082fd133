//! The FMI 3.0 entry points of the vehicle, in-process through the C ABI (and, cross-compiled,
//! under wine: scripts/test_wine.sh). Expected behaviour from the FMI 3.0 standard (Modelica
//! Association, "Functional Mock-up Interface Specification", version 3.0, 2022: section 4.2
//! for the Co-Simulation state machine, 2.2.7 for arrays and getters, 2.2.12 for the
//! derivatives) and, for values, from the FMI 2.0 face of the same model (bit for bit).

mod support;

use std::ffi::CString;
use support::fmu::{self, Fmu, H};
use support::fmu3::{self, vr3, Fmu3};
use support::state_mutation::repair_checksum;
use HypersonicVehicle::fmi3;

const OK: i32 = 0;
const ERROR: i32 = 3;

/// The FMI 3.0 value references of every FMI 2.0 Real output, and the number of values they
/// read (arrays whole), with the FMI 2.0 value references in the same order.
fn outputs3() -> (Vec<u32>, usize, Vec<u32>) {
    let mut vrs3 = Vec::new();
    let mut vrs2 = Vec::new();
    for v in fmi3::FMI3_VARS.iter() {
        let is_output = fmu::variables()
            .iter()
            .any(|w| w.ty == "Real" && w.vr == v.first && w.causality == "output");
        if v.vr < 100_000 && is_output {
            vrs3.push(v.vr);
            vrs2.extend(v.first..v.first + v.len);
        }
    }
    let n = vrs2.len();
    (vrs3, n, vrs2)
}

/// A new FMU state of `f` and its serialized bytes.
fn saved_state(f: &Fmu3) -> (*mut std::ffi::c_void, Vec<u8>) {
    let mut st = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: a live instance; out pointers valid.
    unsafe {
        assert_eq!(fmi3::fmi3GetFMUState(f.c, &mut st) as i32, OK);
        assert_eq!(
            fmi3::fmi3SerializedFMUStateSize(f.c, st, &mut size) as i32,
            OK
        );
    }
    let mut bytes = vec![0u8; size];
    // SAFETY: `bytes` has `size` bytes.
    let s = unsafe { fmi3::fmi3SerializeFMUState(f.c, st, bytes.as_mut_ptr(), size) } as i32;
    assert_eq!(s, OK);
    (st, bytes)
}

/// FMI 3.0 sections 4.1.3 (early return) and 4.2.1 (Step Mode): fmi3DoStep never returns early, reports the time it
/// reached, and the independent variable `time` reads the FMU's time.
#[test]
fn ref_fmi3_steps_report_time_and_never_return_early() {
    let mut f = Fmu3::instantiate("life").expect("instantiated");
    // SAFETY: a live instance.
    assert_eq!(
        unsafe { fmi3::fmi3EnterInitializationMode(f.c, false, 0.0, 1.5, true, 10.0) } as i32,
        OK
    );
    f.t = 1.5;
    assert_eq!(unsafe { fmi3::fmi3ExitInitializationMode(f.c) } as i32, OK);
    for k in 1..=5 {
        let (s, term, early, last) = f.step(H);
        assert_eq!((s, term, early), (OK, false, false), "{}", f.log_text());
        assert_eq!(last, f.t, "lastSuccessfulTime is the end of step {k}");
    }
    let (s, t) = f.get(&[vr3("time")], 1);
    assert_eq!((s, t[0]), (OK, f.t));
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi3::fmi3Terminate(f.c) as i32, OK);
        assert_eq!(fmi3::fmi3Reset(f.c) as i32, OK);
    }
    assert_eq!(f.initialize(0.0), OK, "initializable again after fmi3Reset");
}

/// One declaration, one model: the default experiment's doublet through the FMI 3.0 and the
/// FMI 2.0 faces gives every Real output bit for bit equal at every communication point
/// (arrays element by element).
#[test]
fn repeat_fmi3_steps_equal_fmi2_bit_for_bit() {
    let (vrs3, n, vrs2) = outputs3();
    let mut f3 = Fmu3::instantiate("three").expect("fmi3 instance");
    let mut f2 = Fmu::instantiate("two", Some(&fmu::resource_uri())).expect("fmi2 instance");
    assert_eq!(f3.initialize(0.0), OK, "{}", f3.log_text());
    f2.initialize(0.0);
    let de = fmu::vr("delta_elevator");
    for k in 0..500 {
        let t = k as f64 * H;
        let u = fmu::doublet_elevator_rad(t);
        assert_eq!(f3.set(&[vr3("delta_elevator")], &[u]), OK);
        assert_eq!(f2.set_real(&[de], &[u]), 0);
        let (s3, y3) = f3.get(&vrs3, n);
        let (s2, y2) = f2.get_real(&vrs2);
        assert_eq!((s3, s2), (OK, 0));
        for (i, (a, b)) in y3.iter().zip(&y2).enumerate() {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "t = {t}: output vr {} differs",
                vrs2[i]
            );
        }
        assert_eq!(f3.step(H).0, OK, "{}", f3.log_text());
        assert_eq!(f2.step(H), 0);
    }
}

/// FMI 3.0 section 4.2 without Event Mode, and 2.2.7: what this FMU does not have answers
/// fmi3Error with a message, and changes nothing.
#[test]
fn ref_fmi3_missing_capabilities_and_bad_calls_are_errors() {
    let mut f = Fmu3::instantiate("misuse").expect("instantiated");
    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
    // SAFETY: a live instance; out pointers valid.
    let s = unsafe {
        fmi3::fmi3DoStep(
            f.c, 0.0, H, false, &mut ev, &mut term, &mut early, &mut last,
        )
    };
    assert_eq!(s as i32, ERROR, "a step before initialization");
    assert!(
        f.log_text().contains("illegal call sequence"),
        "{}",
        f.log_text()
    );
    assert_eq!(f.initialize(0.0), OK);
    let vr = [vr3("altitude")];
    let mut x32 = [0f32];
    let mut dummy = [0.0];
    // SAFETY: a live instance; arrays of the stated lengths.
    unsafe {
        assert_eq!(fmi3::fmi3EnterStepMode(f.c) as i32, ERROR);
        assert_eq!(fmi3::fmi3EnterEventMode(f.c) as i32, ERROR);
        assert_eq!(
            fmi3::fmi3GetFloat32(f.c, vr.as_ptr(), 1, x32.as_mut_ptr(), 1) as i32,
            ERROR
        );
        assert_eq!(
            fmi3::fmi3GetFloat32(f.c, vr.as_ptr(), 0, x32.as_mut_ptr(), 0) as i32,
            OK
        );
        let orders = [1];
        assert_eq!(
            fmi3::fmi3GetOutputDerivatives(
                f.c,
                vr.as_ptr(),
                1,
                orders.as_ptr(),
                dummy.as_mut_ptr(),
                1
            ) as i32,
            ERROR
        );
    }
    let log = f.log_text();
    for want in [
        "hasEventMode = false",
        "no Float32 variables",
        "maxOutputDerivativeOrder = 0",
    ] {
        assert!(log.contains(want), "{want:?} not in {log}");
    }
    let temps = vr3("surface_temperature");
    assert_eq!(
        f.get(&[temps], 9).0,
        ERROR,
        "an array of 10 read into 9 values"
    );
    assert_eq!(f.get(&[temps], 10).0, OK);
    assert_eq!(
        f.get(&[temps + 1], 1).0,
        ERROR,
        "element 2 has no value reference of its own"
    );
    assert_eq!(f.set(&[vr3("time")], &[1.0]), ERROR, "time cannot be set");
    assert_eq!(f.step(H).0, OK, "the instance steps on: {}", f.log_text());
    // Instantiation refusals: another token, Event Mode asked for, Model Exchange.
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(Fmu3::instantiate_with("x", &bad, Some(&fmu3::resource_path()), false).is_none());
    assert!(
        Fmu3::instantiate_with("x", &fmu3::token(), Some(&fmu3::resource_path()), true).is_none()
    );
    let name = CString::new("me").unwrap();
    // SAFETY: valid strings; no callback.
    let me = unsafe {
        fmi3::fmi3InstantiateModelExchange(
            name.as_ptr(),
            fmu3::token().as_ptr(),
            std::ptr::null(),
            false,
            false,
            std::ptr::null_mut(),
            None,
        )
    };
    assert!(me.is_null());
}

/// The adjoint is the transpose of the directional derivative (FMI 3.0 section 2.2.12):
/// v^T (J u) = (J^T v)^T u for any seeds u, v. The model's derivatives are central finite
/// differences along the seed (src/fmi2/directional.rs): J u is one difference along u, J^T v
/// is built from the columns J e_j, so the two sides differ by the differences' truncation
/// error (7.4e-7 relative measured here); the bound is 1e-5 relative.
#[test]
fn analytic_fmi3_adjoint_is_the_transpose_of_the_directional_derivative() {
    let mut f = Fmu3::instantiate("jac").expect("instantiated");
    assert_eq!(f.initialize(0.0), OK);
    // The gust acts on the flow at once; the control increments go through the actuators (on by
    // default), so their direct feedthrough may be zero.
    let knowns = [vr3("gust_vertical_velocity"), vr3("delta_elevator")];
    let unknowns = [
        vr3("der_alpha"),
        vr3("der_pitch_rate"),
        vr3("accelerometer_nz"),
    ];
    let u = [0.3, -0.7];
    let v = [1.0, 2.0, -0.5];
    let mut ju = [0.0; 3];
    let mut jtv = [0.0; 2];
    // SAFETY: a live instance; arrays of the stated lengths.
    unsafe {
        let s = fmi3::fmi3GetDirectionalDerivative(
            f.c,
            unknowns.as_ptr(),
            3,
            knowns.as_ptr(),
            2,
            u.as_ptr(),
            2,
            ju.as_mut_ptr(),
            3,
        );
        assert_eq!(s as i32, OK, "{}", f.log_text());
        let s = fmi3::fmi3GetAdjointDerivative(
            f.c,
            unknowns.as_ptr(),
            3,
            knowns.as_ptr(),
            2,
            v.as_ptr(),
            3,
            jtv.as_mut_ptr(),
            2,
        );
        assert_eq!(s as i32, OK, "{}", f.log_text());
    }
    let lhs: f64 = v.iter().zip(&ju).map(|(a, b)| a * b).sum();
    let rhs: f64 = jtv.iter().zip(&u).map(|(a, b)| a * b).sum();
    assert!(lhs.abs() > 0.0, "a non-trivial Jacobian");
    assert!(
        (lhs - rhs).abs() <= 1e-5 * lhs.abs(),
        "v^T J u = {lhs}, (J^T v)^T u = {rhs}"
    );
}

/// FMI 3.0 section 2.2.7.4 (FMU state): a state taken, serialized, deserialized and set again
/// replays the same steps bit for bit.
#[test]
fn ref_fmi3_serialized_state_replays_bit_for_bit() {
    let mut f = Fmu3::instantiate("state").expect("instantiated");
    assert_eq!(f.initialize(0.0), OK);
    for _ in 0..20 {
        f.step(H);
    }
    let (mut st, bytes) = saved_state(&f);
    let mut back = std::ptr::null_mut();
    // SAFETY: a live instance; `bytes` has its length; out pointer valid.
    unsafe {
        assert_eq!(
            fmi3::fmi3DeserializeFMUState(f.c, bytes.as_ptr(), bytes.len(), &mut back) as i32,
            OK
        );
    }
    let t0 = f.t;
    let run = |f: &mut Fmu3| {
        for _ in 0..20 {
            assert_eq!(f.step(H).0, OK);
        }
        f.get(&[vr3("altitude"), vr3("surface_temperature")], 11).1
    };
    let first = run(&mut f);
    // SAFETY: a live instance and a state of it.
    assert_eq!(unsafe { fmi3::fmi3SetFMUState(f.c, back) } as i32, OK);
    f.t = t0;
    let again = run(&mut f);
    assert_eq!(
        first.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        again.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    // SAFETY: states of this instance, freed once.
    unsafe {
        assert_eq!(fmi3::fmi3FreeFMUState(f.c, &mut st) as i32, OK);
        assert_eq!(fmi3::fmi3FreeFMUState(f.c, &mut back) as i32, OK);
    }
    assert!(st.is_null() && back.is_null());
}

/// Found by the FMI 3.0 fuzzer (seed 3, 150 801 calls): a serialized state whose time field was
/// replaced by NaN, checksum repaired, restored, and `time` then read NaN with fmi3OK. A
/// restored clock is now checked as a clock of fmi3EnterInitializationMode (policy's
/// `Clock::restored`): a non-finite time, or one before the start, is refused, and the
/// instance keeps its own state and time.
#[test]
fn regress_fuzz_fmi3_state_with_a_bad_time_is_refused() {
    let mut f = Fmu3::instantiate("clock").expect("instantiated");
    assert_eq!(f.initialize(0.0), OK);
    for _ in 0..3 {
        assert_eq!(f.step(H).0, OK);
    }
    let (mut st, bytes) = saved_state(&f);
    // SAFETY: a state of this instance, freed once.
    assert_eq!(unsafe { fmi3::fmi3FreeFMUState(f.c, &mut st) } as i32, OK);
    // The layout of src/fmi2/state_io.rs inside the envelope: mode, start, stop, time.
    let glen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let time_at = 16 + glen + 8 + 24;
    let saved_time = f64::from_le_bytes(bytes[time_at..time_at + 8].try_into().unwrap());
    assert_eq!(saved_time, f.t, "the field patched is the time");
    for bad in [f64::NAN, f64::INFINITY, -1.0] {
        let mut b = bytes.clone();
        b[time_at..time_at + 8].copy_from_slice(&bad.to_le_bytes());
        repair_checksum(&mut b);
        let mut q = std::ptr::null_mut();
        // SAFETY: `b` has its length; out pointer valid; the state is freed once.
        let (de, set) = unsafe {
            let de = fmi3::fmi3DeserializeFMUState(f.c, b.as_ptr(), b.len(), &mut q) as i32;
            let set = fmi3::fmi3SetFMUState(f.c, q) as i32;
            fmi3::fmi3FreeFMUState(f.c, &mut q);
            (de, set)
        };
        assert_eq!((de, set), (OK, ERROR), "time {bad}: {}", f.log_text());
        assert!(f.log_text().contains("not finite"), "{}", f.log_text());
        let (s, t) = f.get(&[vr3("time")], 1);
        assert_eq!((s, t[0]), (OK, f.t), "the instance keeps its time");
    }
    assert_eq!(f.step(H).0, OK, "and steps on");
}

/// FMI 3.0 section 2.3.2 (state Instantiated): the getters return the start values, as
/// modelDescription.xml defines them or as set since. Parameters and inputs read their start
/// (`integrator_step` 0.01 s, `integrator_method` 7, `vehicle_config` "vehicle.json",
/// `delta_elevator` 0) or the value set; a variable without a start value (an output, an output
/// array, `time`) is refused with its name, and the instance initializes and steps afterwards as
/// one that was never asked.
#[test]
fn ref_fmi3_getters_in_instantiated_read_start_values() {
    let mut f = Fmu3::instantiate("starts").expect("instantiated");
    let (s, v) = f.get(&[vr3("integrator_step"), vr3("delta_elevator")], 2);
    assert_eq!((s, v), (OK, vec![0.01, 0.0]), "{}", f.log_text());
    let mut method = 0;
    let mut config: *const std::ffi::c_char = std::ptr::null();
    // SAFETY: a live instance; one value reference and one out value each.
    unsafe {
        assert_eq!(
            fmi3::fmi3GetInt32(f.c, &vr3("integrator_method"), 1, &mut method, 1) as i32,
            OK
        );
        assert_eq!(
            fmi3::fmi3GetString(f.c, &vr3("vehicle_config"), 1, &mut config, 1) as i32,
            OK
        );
        assert_eq!(
            std::ffi::CStr::from_ptr(config).to_str(),
            Ok("vehicle.json")
        );
    }
    assert_eq!(method, 7);
    assert_eq!(f.set(&[vr3("integrator_step")], &[0.005]), OK);
    assert_eq!(f.get(&[vr3("integrator_step")], 1), (OK, vec![0.005]));
    for (name, n) in [("altitude", 1), ("surface_temperature", 10), ("time", 1)] {
        let before = f.log_text().len();
        assert_eq!(f.get(&[vr3(name)], n).0, ERROR, "{name}");
        let log = f.log_text()[before..].to_string();
        assert!(
            log.contains(&format!(
                "fmi3GetFloat64: {name} has no value before initialization"
            )),
            "{log}"
        );
    }
    assert_eq!(f.set(&[vr3("integrator_step")], &[0.01]), OK);
    assert_eq!(f.initialize(0.0), OK, "{}", f.log_text());
    let mut g = Fmu3::instantiate("never asked").expect("instantiated");
    assert_eq!(g.initialize(0.0), OK);
    for _ in 0..3 {
        assert_eq!(f.step(H).0, OK);
        assert_eq!(g.step(H).0, OK);
    }
    let (outs, n, _) = outputs3();
    assert_eq!(f.get(&outs, n), g.get(&outs, n));
}
