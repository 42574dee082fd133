//! The FMI 2.0 Co-Simulation entry points of the autopilot: `fmi2_export::export_fmi2!`'s 34
//! functions (pointer and call-sequence checks, `catch_unwind`), each into a safe method of
//! [`Instance`]'s `fmi2_export::model::Model` implementation (in [`crate::instance`]).

use crate::instance::{Instance, INSTANCE_MAGIC};

fmi2_export::component!(Instance, INSTANCE_MAGIC);
fmi2_export::export_fmi2!(Instance);
