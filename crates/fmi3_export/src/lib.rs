//! The FMI 3.0 Co-Simulation face of the FMUs of this workspace, beside FMI 2.0's
//! (`fmi2_export`) and over the same models, state machine, clock, FMU-state envelope, logger
//! and resource reader: what differs is only the C interface (Modelica Association,
//! "Functional Mock-up Interface Specification", version 3.0, 2022).
//!
//! * [`types`]: the C types of the FMI 3.0 ABI;
//! * [`vars`]: FMI 3.0 value references (arrays, `time`) mapped onto the model's FMI 2.0 ones;
//! * [`model`]: what an FMU adds for FMI 3.0 (its generated variable table);
//! * [`scratch`]: the arrays of one call, on the stack (getters and setters allocate nothing);
//! * [`entry`] and [`export_fmi3!`]: the generic bodies of the entry points, and the macro that
//!   exports them from an FMU's crate beside `export_fmi2!`'s (the names do not collide, so one
//!   library serves both standards).
#![deny(unsafe_op_in_unsafe_fn)]
#![allow(non_snake_case)]

pub mod entry;
pub mod model;
pub mod scratch;
pub mod types;
mod unsupported;
pub mod vars;

/// The C library types of the exported signatures, for [`export_fmi3!`].
pub use libc;

