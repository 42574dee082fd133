//! The bodies of the 34 FMI 2.0 Co-Simulation entry points, generic over the [`Model`]: each
//! checks its pointer arguments and the call sequence through [`crate::boundary`] (inside
//! `catch_unwind`) and calls the safe method of the instance's face ([`Instance`]). [`crate::export_fmi2!`] exports them as
//! the `extern "C"` functions of an FMU, in the order of the standard's `fmi2Functions.h`.
//!
//! Every function here is `unsafe` for the same reason: its pointer arguments must be what
//! FMI 2.0 says (NULL, or valid for the stated length; strings NUL-terminated). NULL where a
//! value is needed is logged and refused.

use crate::boundary::{
    guard, instance, null_arg, shield, slice, slice_mut, tagged, text, Component, StateBox,
};
use crate::instance::Instance;
use crate::logger::Logger;
use crate::machine::allowed;
use crate::model::Model;
use crate::types::fmi2Status::*;
use crate::types::*;
use libc::size_t;

/// fmi2SetDebugLogging.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    func: &str,
    logging_on: bool,
    n_categories: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    guard(
        c,
        func,
        allowed::SET_DEBUG_LOGGING,
        |inst: &mut Instance<M>| {
            // SAFETY: FMI 2.0: the importer passes arrays of the stated length, or NULL (checked).
            let Some(cats) = (unsafe { slice(categories, n_categories) }) else {
                return null_arg(inst, func, "categories");
            };
            let mut names = Vec::with_capacity(cats.len());
            for &p in cats {
                // SAFETY: FMI 2.0: strings are NUL-terminated or NULL (checked).
                match unsafe { text(p) } {
                    Some(s) => names.push(s.to_string()),
                    None => return null_arg(inst, func, "a category name"),
                }
            }
            inst.set_debug_logging(logging_on, &names)
        },
    )
}

/// fmi2Instantiate: the checks of the arguments, then [`Model::prepare`] and [`Model::new`].
/// A refusal is logged through the importer's logger and returns NULL.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    shield(std::ptr::null_mut(), || {
        // SAFETY: FMI 2.0: strings are NUL-terminated or NULL (checked).
        let name = unsafe { text(instance_name) }.unwrap_or("");
        // SAFETY: FMI 2.0: the importer's pointer is valid or NULL (checked).
        let mut logger = match unsafe { functions.as_ref() } {
            Some(f) => Logger::new(f.logger, f.componentEnvironment, name, M::LOG_CATEGORIES),
            None => Logger::none(name, M::LOG_CATEGORIES),
        };
        logger.debug_on = logging_on != fmi2False;
        // SAFETY: FMI 2.0: strings are NUL-terminated or NULL (checked).
        let (guid, resources) = unsafe { (text(fmu_guid), text(fmu_resource_location)) };
        let setup = check_instantiation::<M>(name, fmu_type, guid)
            .and_then(|()| M::prepare(resources.filter(|r| !r.is_empty()), &logger));
        match setup {
            Ok(setup) => {
                Box::into_raw(Box::new(Instance::new(M::new(logger, setup)))) as fmi2Component
            }
            Err(msg) => {
                logger.error(&format!("fmi2Instantiate: {msg}"));
                std::ptr::null_mut()
            }
        }
    })
}

/// The arguments of fmi2Instantiate every FMU checks: a name, Co-Simulation, its GUID.
fn check_instantiation<M: Model>(
    name: &str,
    fmu_type: fmi2Type,
    guid: Option<&str>,
) -> Result<(), String> {
    if name.is_empty() {
        return Err("instanceName is NULL or empty".into());
    }
    if fmu_type != fmi2CoSimulation {
        return Err(format!(
            "fmuType {fmu_type}: this FMU implements Co-Simulation (1) only, not Model Exchange"
        ));
    }
    match guid {
        Some(g) if g == M::GUID => Ok(()),
        Some(g) => Err(format!("GUID {g} does not match this FMU's {}", M::GUID)),
        None => Err("fmuGUID is NULL".into()),
    }
}

