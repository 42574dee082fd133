//! The bodies of the FMI 3.0 Co-Simulation entry points, generic over an [`Fmi3Model`]: each
//! checks its pointer arguments and the call sequence through `fmi2_export::boundary` (inside
//! `catch_unwind`), maps FMI 3.0 value references onto the model's FMI 2.0 ones
//! ([`crate::vars`], into stack arrays: the Float64, Int32 and Boolean getters and setters and
//! fmi3DoStep allocate nothing, as FMI 2.0's) and calls the same face as FMI 2.0 (`fmi2_export::instance::Instance`,
//! built for [`Api::Fmi3`]): one state machine, clock, envelope and logger for both standards.
//!
//! The FMI 3.0 state machine of a Co-Simulation FMU without Event Mode (hasEventMode = false;
//! Modelica Association, "Functional Mock-up Interface Specification", version 3.0, 2022, section
//! 4.2) is FMI 2.0's with Step Mode in the place of stepComplete: Instantiated,
//! Initialization Mode, Step Mode, Terminated, the error states; a step that stops the model
//! (fmi3Discard with terminateSimulation) leaves only Terminate, the getters and the FMU state.
//!
//! Every function here is `unsafe` for the same reason: its pointer arguments must be what
//! FMI 3.0 says (NULL, or valid for the stated length; strings NUL-terminated).

use crate::model::Fmi3Model;
use crate::scratch::Scratch;
use crate::types::fmi3Status;
use crate::types::*;
use crate::vars::{find, model_refs, place_times, Kind, Refs};
use fmi2_export::boundary::{guard, null_arg, shield, slice, slice_mut, text, Component};
use fmi2_export::instance::{Api, Instance};
use fmi2_export::logger::Logger;
use fmi2_export::machine::{allowed, Mode};
use fmi2_export::model::Model;
use fmi2_export::types::fmi2Status;
use libc::size_t;

/// Every mode but the fatal one: functions that answer for themselves why they cannot be used.
const ANY: u32 = allowed::SET_DEBUG_LOGGING;

/// The guard of `fmi2_export::boundary` with FMI 3.0 statuses.
fn guard3<M: Model>(
    c: fmi3Instance,
    func: &str,
    allowed: u32,
    body: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi3Status {
    guard(c, func, allowed, body).into()
}

fn fail<M: Model>(inst: &Instance<M>, msg: &str) -> fmi2Status {
    inst.logger().error(msg);
    fmi2Status::fmi2Error
}

/// fmi3InstantiateCoSimulation: the checks of the arguments, then the model's `prepare` and
/// `new`. A refusal is logged through the importer's logger and returns NULL.
///
/// # Safety
/// FMI 3.0 arguments (see the module).
#[allow(clippy::too_many_arguments)] // the standard's
pub unsafe fn instantiate_co_simulation<M: Fmi3Model>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: bool,
    event_mode_used: bool,
    n_required_intermediate: size_t,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    shield(std::ptr::null_mut(), || {
        // SAFETY: FMI 3.0: strings are NUL-terminated or NULL (checked).
        let name = unsafe { text(instance_name) }.unwrap_or("");
        let mut logger = Logger::fmi3(log_message, env, name, M::LOG_CATEGORIES);
        logger.debug_on = logging_on;
        // SAFETY: FMI 3.0: strings are NUL-terminated or NULL (checked).
        let (token, resources) = unsafe { (text(token), text(resource_path)) };
        let checks = if name.is_empty() {
            Err("instanceName is NULL or empty".to_string())
        } else if event_mode_used {
            Err("eventModeUsed: this FMU has no Event Mode (hasEventMode = false)".into())
        } else if n_required_intermediate > 0 {
            Err(
                "requiredIntermediateVariables: this FMU provides no intermediate update \
                 (providesIntermediateUpdate = false)"
                    .into(),
            )
        } else {
            match token {
                Some(t) if t == M::GUID => Ok(()),
                Some(t) => Err(format!(
                    "instantiationToken {t} does not match this FMU's {}",
                    M::GUID
                )),
                None => Err("instantiationToken is NULL".into()),
            }
        };
        // FMI 3.0 passes the resources folder as a native path (a plain path is what the
        // FMI 2.0 URI reader takes as it is).
        let setup = checks.and_then(|()| M::prepare(resources.filter(|r| !r.is_empty()), &logger));
        match setup {
            Ok(setup) => Box::into_raw(Box::new(Instance::for_api(
                M::new(logger, setup),
                Api::Fmi3,
            ))) as fmi3Instance,
            Err(msg) => {
                logger.error(&format!("fmi3InstantiateCoSimulation: {msg}"));
                std::ptr::null_mut()
            }
        }
    })
}

/// fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution: logged and NULL (this
/// FMU implements Co-Simulation only).
///
/// # Safety
/// FMI 3.0 arguments (see the module).
pub unsafe fn instantiate_other<M: Fmi3Model>(
    func: &str,
    instance_name: fmi3String,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    shield(std::ptr::null_mut(), || {
        // SAFETY: FMI 3.0: strings are NUL-terminated or NULL (checked).
        let name = unsafe { text(instance_name) }.unwrap_or("");
        Logger::fmi3(log_message, env, name, M::LOG_CATEGORIES).error(&format!(
            "{func}: this FMU implements Co-Simulation only (fmi3InstantiateCoSimulation)"
        ));
        std::ptr::null_mut()
    })
}

/// fmi3EnterInitializationMode: the experiment's interval (FMI 2.0's fmi2SetupExperiment), then
/// Initialization Mode.
pub fn enter_initialization_mode<M: Fmi3Model>(
    c: fmi3Instance,
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
) -> fmi3Status {
    guard3(
        c,
        "fmi3EnterInitializationMode",
        allowed::ENTER_INIT,
        |inst: &mut Instance<M>| match inst.setup_experiment(tolerance, start, stop) {
            fmi2Status::fmi2OK => inst.enter_initialization_mode(),
            s => s,
        },
    )
}

/// The model's value references of an fmi3Get/fmi3Set call of `kind`, their count checked
/// against `n_values` (no allocation: [`Scratch`]).
fn refs<M: Fmi3Model>(
    inst: &Instance<M>,
    func: &str,
    vrs: &[u32],
    kind: Kind,
    with_time: bool,
    n_values: usize,
) -> Result<Refs, fmi2Status> {
    let r = model_refs(M::VARS, vrs, kind, with_time)
        .map_err(|e| fail(inst, &format!("{func}: {e}")))?;
    if r.values() != n_values {
        return Err(fail(
            inst,
            &format!(
                "{func}: nValues = {n_values}, but the value references have {} values",
                r.values()
            ),
        ));
    }
    Ok(r)
}

/// The states in which the getters may be called: FMI 2.0's, and Instantiated, where FMI 3.0
/// lets an importer read the start values, as defined in modelDescription.xml or as set
/// (Modelica Association, "Functional Mock-up Interface Specification", version 3.0, section
/// 2.3.2, state Instantiated).
const GET: u32 = allowed::GET | Mode::Instantiated as u32;

/// The part every getter shares: the call guarded (allowed in [`GET`]), NULL arrays refused,
/// the references checked against `kind` and `n_values` (in Instantiated, only variables with
/// a start value may be read: the others, outputs and `time` among them, have no value before
/// initialization); then `read` with the instance, the call's references, their FMI 2.0
/// references and the values array.
///
/// # Safety
/// FMI 3.0 arguments (see the module).
#[allow(clippy::too_many_arguments)] // the standard's, and the reader
unsafe fn getter<M: Fmi3Model, T>(
    c: fmi3Instance,
    func: &str,
    kind: Kind,
    with_time: bool,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut T,
    n_values: size_t,
    read: impl FnOnce(&mut Instance<M>, &[u32], Refs, &mut [T]) -> fmi2Status,
) -> fmi3Status {
    guard3(c, func, GET, |inst: &mut Instance<M>| {
        // SAFETY: FMI 3.0: the importer passes arrays of the stated lengths, or NULL (checked).
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, nvr) }, unsafe {
            slice_mut(values, n_values)
        }) else {
            return null_arg(inst, func, "valueReferences or values");
        };
        let r = match refs(inst, func, vrs, kind, with_time, n_values) {
            Ok(r) => r,
            Err(e) => return e,
        };
        if inst.phase().mode == Mode::Instantiated {
            if let Some(v) = vrs
                .iter()
                .filter_map(|&vr| find(M::VARS, vr))
                .find(|v| !v.start)
            {
                return fail(
                    inst,
                    &format!(
                        "{func}: {} has no value before initialization (in Instantiated, only \
                         variables with a start value can be read)",
                        v.name
                    ),
                );
            }
        }
        read(inst, vrs, r, out)
    })
}

