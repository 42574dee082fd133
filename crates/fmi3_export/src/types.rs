//! The C types of the FMI 3.0 ABI (fmi3PlatformTypes.h, fmi3FunctionTypes.h; Modelica
//! Association, "Functional Mock-up Interface Specification", version 3.0, 2022), written as our
//! own Rust declarations. Booleans the importer passes in arrays are read as bytes (any non-zero
//! byte is true), never as Rust `bool`.

#![allow(non_camel_case_types)]

use fmi2_export::types::fmi2Status;
use libc::{c_char, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float64 = f64;
pub type fmi3Int32 = i32;
/// fmi3Boolean as the importer passes it by value or we write it (C `bool`).
pub type fmi3Boolean = bool;
/// fmi3Boolean as read from an importer's array.
pub type fmi3BooleanIn = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
/// An fmi3Binary value (a pointer to bytes).
pub type fmi3Binary = *const u8;
/// An fmi3Clock value (C `bool`).
pub type fmi3Clock = bool;
/// fmi3DependencyKind, fmi3IntervalQualifier: C enums, only ever written by us.
pub type fmi3Enum = libc::c_int;

/// fmi3LogMessageCallback.
pub type fmi3LogMessageCallback = fmi2_export::logger::Fmi3LogMessage;
/// Any other callback the importer passes (fmi3IntermediateUpdateCallback,
/// fmi3ClockUpdateCallback, the preemption locks): never called by this FMU.
pub type fmi3UnusedCallback = Option<unsafe extern "C" fn()>;

/// fmi3Status, returned by every function.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[allow(clippy::enum_variant_names)] // the names of the standard
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

impl From<fmi2Status> for fmi3Status {
    /// The same values; fmi2Pending, which no synchronous FMU returns, has none and is an error.
    fn from(s: fmi2Status) -> Self {
        match s {
            fmi2Status::fmi2OK => fmi3Status::fmi3OK,
            fmi2Status::fmi2Warning => fmi3Status::fmi3Warning,
            fmi2Status::fmi2Discard => fmi3Status::fmi3Discard,
            fmi2Status::fmi2Error | fmi2Status::fmi2Pending => fmi3Status::fmi3Error,
            fmi2Status::fmi2Fatal => fmi3Status::fmi3Fatal,
        }
    }
}