/// Exports the FMI 3.0 functions of an FMU (the common ones and Co-Simulation's; those of Model
/// Exchange and Scheduled Execution answer that they are not provided, as importers resolve
/// every function of fmi3Functions.h) of an FMU whose model type is `$model` (an
/// [`model::Fmi3Model`]): `#[no_mangle] extern "C"` one-liners into [`entry`] and the shared
/// FMI 2.0 bodies of `fmi2_export::entry`. Call it once, in the
/// module that is to hold the functions.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        /// The model behind the exported FMI 3.0 functions.
        type Fmi3Exported = $model;
        mod fmi3_entry_points {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            #![deny(unsafe_op_in_unsafe_fn)]
            // SAFETY (every function): the importer's arguments are forwarded under the same
            // FMI 3.0 contract to the `fmi3_export::entry` (or `fmi2_export::entry`) function
            // that checks them.
            use ::fmi3_export::entry;
            use ::fmi3_export::libc::size_t;
            use ::fmi3_export::types::*;
            use ::fmi3_export::vars::Kind;
            use ::fmi2_export::entry as shared;
            use ::fmi2_export::instance::Instance;
            use ::fmi2_export::machine::allowed;
            type M = super::Fmi3Exported;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const ::fmi3_export::libc::c_char {
                c"3.0".as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                loggingOn: fmi3Boolean,
                nCategories: size_t,
                categories: *const fmi3String,
            ) -> fmi3Status {
                unsafe {
                    shared::set_debug_logging::<M>(c, "fmi3SetDebugLogging", loggingOn, nCategories, categories)
                }
                .into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                let _ = (instantiationToken, resourcePath, visible, loggingOn);
                unsafe {
                    entry::instantiate_other::<M>(
                        "fmi3InstantiateModelExchange",
                        instanceName,
                        instanceEnvironment,
                        logMessage,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                eventModeUsed: fmi3Boolean,
                earlyReturnAllowed: fmi3Boolean,
                requiredIntermediateVariables: *const fmi3ValueReference,
                nRequiredIntermediateVariables: size_t,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                intermediateUpdate: fmi3UnusedCallback,
            ) -> fmi3Instance {
                // No user interface to show; steps never return early, whether allowed or not.
                let _ = (visible, earlyReturnAllowed, requiredIntermediateVariables, intermediateUpdate);
                unsafe {
                    entry::instantiate_co_simulation::<M>(
                        instanceName,
                        instantiationToken,
                        resourcePath,
                        loggingOn,
                        eventModeUsed,
                        nRequiredIntermediateVariables,
                        instanceEnvironment,
                        logMessage,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                clockUpdate: fmi3UnusedCallback,
                lockPreemption: fmi3UnusedCallback,
                unlockPreemption: fmi3UnusedCallback,
            ) -> fmi3Instance {
                let _ = (instantiationToken, resourcePath, visible, loggingOn);
                let _ = (clockUpdate, lockPreemption, unlockPreemption);
                unsafe {
                    entry::instantiate_other::<M>(
                        "fmi3InstantiateScheduledExecution",
                        instanceName,
                        instanceEnvironment,
                        logMessage,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                unsafe { shared::free_instance::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                toleranceDefined: fmi3Boolean,
                tolerance: f64,
                startTime: f64,
                stopTimeDefined: fmi3Boolean,
                stopTime: f64,
            ) -> fmi3Status {
                entry::enter_initialization_mode::<M>(
                    c,
                    toleranceDefined.then_some(tolerance),
                    startTime,
                    stopTimeDefined.then_some(stopTime),
                )
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                unsafe {
                    shared::life_cycle(
                        c,
                        "fmi3ExitInitializationMode",
                        allowed::EXIT_INIT,
                        Instance::<M>::exit_initialization_mode,
                    )
                }
                .into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                unsafe {
                    shared::life_cycle(c, "fmi3Terminate", allowed::TERMINATE, Instance::<M>::terminate)
                }
                .into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                unsafe { shared::life_cycle(c, "fmi3Reset", allowed::RESET, Instance::<M>::reset) }
                    .into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                values: *mut f64,
                nValues: size_t,
            ) -> fmi3Status {
                unsafe { entry::get_float64::<M>(c, vr, nvr, values, nValues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                values: *mut fmi3Int32,
                nValues: size_t,
            ) -> fmi3Status {
                unsafe { entry::get_ints::<M, i32>(c, "fmi3GetInt32", Kind::Int32, vr, nvr, values, nValues, |v| v) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                values: *mut fmi3Boolean,
                nValues: size_t,
            ) -> fmi3Status {
                unsafe {
                    entry::get_ints::<M, bool>(c, "fmi3GetBoolean", Kind::Boolean, vr, nvr, values, nValues, |v| v != 0)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                values: *mut fmi3String,
                nValues: size_t,
            ) -> fmi3Status {
                unsafe { entry::get_string::<M>(c, vr, nvr, values, nValues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                valueSizes: *mut size_t,
                values: *mut fmi3Binary,
                nValues: size_t,
            ) -> fmi3Status {
                let _ = (vr, valueSizes, values, nValues);
                entry::no_such_type::<M>(c, "fmi3GetBinary", "Binary", nvr)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                values: *const f64,
                nValues: size_t,
            ) -> fmi3Status {
                unsafe {
                    entry::set_values::<M, f64, f64>(c, "fmi3SetFloat64", Kind::Float64, vr, nvr, values, nValues, |v| v, Instance::<M>::set_real)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                values: *const fmi3Int32,
                nValues: size_t,
            ) -> fmi3Status {
                unsafe {
                    entry::set_values::<M, i32, i32>(c, "fmi3SetInt32", Kind::Int32, vr, nvr, values, nValues, |v| v, Instance::<M>::set_integer)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                values: *const fmi3BooleanIn,
                nValues: size_t,
            ) -> fmi3Status {
                unsafe {
                    entry::set_values::<M, u8, bool>(c, "fmi3SetBoolean", Kind::Boolean, vr, nvr, values, nValues, |v| v != 0, Instance::<M>::set_boolean)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                values: *const fmi3String,
                nValues: size_t,
            ) -> fmi3Status {
                unsafe { entry::set_string::<M>(c, vr, nvr, values, nValues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                valueSizes: *const size_t,
                values: *const fmi3Binary,
                nValues: size_t,
            ) -> fmi3Status {
                let _ = (vr, valueSizes, values, nValues);
                entry::no_such_type::<M>(c, "fmi3SetBinary", "Binary", nvr)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { shared::get_fmu_state::<M>(c, "fmi3GetFMUState", FMUState) }.into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
                unsafe { shared::set_fmu_state::<M>(c, "fmi3SetFMUState", FMUState) }.into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { shared::free_fmu_state::<M>(c, "fmi3FreeFMUState", FMUState) }.into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                FMUState: fmi3FMUState,
                size: *mut size_t,
            ) -> fmi3Status {
                unsafe { shared::serialized_fmu_state_size::<M>(c, "fmi3SerializedFMUStateSize", FMUState, size) }
                    .into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                FMUState: fmi3FMUState,
                serializedState: *mut fmi3Byte,
                size: size_t,
            ) -> fmi3Status {
                unsafe {
                    shared::serialize_fmu_state::<M>(c, "fmi3SerializeFMUState", FMUState, serializedState as *mut _, size)
                }
                .into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                serializedState: *const fmi3Byte,
                size: size_t,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe {
                    shared::deserialize_fmu_state::<M>(c, "fmi3DeserializeFMUState", serializedState as *const _, size, FMUState)
                }
                .into()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: size_t,
                knowns: *const fmi3ValueReference,
                nKnowns: size_t,
                seed: *const f64,
                nSeed: size_t,
                sensitivity: *mut f64,
                nSensitivity: size_t,
            ) -> fmi3Status {
                unsafe {
                    entry::derivative::<M>(c, false, unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: size_t,
                knowns: *const fmi3ValueReference,
                nKnowns: size_t,
                seed: *const f64,
                nSeed: size_t,
                sensitivity: *mut f64,
                nSensitivity: size_t,
            ) -> fmi3Status {
                unsafe {
                    entry::derivative::<M>(c, true, unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: size_t,
                orders: *const fmi3Int32,
                values: *mut f64,
                nValues: size_t,
            ) -> fmi3Status {
                let _ = (vr, nvr, orders, values, nValues);
                entry::get_output_derivatives::<M>(c)
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                currentCommunicationPoint: f64,
                communicationStepSize: f64,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                eventHandlingNeeded: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                earlyReturn: *mut fmi3Boolean,
                lastSuccessfulTime: *mut f64,
            ) -> fmi3Status {
                let _ = noSetFMUStatePriorToCurrentPoint; // states are kept whatever the master promises
                unsafe {
                    entry::do_step::<M>(
                        c,
                        currentCommunicationPoint,
                        communicationStepSize,
                        eventHandlingNeeded,
                        terminateSimulation,
                        earlyReturn,
                        lastSuccessfulTime,
                    )
                }
            }

            ::fmi3_export::no_such_type! {
                M;
                Float32 f32, fmi3GetFloat32 fmi3SetFloat32;
                Int8 i8, fmi3GetInt8 fmi3SetInt8;
                UInt8 u8, fmi3GetUInt8 fmi3SetUInt8;
                Int16 i16, fmi3GetInt16 fmi3SetInt16;
                UInt16 u16, fmi3GetUInt16 fmi3SetUInt16;
                UInt32 u32, fmi3GetUInt32 fmi3SetUInt32;
                Int64 i64, fmi3GetInt64 fmi3SetInt64;
                UInt64 u64, fmi3GetUInt64 fmi3SetUInt64;
            }

            ::fmi3_export::not_provided! {
                M, "this FMU has no Event Mode (hasEventMode = false)";
                fmi3EnterEventMode();
                fmi3UpdateDiscreteStates(
                    discreteStatesNeedUpdate: *mut bool,
                    terminateSimulation: *mut bool,
                    nominalsOfContinuousStatesChanged: *mut bool,
                    valuesOfContinuousStatesChanged: *mut bool,
                    nextEventTimeDefined: *mut bool,
                    nextEventTime: *mut f64
                );
            }
            ::fmi3_export::not_provided! {
                M, "this FMU has no Event Mode (hasEventMode = false): it is in Step Mode from fmi3ExitInitializationMode on";
                fmi3EnterStepMode();
            }
            ::fmi3_export::not_provided! {
                M, "providesEvaluateDiscreteStates = false";
                fmi3EvaluateDiscreteStates();
            }
            ::fmi3_export::not_provided! {
                M, "this FMU has no structural parameters";
                fmi3EnterConfigurationMode();
                fmi3ExitConfigurationMode();
            }
            ::fmi3_export::not_provided! {
                M, "providesPerElementDependencies = false (the dependencies are in modelDescription.xml)";
                fmi3GetNumberOfVariableDependencies(vr: fmi3ValueReference, nDependencies: *mut size_t);
                fmi3GetVariableDependencies(
                    dependent: fmi3ValueReference,
                    elementIndicesOfDependent: *mut size_t,
                    independents: *mut fmi3ValueReference,
                    elementIndicesOfIndependents: *mut size_t,
                    dependencyKinds: *mut fmi3Enum,
                    nDependencies: size_t
                );
            }
            ::fmi3_export::not_provided! {
                M, "this FMU has no clocks";
                fmi3GetClock(vr: *const fmi3ValueReference, nvr: size_t, values: *mut fmi3Clock);
                fmi3SetClock(vr: *const fmi3ValueReference, nvr: size_t, values: *const fmi3Clock);
                fmi3GetIntervalDecimal(
                    vr: *const fmi3ValueReference,
                    nvr: size_t,
                    intervals: *mut f64,
                    qualifiers: *mut fmi3Enum
                );
                fmi3GetIntervalFraction(
                    vr: *const fmi3ValueReference,
                    nvr: size_t,
                    counters: *mut u64,
                    resolutions: *mut u64,
                    qualifiers: *mut fmi3Enum
                );
                fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: size_t, shifts: *mut f64);
                fmi3GetShiftFraction(
                    vr: *const fmi3ValueReference,
                    nvr: size_t,
                    counters: *mut u64,
                    resolutions: *mut u64
                );
                fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: size_t, intervals: *const f64);
                fmi3SetIntervalFraction(
                    vr: *const fmi3ValueReference,
                    nvr: size_t,
                    counters: *const u64,
                    resolutions: *const u64
                );
                fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: size_t, shifts: *const f64);
                fmi3SetShiftFraction(
                    vr: *const fmi3ValueReference,
                    nvr: size_t,
                    counters: *const u64,
                    resolutions: *const u64
                );
            }
            ::fmi3_export::not_provided! {
                M, "this FMU implements Co-Simulation, not Scheduled Execution";
                fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: f64);
            }
            ::fmi3_export::not_provided! {
                M, "this FMU implements Co-Simulation, not Model Exchange";
                fmi3EnterContinuousTimeMode();
                fmi3CompletedIntegratorStep(
                    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                    enterEventMode: *mut bool,
                    terminateSimulation: *mut bool
                );
                fmi3SetTime(time: f64);
                fmi3SetContinuousStates(continuousStates: *const f64, nContinuousStates: size_t);
                fmi3GetContinuousStateDerivatives(derivatives: *mut f64, nContinuousStates: size_t);
                fmi3GetEventIndicators(eventIndicators: *mut f64, nEventIndicators: size_t);
                fmi3GetContinuousStates(continuousStates: *mut f64, nContinuousStates: size_t);
                fmi3GetNominalsOfContinuousStates(nominals: *mut f64, nContinuousStates: size_t);
                fmi3GetNumberOfEventIndicators(nEventIndicators: *mut size_t);
                fmi3GetNumberOfContinuousStates(nContinuousStates: *mut size_t);
            }
        }
        pub use fmi3_entry_points::*;
    };
}
