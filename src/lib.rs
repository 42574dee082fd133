//! Flexible air-breathing hypersonic vehicle model (the AFRL generic scramjet vehicle) with an
//! FMI 2.0 and an FMI 3.0 Co-Simulation interface.
//!
//! * [`model`] holds the physics: pure Rust, no FFI, no I/O.
//! * [`numerics`] holds the integrators, which know nothing of the vehicle.
//! * `fmi2` (private) holds the FMI 2.0 C entry points (`fmi2_export::export_fmi2!`'s, the only
//!   `unsafe`) and the model behind them;
//! * `fmi3` (private) the FMI 3.0 ones over the same model (`fmi3_export::export_fmi3!`'s): one
//!   library serves both standards.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

#[doc(hidden)]
pub mod fmi2;
#[doc(hidden)]
pub mod fmi3;
pub mod model;
pub mod numerics;
