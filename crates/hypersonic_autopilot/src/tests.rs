use crate::instance::Autopilot;
use crate::variables::{vr, GUID, REAL_START, REAL_VARS};
use fmi2_export::instance::Instance;
use fmi2_export::logger::Logger;
use fmi2_export::types::fmi2Status::*;
use fmi2_export::values::Causality;

const XML: &str = include_str!("../modelDescription.xml");

/// The Rust table is modelDescription.xml's: every name, value reference, causality and start.
#[test]
fn regress_table_matches_xml() {
    assert!(XML.contains(&format!("guid=\"{GUID}\"")));
    for (info, start) in REAL_VARS.iter().zip(REAL_START) {
        let causality = match info.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            other => panic!("{other:?} not used"),
        };
        let head = format!(
            "name=\"{}\" valueReference=\"{}\" causality=\"{causality}\"",
            info.name, info.vr
        );
        let at = XML
            .find(&head)
            .unwrap_or_else(|| panic!("{head} not in the XML"));
        let rest = &XML[at..at + XML[at..].find("</ScalarVariable>").unwrap()];
        if matches!(info.causality, Causality::Parameter | Causality::Input) {
            let s = rest
                .split("start=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            assert_eq!(s.parse::<f64>().unwrap(), start, "{}", info.name);
        }
    }
}

fn instance() -> Instance<Autopilot> {
    let mut i = Instance::new(Autopilot::with(Logger::none(
        "t",
        &crate::variables::LOG_CATEGORIES,
    )));
    assert_eq!(i.setup_experiment(None, 0.0, None), fmi2OK);
    assert_eq!(i.enter_initialization_mode(), fmi2OK);
    assert_eq!(i.exit_initialization_mode(), fmi2OK);
    i
}

fn outputs(i: &mut Instance<Autopilot>) -> [f64; 4] {
    let mut y = [0.0; 4];
    let vrs = [
        vr::DELTA_ELEVATOR,
        vr::DELTA_EQUIVALENCE_RATIO,
        vr::VELOCITY_ERROR_INTEGRAL,
        vr::ALTITUDE_ERROR_INTEGRAL,
    ]
    .map(|v| v as u32);
    assert_eq!(i.get_real("fmi2GetReal", &vrs, &mut y), fmi2OK);
    y
}

/// At the reference with no command the increments are zero (the law's analytic neutral point).
#[test]
fn analytic_zero_increments_at_reference() {
    assert_eq!(outputs(&mut instance()), [0.0; 4]);
}

/// A climb command: the altitude integrator grows by the banded error times the step
/// (zero-order hold, exact), and the elevator asks for nose-up (negative, the law's sign).
#[test]
fn analytic_integrator_over_a_step() {
    let mut i = instance();
    assert_eq!(
        i.set_real(
            "fmi2SetReal",
            &[vr::COMMAND_DELTA_ALTITUDE as u32],
            &[30.48]
        ),
        fmi2OK
    );
    let before = outputs(&mut i);
    assert!(before[0] < 0.0);
    assert_eq!(i.do_step(0.0, 0.5), fmi2OK);
    assert_eq!(
        outputs(&mut i)[3],
        10.0 * 0.5,
        "error limited to the 10 m band"
    );
}

/// A saved state brings the integrators and the time back; a foreign one is refused.
#[test]
fn repeat_state_round_trip() {
    let mut i = instance();
    i.set_real(
        "fmi2SetReal",
        &[vr::VELOCITY as u32],
        &[REAL_START[vr::VELOCITY] - 1.0],
    );
    i.do_step(0.0, 0.1);
    let saved = i.save_state().unwrap();
    let at_save = outputs(&mut i);
    i.do_step(0.1, 0.1);
    assert_ne!(outputs(&mut i), at_save);
    assert_eq!(i.restore_state(&saved), fmi2OK);
    assert_eq!((outputs(&mut i), i.phase().clock.time), (at_save, 0.1));
    let mut other = saved.clone();
    other[9] ^= 1;
    assert_eq!(i.restore_state(&other), fmi2Error);
}

/// Fixed parameters cannot change after initialization; outputs never can.
#[test]
fn contract_set_rules() {
    let mut i = instance();
    assert_eq!(
        i.set_real("fmi2SetReal", &[vr::REFERENCE_ALPHA as u32], &[0.0]),
        fmi2Error
    );
    assert_eq!(
        i.set_real("fmi2SetReal", &[vr::DELTA_ELEVATOR as u32], &[0.0]),
        fmi2Error
    );
    assert_eq!(
        i.set_real("fmi2SetReal", &[vr::SAS_K_Q as u32], &[2.0]),
        fmi2OK
    );
    assert_eq!(
        i.set_real("fmi2SetReal", &[vr::ALPHA as u32], &[f64::NAN]),
        fmi2Error
    );
    assert_eq!(i.set_real("fmi2SetReal", &[99], &[0.0]), fmi2Error);
}

