//! What an FMU instance provides to the shared entry points ([`crate::entry`],
//! [`crate::export_fmi2!`]): the bodies of the FMI 2.0 Co-Simulation functions as safe methods.
//! The entry points check the pointers, the call sequence (the call table of [`crate::machine`])
//! and turn C arrays into slices; a method sees only checked Rust values and logs its own errors.

use crate::boundary::Component;
use crate::logger::Logger;
use crate::types::fmi2Status::{self, *};
use libc::c_char;

/// An FMI 2.0 Co-Simulation model instance. Each method is the body of the FMI function of the
/// same name; its status is returned to the importer as it is.
pub trait Model: Component + Sized {
    /// The `guid` of modelDescription.xml: fmi2Instantiate refuses any other.
    const GUID: &'static str;
    /// The names of modelDescription.xml's `<LogCategories>`.
    const LOG_CATEGORIES: &'static [&'static str];
    /// What [`Model::prepare`] reads for [`Model::new`] (files of the resources, say).
    type Setup;

    /// The instance's part of fmi2Instantiate after the checks of its arguments: reads what it
    /// needs at the resource location (None when the importer gave none or an empty one).
    fn prepare(resources: Option<&str>, logger: &Logger) -> Result<Self::Setup, String>;
    /// The new instance, in the mode `Instantiated`.
    fn new(logger: Logger, setup: Self::Setup) -> Self;

    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status;
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> fmi2Status;
    fn enter_initialization_mode(&mut self) -> fmi2Status;
    fn exit_initialization_mode(&mut self) -> fmi2Status;
    fn terminate(&mut self) -> fmi2Status;
    fn reset(&mut self) -> fmi2Status;

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status;
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status;
    /// `out` takes fmi2Boolean values (fmi2True, fmi2False).
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status;
    /// Pointers that stay valid until the next call on this instance.
    fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const c_char>, fmi2Status>;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status;
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> fmi2Status;
    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> fmi2Status;

    /// The serialized state (fmi2GetFMUstate keeps it as bytes).
    fn save_state(&self) -> Result<Vec<u8>, String>;
    /// Restores a state of [`Model::save_state`]; a refused state changes nothing.
    fn restore_state(&mut self, bytes: &[u8]) -> fmi2Status;
    /// Whether `bytes` can be a state of this FMU (fmi2DeSerializeFMUstate), without an instance
    /// changing.
    fn check_state(bytes: &[u8]) -> Result<(), String>;

    /// fmi2GetDirectionalDerivative; by default not provided (providesDirectionalDerivative =
    /// false).
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> fmi2Status {
        let _ = (unknowns, knowns, dv_known, dv_unknown);
        self.logger().error(
            "fmi2GetDirectionalDerivative is not provided (providesDirectionalDerivative = false)",
        );
        fmi2Error
    }

    fn do_step(&mut self, t: f64, h: f64) -> fmi2Status;

    fn status(&self, kind: i32) -> Result<fmi2Status, fmi2Status>;
    fn real_status(&self, kind: i32) -> Result<f64, fmi2Status>;
    fn integer_status(&self, kind: i32) -> Result<i32, fmi2Status>;
    fn boolean_status(&self, kind: i32) -> Result<bool, fmi2Status>;
    fn string_status(&self, kind: i32) -> Result<*const c_char, fmi2Status>;
}
