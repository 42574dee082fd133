#![deny(unsafe_op_in_unsafe_fn)]
//! FMI 2.0 Co-Simulation entry points of the vehicle: the 34 `extern "C"` functions are
//! `fmi2_export::export_fmi2!`'s (pointer and call-sequence checks, `catch_unwind`), each into
//! a safe method of the shared face `fmi2_export::instance::Instance` over the model
//! [`instance::Vehicle`].

mod config_source;
mod directional;
pub(crate) mod instance;
mod state_io;
pub(crate) mod variables;

use fmi2_export::types;
use instance::Vehicle;
pub use types::*;

fmi2_export::export_fmi2!(Vehicle);
