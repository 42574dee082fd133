//! Helpers shared by the integration tests (and, through `#[path]`, by the benchmarks).
pub mod fmu;
pub mod fmu3;
pub mod published;
pub mod rng;
pub mod state_mutation;
