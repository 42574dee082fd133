//! Flexible air-breathing hypersonic vehicle model (the AFRL generic scramjet vehicle) with an
//! FMI 2.0 Co-Simulation interface.
//!
//! * [`model`] holds the physics: pure Rust, no FFI, no I/O.
//! * [`numerics`] holds the integrators, which know nothing of the vehicle.
//! * `fmi2` (private) holds the C entry points (`fmi2_export::export_fmi2!`'s, the only `unsafe`).
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

#[doc(hidden)]
pub mod fmi2;
pub mod model;
pub mod numerics;