/// The exported C functions (fmi2_export::export_fmi2!) on this FMU: argument checks, the
/// call table, the FMU state through its serialized form, and types this FMU does not have.
#[test]
fn contract_c_entry_points() {
    use crate::ffi::*;
    use fmi2_export::types::*;
    use std::ptr::{null, null_mut};

    let guid = std::ffi::CString::new(GUID).unwrap();
    // SAFETY: every call below passes valid pointers or NULL with lengths that match (FMI 2.0).
    unsafe {
        let wrong = fmi2Instantiate(
            c"a".as_ptr(),
            fmi2CoSimulation,
            c"{x}".as_ptr(),
            null(),
            null(),
            0,
            0,
        );
        assert!(wrong.is_null(), "a foreign GUID is refused");
        let me = fmi2Instantiate(
            c"a".as_ptr(),
            fmi2ModelExchange,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        );
        assert!(me.is_null(), "Model Exchange is refused");
        let c = fmi2Instantiate(
            c"a".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi2DoStep(c, 0.0, 0.1, 0),
            fmi2Error,
            "no step before initialization"
        );
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let cmd = [vr::COMMAND_DELTA_ALTITUDE as u32];
        assert_eq!(fmi2SetReal(c, cmd.as_ptr(), 1, [30.48].as_ptr()), fmi2OK);
        assert_eq!(
            fmi2SetReal(c, cmd.as_ptr(), 1, null()),
            fmi2Error,
            "NULL values"
        );
        let mut i = [0];
        assert_eq!(
            fmi2GetInteger(c, [0].as_ptr(), 1, i.as_mut_ptr()),
            fmi2Error,
            "no Integers"
        );
        assert_eq!(
            fmi2GetInteger(c, null(), 0, null_mut()),
            fmi2OK,
            "none asked"
        );
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 0), fmi2OK);
        let mut state: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), fmi2OK);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut n), fmi2OK);
        let mut bytes = vec![0 as fmi2Byte; n];
        assert_eq!(
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), n - 1),
            fmi2Error
        );
        assert_eq!(
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), n),
            fmi2OK
        );
        assert_eq!(fmi2DoStep(c, 0.5, 0.5, 0), fmi2OK);
        let integral = [vr::ALTITUDE_ERROR_INTEGRAL as u32];
        let mut y = [0.0];
        assert_eq!(fmi2GetReal(c, integral.as_ptr(), 1, y.as_mut_ptr()), fmi2OK);
        assert_eq!(y[0], 10.0, "the 10 m band for 1 s");
        let mut restored: fmi2FMUstate = null_mut();
        bytes[n / 2] ^= 1;
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), n, &mut restored),
            fmi2Error
        );
        bytes[n / 2] ^= 1;
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), n, &mut restored),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(c, restored), fmi2OK);
        assert_eq!(fmi2GetReal(c, integral.as_ptr(), 1, y.as_mut_ptr()), fmi2OK);
        assert_eq!(y[0], 5.0, "back at 0.5 s");
        assert_eq!(fmi2CancelStep(c), fmi2Error, "no step is pending");
        for s in [&mut state, &mut restored] {
            assert_eq!(fmi2FreeFMUstate(c, s), fmi2OK);
            assert!(s.is_null());
        }
        let mut t = 0.0;
        assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
        assert_eq!(t, 0.5);
        assert_eq!(fmi2Terminate(c), fmi2OK);
        fmi2FreeInstance(c);
    }
}

/// The status queries of the shared face (FMI 2.0.4 section 4.2.3), the same for both FMUs: a
/// kind with a value gives it; fmi2PendingStatus, which this synchronous FMU cannot give, is
/// fmi2Discard ("If a status is required which cannot be retrieved by the slave it returns
/// fmi2Discard"); a kind asked of the function of another type, or a number that is no
/// fmi2StatusKind, is an invalid argument (fmi2Error). The autopilot changed on the former (it
/// answered fmi2Discard), the vehicle on fmi2PendingStatus (it answered with a string).
#[test]
fn ref_fmi2_status_queries_of_the_shared_policy() {
    use fmi2_export::types::*;
    let mut i = instance();
    assert_eq!(i.do_step(0.0, 0.25), fmi2OK);
    assert_eq!(i.status(fmi2DoStepStatus), Ok(fmi2OK));
    assert_eq!(i.real_status(fmi2LastSuccessfulTime), Ok(0.25));
    assert_eq!(i.boolean_status(fmi2Terminated), Ok(false));
    assert_eq!(i.string_status(fmi2PendingStatus), Err(fmi2Discard));
    assert_eq!(i.integer_status(fmi2DoStepStatus), Err(fmi2Error));
    assert_eq!(i.real_status(fmi2Terminated), Err(fmi2Error));
    assert_eq!(i.status(7), Err(fmi2Error));
    assert_eq!(i.boolean_status(-1), Err(fmi2Error));
}

/// The experiment's interval and the step checks of the shared policy: the autopilot now also
/// refuses a non-positive tolerance (FMI 2.0.4 section 4.2.1) and takes the vehicle's stop-time
/// rule (a step may land on the stop time, within the relative tolerance, not pass it).
#[test]
fn ref_fmi2_experiment_and_step_checks_of_the_shared_policy() {
    let mut i = Instance::new(Autopilot::with(Logger::none(
        "t",
        &crate::variables::LOG_CATEGORIES,
    )));
    assert_eq!(i.setup_experiment(Some(0.0), 0.0, None), fmi2Error);
    assert_eq!(i.setup_experiment(None, 1.0, Some(0.5)), fmi2Error);
    assert_eq!(i.setup_experiment(Some(1e-6), 0.0, Some(1.0)), fmi2OK);
    assert_eq!(i.enter_initialization_mode(), fmi2OK);
    assert_eq!(i.exit_initialization_mode(), fmi2OK);
    assert_eq!(i.do_step(0.1, 0.5), fmi2Error, "not the FMU's time");
    assert_eq!(i.do_step(0.0, 1.5), fmi2Error, "passes the stop time");
    assert_eq!(i.do_step(0.0, 0.0), fmi2Error, "not positive");
    assert_eq!(i.do_step(0.0, 1.0), fmi2OK, "lands on the stop time");
}
