//! The FMI 2.0 Co-Simulation entry points of the autopilot: `fmi2_export::export_fmi2!`'s 34
//! functions (pointer and call-sequence checks, `catch_unwind`), each into a safe method of
//! [`Instance`] through its [`Model`] implementation below.

use crate::instance::{Instance, INSTANCE_MAGIC};
use crate::variables::{GUID, LOG_CATEGORIES};
use fmi2_export::logger::Logger;
use fmi2_export::model::Model;
use fmi2_export::types::fmi2Status::{self, *};
use fmi2_export::types::{fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2Terminated};
use libc::c_char;

fmi2_export::component!(Instance, INSTANCE_MAGIC);
fmi2_export::export_fmi2!(Instance);

impl Model for Instance {
    const GUID: &'static str = GUID;
    const LOG_CATEGORIES: &'static [&'static str] = LOG_CATEGORIES;
    /// The autopilot reads no resources.
    type Setup = ();

    fn prepare(_resources: Option<&str>, _logger: &Logger) -> Result<(), String> {
        Ok(())
    }
    fn new(logger: Logger, (): ()) -> Self {
        Instance::new(logger)
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        Instance::set_debug_logging(self, on, categories)
    }
    /// The tolerance is not used: the law is algebraic and its integrators exact over a step.
    fn setup_experiment(&mut self, _tol: Option<f64>, start: f64, stop: Option<f64>) -> fmi2Status {
        Instance::setup_experiment(self, start, stop)
    }
    fn enter_initialization_mode(&mut self) -> fmi2Status {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> fmi2Status {
        Instance::exit_initialization_mode(self)
    }
    fn terminate(&mut self) -> fmi2Status {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> fmi2Status {
        Instance::reset(self)
    }
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        Instance::get_real(self, vrs, out)
    }
    fn get_integer(&mut self, vrs: &[u32], _out: &mut [i32]) -> fmi2Status {
        self.no_such_type("fmi2GetInteger", vrs)
    }
    fn get_boolean(&mut self, vrs: &[u32], _out: &mut [i32]) -> fmi2Status {
        self.no_such_type("fmi2GetBoolean", vrs)
    }
    fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const c_char>, fmi2Status> {
        match self.no_such_type("fmi2GetString", vrs) {
            fmi2OK => Ok(Vec::new()),
            s => Err(s),
        }
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        Instance::set_real(self, vrs, values)
    }
    fn set_integer(&mut self, vrs: &[u32], _values: &[i32]) -> fmi2Status {
        self.no_such_type("fmi2SetInteger", vrs)
    }
    fn set_boolean(&mut self, vrs: &[u32], _values: &[bool]) -> fmi2Status {
        self.no_such_type("fmi2SetBoolean", vrs)
    }
    fn set_string(&mut self, vrs: &[u32], _values: &[String]) -> fmi2Status {
        self.no_such_type("fmi2SetString", vrs)
    }
    fn save_state(&self) -> Result<Vec<u8>, String> {
        Ok(self.save())
    }
    fn restore_state(&mut self, bytes: &[u8]) -> fmi2Status {
        match self.restore(bytes) {
            Ok(()) => fmi2OK,
            Err(e) => {
                self.logger
                    .error(&format!("fmi2SetFMUstate: FMU state rejected: {e}"));
                fmi2Error
            }
        }
    }
    /// Checked by restoring into a scratch instance, so a bad buffer never becomes a state.
    fn check_state(bytes: &[u8]) -> Result<(), String> {
        Instance::new(Logger::none("scratch", LOG_CATEGORIES)).restore(bytes)
    }
    fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        Instance::do_step(self, t, h)
    }

    // The status queries: only fmi2DoStepStatus, fmi2LastSuccessfulTime (Real) and
    // fmi2Terminated (Boolean) mean anything for a synchronous FMU that never terminates itself.
    fn status(&self, kind: i32) -> Result<fmi2Status, fmi2Status> {
        self.status_of(
            "fmi2GetStatus",
            (kind == fmi2DoStepStatus).then_some(fmi2OK),
        )
    }
    fn real_status(&self, kind: i32) -> Result<f64, fmi2Status> {
        self.status_of(
            "fmi2GetRealStatus",
            (kind == fmi2LastSuccessfulTime).then(|| self.time()),
        )
    }
    fn integer_status(&self, _kind: i32) -> Result<i32, fmi2Status> {
        self.status_of("fmi2GetIntegerStatus", None)
    }
    fn boolean_status(&self, kind: i32) -> Result<bool, fmi2Status> {
        self.status_of(
            "fmi2GetBooleanStatus",
            (kind == fmi2Terminated).then_some(false),
        )
    }
    fn string_status(&self, _kind: i32) -> Result<*const c_char, fmi2Status> {
        self.status_of("fmi2GetStringStatus", None)
    }
}

impl Instance {
    /// A status value, or fmi2Discard (logged) when the kind has none for this type.
    fn status_of<T>(&self, func: &str, value: Option<T>) -> Result<T, fmi2Status> {
        value.ok_or_else(|| {
            self.logger.error(&format!(
                "{func}: this status kind is not defined for this type"
            ));
            fmi2Discard
        })
    }
}