/// fmi2FreeInstance.
///
/// # Safety
/// `c` is NULL or a component of this FMU not freed before (a foreign pointer is ignored on a
/// best-effort basis: its tag does not match).
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    shield((), || {
        if let Some(inst) = instance::<Instance<M>>(c) {
            inst.clear_magic();
            // SAFETY: from Box::into_raw in instantiate (tag checked); freed once (tag cleared).
            drop(unsafe { Box::from_raw(inst as *mut Instance<M>) });
        }
    })
}

/// fmi2SetupExperiment.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    guard(
        c,
        "fmi2SetupExperiment",
        allowed::SETUP_EXPERIMENT,
        |inst: &mut Instance<M>| {
            inst.setup_experiment(
                (tolerance_defined != fmi2False).then_some(tolerance),
                start_time,
                (stop_time_defined != fmi2False).then_some(stop_time),
            )
        },
    )
}

/// The functions of the life cycle that take only the component: fmi2EnterInitializationMode,
/// fmi2ExitInitializationMode, fmi2Terminate, fmi2Reset (`func`, its call-table row, the body).
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn life_cycle<M: Model>(
    c: fmi2Component,
    func: &str,
    allowed: u32,
    body: fn(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    guard(c, func, allowed, body)
}

/// fmi2Get{Real,Integer,Boolean}: the instance writes straight into the importer's array (no
/// allocation), and only once every reference is known.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    func: &str,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut T,
    read: impl FnOnce(&mut Instance<M>, &str, &[u32], &mut [T]) -> fmi2Status,
) -> fmi2Status {
    guard(c, func, allowed::GET, |inst: &mut Instance<M>| {
        // SAFETY: FMI 2.0: the importer passes arrays of the stated length, or NULL (checked).
        match (unsafe { slice(vr, nvr) }, unsafe { slice_mut(value, nvr) }) {
            (Some(vrs), Some(out)) => read(inst, func, vrs, out),
            _ => null_arg(inst, func, "vr or value"),
        }
    })
}

/// fmi2GetString.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    guard(
        c,
        "fmi2GetString",
        allowed::GET,
        |inst: &mut Instance<M>| {
            // SAFETY: FMI 2.0: the importer passes arrays of the stated length, or NULL (checked).
            let (Some(vrs), Some(out)) =
                (unsafe { slice(vr, nvr) }, unsafe { slice_mut(value, nvr) })
            else {
                return null_arg(inst, "fmi2GetString", "vr or value");
            };
            match inst.get_string("fmi2GetString", vrs) {
                Ok(ptrs) => {
                    out.copy_from_slice(&ptrs);
                    fmi2OK
                }
                Err(s) => s,
            }
        },
    )
}

/// fmi2Set{Real,Integer}: every value of the importer's array, as it is.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn set_values<M: Model, T>(
    c: fmi2Component,
    func: &str,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const T,
    write: impl FnOnce(&mut Instance<M>, &str, &[u32], &[T]) -> fmi2Status,
) -> fmi2Status {
    guard(c, func, allowed::SET, |inst: &mut Instance<M>| {
        // SAFETY: FMI 2.0: the importer passes arrays of the stated length, or NULL (checked).
        match (unsafe { slice(vr, nvr) }, unsafe { slice(value, nvr) }) {
            (Some(vrs), Some(vals)) => write(inst, func, vrs, vals),
            _ => null_arg(inst, func, "vr or value"),
        }
    })
}

/// fmi2SetBoolean: any non-zero fmi2Boolean is true.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the importer's arguments, forwarded under the same FMI 2.0 contract.
    unsafe {
        set_values(
            c,
            "fmi2SetBoolean",
            vr,
            nvr,
            value,
            |inst: &mut Instance<M>, func, vrs, vals: &[fmi2Boolean]| {
                let b: Vec<bool> = vals.iter().map(|&v| v != fmi2False).collect();
                inst.set_boolean(func, vrs, &b)
            },
        )
    }
}

