//! What the derivative evaluation reads and writes besides the models: the controls as applied
//! to the surfaces and the engine, and the layout of the state vector.

use crate::model::dynamics::{rigid_index, RIGID_STATES};
use crate::model::propulsion::DUCT_STATES;

/// Number of actuator states: elevator deflection and rate, canard deflection and rate, the
/// fuel valve's equivalence ratio (their order: `super::actuation`).
pub const ACTUATOR_STATES: usize = 5;

/// Controls as applied to the surfaces and the engine.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Controls {
    pub elevator_rad: f64,
    pub canard_rad: f64,
    pub equivalence_ratio: f64,
    pub diffuser_area_ratio: f64,
    /// Vertical velocity of the air mass, positive up (m/s).
    pub gust_up_m_s: f64,
    /// Velocity of the air mass along the flight direction, positive forward (m/s): the
    /// airspeed the aerodynamics and the engine see is `V - gust_forward_m_s`.
    pub gust_forward_m_s: f64,
}

/// Layout of the state vector: rigid body, fuel, modal coordinates and rates, the autopilot's
/// airspeed-error integral, (actuator dynamics only) the actuator states, and (dynamic
/// propulsion only) the duct-volume states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub modes: usize,
    pub duct: bool,
    pub actuators: bool,
}

impl Layout {
    /// The rigid-body entries ([`crate::model::dynamics::rigid_index`]).
    pub const V: usize = rigid_index::V;
    pub const GAMMA: usize = rigid_index::GAMMA;
    pub const H: usize = rigid_index::H;
    pub const ALPHA: usize = rigid_index::ALPHA;
    pub const Q: usize = rigid_index::Q;
    pub const RANGE: usize = rigid_index::RANGE;
    /// Fuel on board (kg/m).
    pub const FUEL: usize = RIGID_STATES;
    pub fn eta(&self) -> std::ops::Range<usize> {
        Self::FUEL + 1..Self::FUEL + 1 + self.modes
    }
    pub fn eta_dot(&self) -> std::ops::Range<usize> {
        let s = Self::FUEL + 1 + self.modes;
        s..s + self.modes
    }
    pub fn v_integral(&self) -> usize {
        Self::FUEL + 1 + 2 * self.modes
    }
    pub fn h_integral(&self) -> usize {
        self.v_integral() + 1
    }
    /// The actuator states ([`ACTUATOR_STATES`]).
    pub fn actuator(&self) -> Option<std::ops::Range<usize>> {
        let s = self.h_integral() + 1;
        self.actuators.then_some(s..s + ACTUATOR_STATES)
    }
    fn actuator_len(&self) -> usize {
        if self.actuators {
            ACTUATOR_STATES
        } else {
            0
        }
    }
    pub fn duct(&self) -> Option<std::ops::Range<usize>> {
        let s = self.h_integral() + 1 + self.actuator_len();
        self.duct.then_some(s..s + DUCT_STATES)
    }
    #[allow(clippy::len_without_is_empty)] // never empty: the rigid states are always there
    pub fn len(&self) -> usize {
        self.h_integral() + 1 + self.actuator_len() + if self.duct { DUCT_STATES } else { 0 }
    }
}