/// fmi3GetFloat64: the model's values, `time` from the clock.
///
/// # Safety
/// FMI 3.0 arguments (see the module).
pub unsafe fn get_float64<M: Fmi3Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut f64,
    n_values: size_t,
) -> fmi3Status {
    const F: &str = "fmi3GetFloat64";
    let read = |inst: &mut Instance<M>, vrs: &[u32], r: Refs, out: &mut [f64]| {
        // The model's values first, then `time` put in its places.
        let status = inst.get_real(F, &r.model, &mut out[..r.model.len()]);
        if r.times > 0 && status <= fmi2Status::fmi2Warning {
            place_times(M::VARS, vrs, out, inst.phase().clock.time);
        }
        status
    };
    // SAFETY: the caller's FMI 3.0 arguments, passed on.
    unsafe { getter(c, F, Kind::Float64, true, vr, nvr, values, n_values, read) }
}

/// fmi3GetInt32 and fmi3GetBoolean (the model gives FMI 2.0 integers; `to` converts).
///
/// # Safety
/// FMI 3.0 arguments (see the module).
#[allow(clippy::too_many_arguments)] // the standard's, and the conversion
pub unsafe fn get_ints<M: Fmi3Model, T>(
    c: fmi3Instance,
    func: &str,
    kind: Kind,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut T,
    n_values: size_t,
    to: fn(i32) -> T,
) -> fmi3Status {
    let read = |inst: &mut Instance<M>, _: &[u32], r: Refs, out: &mut [T]| {
        let mut got = Scratch::<i32>::new(r.model.len());
        let status = match kind {
            Kind::Boolean => inst.get_boolean(func, &r.model, &mut got),
            _ => inst.get_integer(func, &r.model, &mut got),
        };
        if status <= fmi2Status::fmi2Warning {
            for (o, &v) in out.iter_mut().zip(got.iter()) {
                *o = to(v);
            }
        }
        status
    };
    // SAFETY: the caller's FMI 3.0 arguments, passed on.
    unsafe { getter(c, func, kind, false, vr, nvr, values, n_values, read) }
}

/// fmi3GetString: pointers valid until the next call on this instance.
///
/// # Safety
/// FMI 3.0 arguments (see the module).
pub unsafe fn get_string<M: Fmi3Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *mut fmi3String,
    n_values: size_t,
) -> fmi3Status {
    const F: &str = "fmi3GetString";
    let read = |inst: &mut Instance<M>, _: &[u32], r: Refs, out: &mut [fmi3String]| match inst
        .get_string(F, &r.model)
    {
        Ok(ptrs) => {
            out.copy_from_slice(&ptrs);
            fmi2Status::fmi2OK
        }
        Err(s) => s,
    };
    // SAFETY: the caller's FMI 3.0 arguments, passed on.
    unsafe { getter(c, F, Kind::String, false, vr, nvr, values, n_values, read) }
}