/// fmi2SetString: every string is copied before the instance sees it.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    guard(
        c,
        "fmi2SetString",
        allowed::SET,
        |inst: &mut Instance<M>| {
            // SAFETY: FMI 2.0: the importer passes arrays of the stated length, or NULL (checked).
            let (Some(vrs), Some(vals)) = (unsafe { slice(vr, nvr) }, unsafe { slice(value, nvr) })
            else {
                return null_arg(inst, "fmi2SetString", "vr or value");
            };
            let mut strings = Vec::with_capacity(nvr);
            for &p in vals {
                // SAFETY: FMI 2.0: strings are NUL-terminated or NULL (checked).
                match unsafe { text(p) } {
                    Some(s) => strings.push(s.to_string()),
                    None => {
                        return null_arg(inst, "fmi2SetString", "a string value (or not UTF-8)")
                    }
                }
            }
            inst.set_string("fmi2SetString", vrs, &strings)
        },
    )
}

/// fmi2GetFMUstate: a new [`StateBox`], or the importer's previous one overwritten.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn get_fmu_state<M: Model>(
    c: fmi2Component,
    func: &str,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, func, allowed::FMU_STATE, |inst: &mut Instance<M>| {
        // SAFETY: FMI 2.0: the importer's pointer is valid or NULL (checked).
        let Some(slot) = (unsafe { state.as_mut() }) else {
            return null_arg(inst, func, "FMUstate");
        };
        let bytes = match inst.save_state() {
            Ok(b) => b,
            Err(e) => {
                inst.logger()
                    .error(&format!("{func}: the state cannot be saved: {e}"));
                return fmi2Error;
            }
        };
        match tagged::<StateBox>(*slot) {
            Some(existing) => existing.bytes = bytes, // reuse the importer's previous state
            None => *slot = StateBox::into_raw(bytes),
        }
        fmi2OK
    })
}

/// fmi2SetFMUstate.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn set_fmu_state<M: Model>(
    c: fmi2Component,
    func: &str,
    state: fmi2FMUstate,
) -> fmi2Status {
    guard(
        c,
        func,
        allowed::FMU_STATE,
        |inst: &mut Instance<M>| match tagged::<StateBox>(state) {
            Some(b) => inst.restore_state(&b.bytes),
            None => {
                inst.logger().error(&format!(
                    "{func}: FMUstate is NULL or not a state of this FMU"
                ));
                fmi2Error
            }
        },
    )
}

/// fmi2FreeFMUstate: frees the box and sets `*state` to NULL (a NULL `*state` is fine).
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn free_fmu_state<M: Model>(
    c: fmi2Component,
    func: &str,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, func, allowed::FMU_STATE, |inst: &mut Instance<M>| {
        // SAFETY: FMI 2.0: the importer's pointer is valid or NULL (checked).
        let Some(slot) = (unsafe { state.as_mut() }) else {
            return null_arg(inst, func, "FMUstate");
        };
        if slot.is_null() {
            return fmi2OK;
        }
        if StateBox::free(*slot) {
            *slot = std::ptr::null_mut();
            fmi2OK
        } else {
            inst.logger()
                .error(&format!("{func}: not a state of this FMU"));
            fmi2Error
        }
    })
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    func: &str,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    guard(c, func, allowed::FMU_STATE, |inst: &mut Instance<M>| {
        // SAFETY: FMI 2.0: the importer's pointer is valid or NULL (checked).
        match (tagged::<StateBox>(state), unsafe { size.as_mut() }) {
            (Some(b), Some(out)) => {
                *out = b.bytes.len();
                fmi2OK
            }
            _ => null_arg(inst, func, "FMUstate (or not ours) or size"),
        }
    })
}

/// fmi2SerializeFMUstate: `size` must be the one of fmi2SerializedFMUstateSize.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    func: &str,
    state: fmi2FMUstate,
    serialized: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    guard(c, func, allowed::FMU_STATE, |inst: &mut Instance<M>| {
        let Some(b) = tagged::<StateBox>(state) else {
            return null_arg(inst, func, "FMUstate (or not ours)");
        };
        if size != b.bytes.len() {
            inst.logger().error(&format!(
                "{func}: size {size} differs from {} {}",
                inst.api().serialized_state_size(),
                b.bytes.len()
            ));
            return fmi2Error;
        }
        // SAFETY: FMI 2.0: the importer passes arrays of the stated length, or NULL (checked).
        match unsafe { slice_mut(serialized as *mut u8, size) } {
            Some(out) => {
                out.copy_from_slice(&b.bytes);
                fmi2OK
            }
            None => null_arg(inst, func, "serializedState"),
        }
    })
}

