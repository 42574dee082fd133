//! HypersonicAutopilot: the hypersonic vehicle's SAS/autopilot control law (`autopilot_law`,
//! the same code the vehicle runs with `sas_enabled = true`) as an FMI 2.0 and FMI 3.0
//! Co-Simulation FMU, to close the loop around the vehicle FMU run with `sas_enabled = false`.
//!
//! * [`instance`]: the instance and its `fmi2_export::model::Model` implementation (safe Rust);
//! * `ffi`: the C entry points of `fmi2_export::export_fmi2!` and `fmi3_export::export_fmi3!`
//!   over it (the only `unsafe`, in the export crates).
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

mod ffi;
pub mod instance;
pub mod variables;

#[cfg(test)]
mod tests;
