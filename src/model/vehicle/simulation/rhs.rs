//! The right-hand side of the simulation: the control law, the disturbances, the actuators and
//! the vehicle's derivative evaluation in one function of (t, x), and the form in which the
//! integrators call it.

use super::super::actuation::Actuation;
use super::super::control::{Applied, ControlLaw, SAT_FUEL};
use super::super::disturbances::Disturbances;
use super::super::integrator::flight_condition_drifted;
use super::super::options::Options;
use super::super::plant::{Detail, Scratch, Vehicle};
use super::super::records::Inputs;
use super::super::slow_state::SlowState;
use crate::model::dynamics::RIGID_STATES;
use crate::model::error::{ModelError, ModelResult};
use crate::numerics::RightHandSide;

/// The full right-hand side: the control law, the vehicle, the autopilot's integrator rates
/// and the hold of the flight condition.
pub(super) struct Rhs<'a> {
    pub(super) vehicle: &'a Vehicle,
    pub(super) law: &'a ControlLaw,
    pub(super) slow: &'a SlowState,
    pub(super) inputs: &'a Inputs,
    pub(super) options: &'a Options,
    pub(super) air: &'a Disturbances,
    pub(super) actuation: Option<&'a Actuation>,
}

impl Rhs<'_> {
    pub(super) fn eval(
        &self,
        t_s: f64,
        x: &[f64],
        dx: &mut [f64],
        scratch: &mut Scratch,
    ) -> ModelResult<(Detail, Applied)> {
        let mut applied = self.law.apply(x, self.inputs, self.options.autopilot);
        self.air.apply(t_s, &mut applied.controls)?;
        let l = &self.vehicle.layout;
        let actuators = self.actuation.zip(l.actuator()).map(|(a, r)| {
            let (controls, d, limited) = a.act(&x[r.clone()], &applied.controls);
            applied.controls = controls;
            if applied.saturated & SAT_FUEL != 0 {
                applied.controls.equivalence_ratio = 0.0; // the engine is out
            }
            applied.actuator_limited = limited;
            (r, d)
        });
        let detail = self
            .vehicle
            .derivatives(self.slow, t_s, x, &applied.controls, dx, scratch)?;
        if let Some((r, d)) = actuators {
            dx[r].copy_from_slice(&d);
        }
        if self.options.hold_flight_condition {
            dx[..RIGID_STATES].fill(0.0);
        }
        dx[l.v_integral()] = applied.integrator_rates[0];
        dx[l.h_integral()] = applied.integrator_rates[1];
        Ok((detail, applied))
    }
}

/// The right-hand side with its scratch, as the integrators call it.
pub(super) struct Derivative<'r, 'a> {
    pub(super) rhs: &'r Rhs<'a>,
    pub(super) scratch: &'r mut Scratch,
}

impl RightHandSide for Derivative<'_, '_> {
    type Error = ModelError;

    fn derivative(&mut self, t_s: f64, x: &[f64], dx: &mut [f64]) -> ModelResult<()> {
        self.rhs.eval(t_s, x, dx, self.scratch).map(|_| ())
    }

    fn linearization_drifted(&self, x: &[f64], x_ref: &[f64]) -> bool {
        flight_condition_drifted(x, x_ref)
    }
}

/// The right-hand side of `sim` with `inputs` (a macro, so that the borrows stay on the fields
/// and the workspace can be borrowed mutably beside it).
macro_rules! rhs {
    ($sim:expr, $inputs:expr) => {
        Rhs {
            vehicle: &$sim.vehicle,
            law: &$sim.law,
            slow: &$sim.slow,
            inputs: $inputs,
            options: &$sim.options,
            air: &$sim.air,
            actuation: $sim.actuation.as_ref(),
        }
    };
}