/// fmi2DeSerializeFMUstate: bytes that [`Model::check_state`] refuses never become a state.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    func: &str,
    serialized: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, func, allowed::FMU_STATE, |inst: &mut Instance<M>| {
        let (Some(bytes), Some(slot)) =
            // SAFETY: FMI 2.0: the importer passes arrays of the stated length, or NULL (checked).
            (unsafe { slice(serialized as *const u8, size) }, unsafe { state.as_mut() })
        else {
            return null_arg(inst, func, "serializedState or FMUstate");
        };
        if let Err(e) = M::check_state(bytes) {
            inst.logger().error(&format!("{func}: {e}"));
            return fmi2Error;
        }
        *slot = StateBox::into_raw(bytes.to_vec());
        fmi2OK
    })
}

/// fmi2GetDirectionalDerivative.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
#[allow(clippy::too_many_arguments)] // the standard's
pub unsafe fn directional_derivative<M: Model>(
    c: fmi2Component,
    unknown_refs: *const fmi2ValueReference,
    n_unknown: size_t,
    known_refs: *const fmi2ValueReference,
    n_known: size_t,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    guard(c, F, allowed::DIRECTIONAL, |inst: &mut Instance<M>| {
        // SAFETY: FMI 2.0: the importer passes arrays of the stated lengths, or NULL (checked).
        let args = unsafe {
            (
                slice(unknown_refs, n_unknown),
                slice(known_refs, n_known),
                slice(dv_known, n_known),
                slice_mut(dv_unknown, n_unknown),
            )
        };
        match args {
            (Some(u), Some(k), Some(dk), Some(du)) => inst.directional_derivative(F, u, k, dk, du),
            _ => null_arg(inst, F, "vUnknown_ref, vKnown_ref, dvKnown or dvUnknown"),
        }
    })
}

/// fmi2SetRealInputDerivatives: refused (canInterpolateInputs = false).
pub fn set_real_input_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    guard(
        c,
        "fmi2SetRealInputDerivatives",
        allowed::SET_INPUT_DERIVATIVES,
        |inst: &mut Instance<M>| {
            inst.logger().error(
                "fmi2SetRealInputDerivatives is not supported (canInterpolateInputs = false): \
                 inputs are held constant over a communication step",
            );
            fmi2Error
        },
    )
}

/// fmi2GetRealOutputDerivatives: refused (maxOutputDerivativeOrder = 0).
pub fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    guard(
        c,
        "fmi2GetRealOutputDerivatives",
        allowed::GET_OUTPUT_DERIVATIVES,
        |inst: &mut Instance<M>| {
            inst.logger().error(
                "fmi2GetRealOutputDerivatives is not supported (maxOutputDerivativeOrder = 0)",
            );
            fmi2Error
        },
    )
}

/// fmi2DoStep (synchronous: the state is kept whatever noSetFMUStatePriorToCurrentPoint says).
pub fn do_step<M: Model>(c: fmi2Component, t: fmi2Real, h: fmi2Real) -> fmi2Status {
    guard(
        c,
        "fmi2DoStep",
        allowed::DO_STEP,
        |inst: &mut Instance<M>| inst.do_step(t, h),
    )
}

/// fmi2CancelStep: only legal while a step is pending, which never happens: the call table
/// rejects it.
pub fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    guard(
        c,
        "fmi2CancelStep",
        allowed::CANCEL_STEP,
        |_: &mut Instance<M>| fmi2OK,
    )
}

/// fmi2Get*Status.
///
/// # Safety
/// FMI 2.0 arguments (see the module).
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    func: &str,
    value: *mut T,
    read: impl FnOnce(&Instance<M>) -> Result<T, fmi2Status>,
) -> fmi2Status {
    guard(c, func, allowed::GET_STATUS, |inst: &mut Instance<M>| {
        // SAFETY: FMI 2.0: the importer's pointer is valid or NULL (checked).
        let Some(out) = (unsafe { value.as_mut() }) else {
            return null_arg(inst, func, "value");
        };
        match read(inst) {
            Ok(v) => {
                *out = v;
                fmi2OK
            }
            Err(s) => s,
        }
    })
}
