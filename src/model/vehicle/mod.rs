//! The one vehicle the FMU simulates: the subsystems wired in a fixed order inside the
//! derivative evaluation, the slow submodels stepped at their own rates, and the records
//! exchanged with the FMU layer (generated from modelDescription.xml by build.rs).

pub use autopilot_law as autopilot;
pub mod actuation;
pub mod control;
pub mod coupling;
pub mod disturbances;
pub mod integrator;
pub mod layout;
pub mod linearize;
pub mod options;
pub mod outputs;
pub mod plant;
pub mod records;
mod simulation;
pub mod slow_state;
pub mod state;
pub mod trim;

pub use integrator::StepFailure;
pub use linearize::Linearization;
pub use simulation::{EventLevel, Simulation, WALL_TOL_K};
pub use state::{StateFields, Words};

pub use records::{default_scenario, Inputs, Outputs, Scenario, Tunables};