/// fmi3SetFloat64, fmi3SetInt32, fmi3SetBoolean: the values converted by `from`, then the model's
/// setter `write` (`time` cannot be set).
///
/// # Safety
/// FMI 3.0 arguments (see the module).
#[allow(clippy::too_many_arguments)] // the standard's, and the conversion
pub unsafe fn set_values<M: Fmi3Model, T: Copy, U: Copy + Default>(
    c: fmi3Instance,
    func: &str,
    kind: Kind,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *const T,
    n_values: size_t,
    from: fn(T) -> U,
    write: fn(&mut Instance<M>, &str, &[u32], &[U]) -> fmi2Status,
) -> fmi3Status {
    guard3(c, func, allowed::SET, |inst: &mut Instance<M>| {
        // SAFETY: FMI 3.0: the importer passes arrays of the stated lengths, or NULL (checked).
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, nvr) }, unsafe {
            slice(values, n_values)
        }) else {
            return null_arg(inst, func, "valueReferences or values");
        };
        let refs = match refs(inst, func, vrs, kind, false, n_values) {
            Ok(r) => r.model,
            Err(e) => return e,
        };
        let mut converted = Scratch::<U>::new(vals.len());
        for (c, &v) in converted.iter_mut().zip(vals) {
            *c = from(v);
        }
        write(inst, func, &refs, &converted)
    })
}

/// fmi3SetString: every string is copied before the instance sees it.
///
/// # Safety
/// FMI 3.0 arguments (see the module).
pub unsafe fn set_string<M: Fmi3Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    values: *const fmi3String,
    n_values: size_t,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    guard3(c, F, allowed::SET, |inst: &mut Instance<M>| {
        // SAFETY: FMI 3.0: the importer passes arrays of the stated lengths, or NULL (checked).
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, nvr) }, unsafe {
            slice(values, n_values)
        }) else {
            return null_arg(inst, F, "valueReferences or values");
        };
        let refs = match refs(inst, F, vrs, Kind::String, false, n_values) {
            Ok(r) => r.model,
            Err(e) => return e,
        };
        let mut strings = Vec::with_capacity(vals.len());
        for &p in vals {
            // SAFETY: FMI 3.0: strings are NUL-terminated or NULL (checked).
            match unsafe { text(p) } {
                Some(s) => strings.push(s.to_string()),
                None => return null_arg(inst, F, "a string value (or not UTF-8)"),
            }
        }
        inst.set_string(F, &refs, &strings)
    })
}

/// The getters and setters of the types this FMU has no variable of (Float32, the 8-, 16- and
/// 64-bit and unsigned integers, Binary, Clock): an empty call is fine, any value reference an
/// error.
pub fn no_such_type<M: Fmi3Model>(
    c: fmi3Instance,
    func: &str,
    ty: &str,
    nvr: size_t,
) -> fmi3Status {
    guard3(c, func, ANY, |inst: &mut Instance<M>| {
        if nvr == 0 {
            return fmi2Status::fmi2OK;
        }
        fail(
            inst,
            &format!(
                "{func}: this FMU has no {ty} variables (only Float64, Int32, Boolean and String)"
            ),
        )
    })
}

/// The functions of what this FMU does not have (Event Mode, Configuration Mode, clocks,
/// per-element dependencies, output derivatives): an error that says which capability is false.
pub fn not_provided<M: Fmi3Model>(c: fmi3Instance, func: &str, why: &str) -> fmi3Status {
    guard3(c, func, ANY, |inst: &mut Instance<M>| {
        fail(inst, &format!("{func} is not provided: {why}"))
    })
}

/// The unknowns and knowns of a derivative call as FMI 2.0 Float64 references; the lengths of the
/// seed and the sensitivity checked.
fn derivative_refs<M: Fmi3Model>(
    inst: &Instance<M>,
    func: &str,
    unknowns: &[u32],
    knowns: &[u32],
) -> Result<(Scratch<u32>, Scratch<u32>), fmi2Status> {
    let e = |e: String| fail(inst, &format!("{func}: {e}"));
    let u = model_refs(M::VARS, unknowns, Kind::Float64, false).map_err(e)?;
    let k = model_refs(M::VARS, knowns, Kind::Float64, false).map_err(e)?;
    Ok((u.model, k.model))
}

