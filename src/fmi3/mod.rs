//! FMI 3.0 Co-Simulation entry points of the vehicle: `fmi3_export::export_fmi3!`'s functions
//! over the same model as FMI 2.0's ([`crate::fmi2`]), through the FMI 3.0 value-reference
//! table that build.rs generates from modelDescription.xml (`fmi_vars::fmi3`).

use crate::fmi2::instance::Vehicle;
use fmi3_export::vars::{Kind, Var3};

include!(concat!(env!("OUT_DIR"), "/fmi3_variables.rs"));

impl fmi3_export::model::Fmi3Model for Vehicle {
    const VARS: &'static [Var3] = &FMI3_VARS;
}

fmi3_export::export_fmi3!(Vehicle);
