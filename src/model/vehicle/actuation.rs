//! The actuators between the control law and the vehicle (parameter `actuator_dynamics`): the
//! elevator and the canard as second-order actuators with rate and position limits, the fuel
//! valve as a first-order lag on the equivalence ratio ([`crate::model::actuator`]). Their
//! states are entries of the integrated state ([`super::layout::Layout::actuator`]).

use super::layout::Controls;
use super::records::Scenario;
use crate::model::actuator::{FirstOrder, SecondOrder};
use crate::model::error::{ModelError, ModelResult};

/// Number of actuator states, and their order.
pub use super::layout::ACTUATOR_STATES as STATES;
pub const ELEVATOR: usize = 0;
pub const ELEVATOR_RATE: usize = 1;
pub const CANARD: usize = 2;
pub const CANARD_RATE: usize = 3;
pub const EQUIVALENCE_RATIO: usize = 4;

/// The actuators of one simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuation {
    pub surface: SecondOrder,
    pub valve: FirstOrder,
}

impl Actuation {
    /// The actuators of scenario `s` (None: ideal), the position limit the configuration's
    /// `config_limit_rad` unless the scenario sets one.
    pub fn from_scenario(s: &Scenario, config_limit_rad: f64) -> ModelResult<Option<Actuation>> {
        if !s.actuator_dynamics {
            return Ok(None);
        }
        for (v, what) in [
            (s.actuator_natural_frequency, "actuator_natural_frequency"),
            (s.actuator_damping_ratio, "actuator_damping_ratio"),
            (s.actuator_rate_limit, "actuator_rate_limit"),
            (s.fuel_valve_time_constant, "fuel_valve_time_constant"),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ModelError::InvalidInput(format!(
                    "{what} must be positive and finite, not {v}"
                )));
            }
        }
        let p = s.actuator_position_limit;
        if !p.is_finite() {
            return Err(ModelError::InvalidInput(format!(
                "actuator_position_limit must be finite, not {p}"
            )));
        }
        let limit = if p > 0.0 { p } else { config_limit_rad };
        Ok(Some(Actuation {
            surface: SecondOrder {
                omega_rad_s: s.actuator_natural_frequency,
                zeta: s.actuator_damping_ratio,
                rate_limit: s.actuator_rate_limit,
                min: -limit,
                max: limit,
            },
            valve: FirstOrder {
                tau_s: s.fuel_valve_time_constant,
            },
        }))
    }

    /// The controls the vehicle sees with the actuator states `state` under the commanded
    /// `commands` (the surfaces and the equivalence ratio are the actuators'; the rest is the
    /// command's), the states' derivatives, and whether a surface actuator is at a limit.
    pub fn act(&self, state: &[f64], commands: &Controls) -> (Controls, [f64; STATES], bool) {
        let (e, le) =
            self.surface
                .derivative(state[ELEVATOR], state[ELEVATOR_RATE], commands.elevator_rad);
        let (c, lc) =
            self.surface
                .derivative(state[CANARD], state[CANARD_RATE], commands.canard_rad);
        let phi = self
            .valve
            .derivative(state[EQUIVALENCE_RATIO], commands.equivalence_ratio);
        let controls = Controls {
            elevator_rad: state[ELEVATOR],
            canard_rad: state[CANARD],
            equivalence_ratio: state[EQUIVALENCE_RATIO],
            ..*commands
        };
        let limited = le.rate || le.position || lc.rate || lc.position;
        (controls, [e[0], e[1], c[0], c[1], phi], limited)
    }

    /// The states at rest at the controls `c`.
    pub fn at_rest(c: &Controls) -> [f64; STATES] {
        [c.elevator_rad, 0.0, c.canard_rad, 0.0, c.equivalence_ratio]
    }
}
