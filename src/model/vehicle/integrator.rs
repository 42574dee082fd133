//! The vehicle's integrator: the method the scenario chose ([`Integrator`]) applied to the fast
//! state through the integrators of [`crate::numerics`], and when the exponential steps'
//! linear part is refreshed for a changed flight condition.

use crate::model::dynamics::rigid_index;
use crate::model::error::ModelError;
use crate::numerics::stepping::{self, Ladder};
use crate::numerics::RightHandSide;

pub use super::options::Integrator;
pub use crate::numerics::stepping::{OdeState as FastState, Work as IntegratorWork};
pub use crate::numerics::stepping::{ADAPTIVE_MIN_STEP_S, EVENT_TIME_REL_TOL};

/// A step that could not be completed: the state is left at the last good sub-step.
pub type StepFailure = stepping::StepFailure<ModelError>;

/// Relative airspeed change after which the exponential steps' linear part is refreshed.
pub const REFRESH_AIRSPEED_REL: f64 = 0.01;
/// Altitude change (m) after which the exponential steps' linear part is refreshed.
pub const REFRESH_ALTITUDE_M: f64 = 500.0;

/// Whether the flight condition at `x` has drifted from the one at `x_ref` (airspeed by
/// [`REFRESH_AIRSPEED_REL`], altitude by [`REFRESH_ALTITUDE_M`]) so far that the Jacobian taken
/// there should be taken again.
pub fn flight_condition_drifted(x: &[f64], x_ref: &[f64]) -> bool {
    let (v, v0) = (x[rigid_index::V], x_ref[rigid_index::V]);
    let (h, h0) = (x[rigid_index::H], x_ref[rigid_index::H]);
    (v - v0).abs() > REFRESH_AIRSPEED_REL * v0.abs() || (h - h0).abs() > REFRESH_ALTITUDE_M
}

impl Integrator {
    /// Integrates `s` from `s.t_s` to `t_b` with steps no longer than `h_max_s`. `first` is
    /// dx/dt at the start when the caller already has it.
    pub fn advance<R: RightHandSide<Error = ModelError>>(
        &self,
        h_max_s: f64,
        t_b: f64,
        s: &mut FastState,
        first: Option<&[f64]>,
        work: &mut IntegratorWork,
        f: &mut R,
    ) -> Result<(), StepFailure> {
        if t_b - s.t_s <= 0.0 {
            return Ok(());
        }
        match *self {
            Integrator::Fixed(method) => {
                stepping::runge_kutta_steps(method, h_max_s, t_b, s, first, work, f)
            }
            Integrator::DormandPrince45 { tolerance } => {
                stepping::dormand_prince_steps(tolerance, h_max_s, t_b, s, work, f)
            }
            Integrator::Exponential => stepping::exponential_steps(h_max_s, t_b, s, first, work, f),
            Integrator::AdaptiveExponential {
                tolerance,
                max_step_s,
            } => {
                let ladder = Ladder::new(h_max_s, max_step_s);
                stepping::adaptive_exponential_steps(tolerance, ladder, t_b, s, first, work, f)
            }
        }
    }
}
