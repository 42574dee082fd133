//! What an FMU provides to the shared FMI 2.0 face ([`crate::instance::Instance`]): its model
//! only, the values, the step and the fields of its state, as each FMI Reference FMU provides
//! only its `model.c`. The face keeps the state machine, the experiment's clock
//! ([`crate::policy`]), the status queries and the FMU-state boxes; the entry points
//! ([`crate::entry`]) check pointers and the call sequence and turn C arrays into slices. A
//! method sees only checked Rust values and logs its own errors.

use crate::logger::Logger;
use crate::machine::Mode;
use crate::policy::Clock;
use crate::types::fmi2Status::{self, *};
use libc::c_char;

/// Where the instance stands: the mode of the state machine and the experiment's clock, as the
/// face keeps them (read by the model; saved and restored with its state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phase {
    pub mode: Mode,
    pub clock: Clock,
}

/// Why a communication step did not complete.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The step was refused before it began (fmi2Error): nothing changed.
    Refused(String),
    /// The model left its envelope at `t_last_good` s, the end of its last good sub-step
    /// (fmi2Discard): the simulation cannot continue (fmi2Terminated).
    Stopped { t_last_good: f64, reason: String },
}

/// An FMI 2.0 Co-Simulation model. Statuses are returned to the importer as they are.
pub trait Model: Sized {
    /// The `guid` of modelDescription.xml: fmi2Instantiate refuses any other.
    const GUID: &'static str;
    /// The names of modelDescription.xml's `<LogCategories>`.
    const LOG_CATEGORIES: &'static [&'static str];
    /// The tag of this FMU's instances (catches a foreign `fmi2Component`).
    const MAGIC: u64;
    /// What [`Model::prepare`] reads for [`Model::new`] (files of the resources, say).
    type Setup;

    /// The model's part of fmi2Instantiate after the checks of its arguments: reads what it
    /// needs at the resource location (None when the importer gave none or an empty one).
    fn prepare(resources: Option<&str>, logger: &Logger) -> Result<Self::Setup, String>;
    /// The new model, its values at their start values.
    fn new(logger: Logger, setup: Self::Setup) -> Self;
    fn logger(&self) -> &Logger;
    fn logger_mut(&mut self) -> &mut Logger;

    /// fmi2EnterInitializationMode: parameters may change until the exit.
    fn enter_initialization(&mut self) {}
    /// fmi2ExitInitializationMode: the model ready to step from `clock.start`.
    fn exit_initialization(&mut self, clock: &Clock) -> fmi2Status;
    /// fmi2Reset: every value back to its start value, as instantiated.
    fn reset(&mut self);

    // The getters and setters (and the directional derivative) are told `func`, the C function
    // the importer called (fmi2GetReal, fmi3GetFloat64, ...): it starts their messages.
    fn get_real(&mut self, at: &Phase, func: &str, vrs: &[u32], out: &mut [f64]) -> fmi2Status;
    fn get_integer(&mut self, at: &Phase, func: &str, vrs: &[u32], out: &mut [i32]) -> fmi2Status;
    /// `out` takes fmi2Boolean values (fmi2True, fmi2False).
    fn get_boolean(&mut self, at: &Phase, func: &str, vrs: &[u32], out: &mut [i32]) -> fmi2Status;
    /// Pointers that stay valid until the next call on this instance.
    fn get_string(
        &mut self,
        at: &Phase,
        func: &str,
        vrs: &[u32],
    ) -> Result<Vec<*const c_char>, fmi2Status>;
    fn set_real(&mut self, at: &Phase, func: &str, vrs: &[u32], values: &[f64]) -> fmi2Status;
    fn set_integer(&mut self, at: &Phase, func: &str, vrs: &[u32], values: &[i32]) -> fmi2Status;
    fn set_boolean(&mut self, at: &Phase, func: &str, vrs: &[u32], values: &[bool]) -> fmi2Status;
    fn set_string(&mut self, at: &Phase, func: &str, vrs: &[u32], values: &[String]) -> fmi2Status;

    /// One communication step from `t_c` by `h` s, the time checks already passed.
    fn do_step(&mut self, t_c: f64, h: f64) -> Result<(), StepError>;

    /// The serialized state, `at` included (fmi2GetFMUstate keeps it as bytes).
    fn save_state(&self, at: &Phase) -> Result<Vec<u8>, String>;
    /// Restores a state of [`Model::save_state`] and returns its phase (its mode checked by
    /// [`crate::machine::restorable_mode`]); a refused state changes nothing.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<Phase, String>;
    /// Whether `bytes` can be a state of this FMU (fmi2DeSerializeFMUstate), without an instance
    /// changing.
    fn check_state(bytes: &[u8]) -> Result<(), String>;

    /// fmi2GetDirectionalDerivative; by default not provided (providesDirectionalDerivative =
    /// false).
    fn directional_derivative(
        &mut self,
        at: &Phase,
        func: &str,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> fmi2Status {
        let _ = (at, unknowns, knowns, dv_known, dv_unknown);
        self.logger().error(&format!(
            "{func} is not provided (providesDirectionalDerivative = false)"
        ));
        fmi2Error
    }
}
