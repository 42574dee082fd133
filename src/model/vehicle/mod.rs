//! The one vehicle the FMU simulates: the subsystems wired in a fixed order inside the
//! derivative evaluation, the slow submodels stepped at their own rates, and the records
//! exchanged with the FMU layer (generated from modelDescription.xml by build.rs).

pub use autopilot_law as autopilot;
pub mod actuation;
pub mod control;
pub mod coupling;
pub mod disturbances;
pub mod exponential;
pub mod integrator;
pub mod linearize;
pub mod options;
pub mod outputs;
pub mod plant;
mod simulation;
pub mod state;
pub mod trim;

pub use integrator::StepFailure;
pub use linearize::Linearization;
pub use simulation::{EventLevel, Simulation, WALL_TOL_K};
pub use state::{StateFields, Words};

/// The plain records of the FMU interface: `Scenario` (parameters), `Inputs`, `Outputs` (outputs
/// and calculated parameters) and `Tunables`, whose field names are the variable names of
/// modelDescription.xml (`name_N` is element N-1 of the array `name`), and `default_scenario()`.
mod records {
    include!(concat!(env!("OUT_DIR"), "/records.rs"));
}
pub use records::{default_scenario, Inputs, Outputs, Scenario, Tunables};
