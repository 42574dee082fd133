#![deny(unsafe_op_in_unsafe_fn)]
//! FMI 2.0 Co-Simulation entry points of the vehicle: the 34 `extern "C"` functions are
//! `fmi2_export::export_fmi2!`'s (pointer and call-sequence checks, `catch_unwind`), each into
//! a safe method of [`instance::Instance`] through its [`Model`] implementation below.

mod boundary;
mod directional;
mod instance;
mod state_io;
pub(crate) mod variables;

use fmi2_export::logger::Logger;
use fmi2_export::model::Model;
use fmi2_export::{resources, types, uri};
use instance::Instance;
use libc::c_char;
use std::path::PathBuf;
pub use types::*;

fmi2_export::export_fmi2!(Instance);

impl Model for Instance {
    const GUID: &'static str = variables::GUID;
    const LOG_CATEGORIES: &'static [&'static str] = &variables::LOG_CATEGORIES;
    /// The resources directory (None: none given) and the vehicle configuration's text and
    /// parsed document.
    type Setup = (Option<PathBuf>, String, serde_json::Value);

    /// Reads the vehicle configuration: `resources/<vehicle_config>` (checked by parsing it),
    /// or the one built into the library when no resource location is given.
    fn prepare(resources: Option<&str>, logger: &Logger) -> Result<Self::Setup, String> {
        let config_name = variables::STRING_START[variables::string::VEHICLE_CONFIG];
        match resources {
            None => {
                logger.event(
                    "no resource location given: using the vehicle configuration built into the library",
                );
                let text = crate::model::config::DEFAULT_VEHICLE_JSON;
                let doc = crate::model::config::parse(text).map_err(|e| e.to_string())?;
                Ok((None, text.to_string(), doc))
            }
            Some(loc) => {
                let dir = uri::resource_dir(loc)?;
                let text = resources::read_text(&dir, config_name)?;
                let doc = crate::model::config::parse(&text)
                    .map_err(|e| format!("{}: {e}", dir.join(config_name).display()))?;
                Ok((Some(dir), text, doc))
            }
        }
    }

    fn new(logger: Logger, (dir, config, doc): Self::Setup) -> Self {
        Instance::new(logger, dir, config, doc)
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        Instance::set_debug_logging(self, on, categories)
    }
    fn setup_experiment(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> fmi2Status {
        Instance::setup_experiment(self, tol, start, stop)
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
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        Instance::get_integer(self, vrs, out)
    }
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        Instance::get_boolean(self, vrs, out)
    }
    fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const c_char>, fmi2Status> {
        Instance::get_string(self, vrs)
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        Instance::set_real(self, vrs, values)
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        Instance::set_integer(self, vrs, values)
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> fmi2Status {
        Instance::set_boolean(self, vrs, values)
    }
    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> fmi2Status {
        Instance::set_string(self, vrs, values)
    }
    fn save_state(&self) -> Result<Vec<u8>, String> {
        Instance::save_state(self)
    }
    fn restore_state(&mut self, bytes: &[u8]) -> fmi2Status {
        Instance::restore_state(self, bytes)
    }
    /// The envelope only (format, GUID, checksum): the contents are checked when restored.
    fn check_state(bytes: &[u8]) -> Result<(), String> {
        state_io::open(bytes, variables::GUID).map(|_| ())
    }
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> fmi2Status {
        Instance::directional_derivative(self, unknowns, knowns, dv_known, dv_unknown)
    }
    fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        Instance::do_step(self, t, h)
    }
    fn status(&self, kind: i32) -> Result<fmi2Status, fmi2Status> {
        Instance::status(self, kind)
    }
    fn real_status(&self, kind: i32) -> Result<f64, fmi2Status> {
        Instance::real_status(self, kind)
    }
    fn integer_status(&self, kind: i32) -> Result<i32, fmi2Status> {
        Instance::integer_status(self, kind)
    }
    fn boolean_status(&self, kind: i32) -> Result<bool, fmi2Status> {
        Instance::boolean_status(self, kind)
    }
    fn string_status(&self, kind: i32) -> Result<*const c_char, fmi2Status> {
        Instance::string_status(self, kind)
    }
}
