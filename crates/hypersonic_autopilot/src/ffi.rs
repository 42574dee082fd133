//! The FMI 2.0 and FMI 3.0 Co-Simulation entry points of the autopilot:
//! `fmi2_export::export_fmi2!`'s 34 functions and `fmi3_export::export_fmi3!`'s (pointer and
//! call-sequence checks, `catch_unwind`), each into a safe method of the shared face
//! `fmi2_export::instance::Instance` over [`Autopilot`] (in [`crate::instance`]); the FMI 3.0
//! value references through the table generated from modelDescription.xml.

use crate::instance::Autopilot;
use fmi3_export::vars::{Kind, Var3};

include!(concat!(env!("OUT_DIR"), "/fmi3_variables.rs"));

impl fmi3_export::model::Fmi3Model for Autopilot {
    const VARS: &'static [Var3] = &FMI3_VARS;
}

fmi2_export::export_fmi2!(Autopilot);
fmi3_export::export_fmi3!(Autopilot);