/// fmi3GetDirectionalDerivative (`adjoint` false) and fmi3GetAdjointDerivative (`adjoint`
/// true). The adjoint `seed^T J` is built column by column from the model's directional
/// derivatives `J e_j`, one per known.
///
/// # Safety
/// FMI 3.0 arguments (see the module).
#[allow(clippy::too_many_arguments)] // the standard's
pub unsafe fn derivative<M: Fmi3Model>(
    c: fmi3Instance,
    adjoint: bool,
    unknowns: *const fmi3ValueReference,
    n_unknowns: size_t,
    knowns: *const fmi3ValueReference,
    n_knowns: size_t,
    seed: *const f64,
    n_seed: size_t,
    sensitivity: *mut f64,
    n_sensitivity: size_t,
) -> fmi3Status {
    let func = if adjoint {
        "fmi3GetAdjointDerivative"
    } else {
        "fmi3GetDirectionalDerivative"
    };
    guard3(c, func, allowed::DIRECTIONAL, |inst: &mut Instance<M>| {
        // SAFETY: FMI 3.0: the importer passes arrays of the stated lengths, or NULL (checked).
        let args = unsafe {
            (
                slice(unknowns, n_unknowns),
                slice(knowns, n_knowns),
                slice(seed, n_seed),
                slice_mut(sensitivity, n_sensitivity),
            )
        };
        let (Some(u), Some(k), Some(seed), Some(sens)) = args else {
            return null_arg(inst, func, "unknowns, knowns, seed or sensitivity");
        };
        let (u, k) = match derivative_refs(inst, func, u, k) {
            Ok(r) => r,
            Err(e) => return e,
        };
        let (n_in, n_out) = if adjoint {
            (u.len(), k.len())
        } else {
            (k.len(), u.len())
        };
        if seed.len() != n_in || sens.len() != n_out {
            return fail(
                inst,
                &format!(
                    "{func}: nSeed = {} and nSensitivity = {}, but the references have {n_in} \
                     and {n_out} values",
                    seed.len(),
                    sens.len()
                ),
            );
        }
        if !adjoint {
            return inst.directional_derivative(func, &u, &k, seed, sens);
        }
        let mut column = vec![0.0; u.len()];
        let mut worst = fmi2Status::fmi2OK;
        for (j, kj) in k.iter().enumerate() {
            let s = inst.directional_derivative(func, &u, &[*kj], &[1.0], &mut column);
            if s > fmi2Status::fmi2Warning {
                return s;
            }
            worst = worst.max(s);
            sens[j] = column.iter().zip(seed).map(|(d, w)| d * w).sum();
        }
        worst
    })
}

/// fmi3DoStep: the shared step (no early return, no event handling); the flags and the last
/// successful time written whatever the step's status.
///
/// # Safety
/// FMI 3.0 arguments (see the module).
#[allow(clippy::too_many_arguments)] // the standard's
pub unsafe fn do_step<M: Fmi3Model>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    guard3(c, F, allowed::DO_STEP, |inst: &mut Instance<M>| {
        // SAFETY: FMI 3.0: the importer's pointers are valid or NULL (checked).
        let outs = unsafe {
            (
                event_handling_needed.as_mut(),
                terminate_simulation.as_mut(),
                early_return.as_mut(),
                last_successful_time.as_mut(),
            )
        };
        let (Some(event), Some(terminate), Some(early), Some(last)) = outs else {
            return null_arg(
                inst,
                F,
                "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime",
            );
        };
        let s = inst.do_step(t, h);
        *event = false;
        *early = false;
        *terminate = inst.phase().clock.terminated;
        *last = inst.phase().clock.time;
        s
    })
}

/// fmi3GetOutputDerivatives: refused (maxOutputDerivativeOrder = 0).
pub fn get_output_derivatives<M: Fmi3Model>(c: fmi3Instance) -> fmi3Status {
    guard3(
        c,
        "fmi3GetOutputDerivatives",
        allowed::GET_OUTPUT_DERIVATIVES,
        |inst: &mut Instance<M>| {
            fail(
                inst,
                "fmi3GetOutputDerivatives is not provided (maxOutputDerivativeOrder = 0)",
            )
        },
    )
}

/// The FMI 2.0 body `f` of a function both standards share, its status as FMI 3.0's.
pub fn shared(s: fmi2Status) -> fmi3Status {
    s.into()
}
