//! Linear models of the open-loop plant about the simulation's present state.

use super::super::linearize::{self, Linearization};
use super::Simulation;
use crate::model::error::ModelResult;

impl Simulation {
    /// Linearizes the open-loop plant about the current state and the reference controls,
    /// with one n_z output at the scenario's accelerometer station (see
    /// [`linearize::linearize`]).
    pub fn linearize(&self) -> ModelResult<Linearization> {
        self.linearize_with_stations(&[self.options.accelerometer_station_m])
    }

    /// [`Simulation::linearize`] with n_z outputs at the body stations `stations_m` (m aft of
    /// the nose).
    pub fn linearize_with_stations(&self, stations_m: &[f64]) -> ModelResult<Linearization> {
        let x = &self.state.fast.x;
        linearize::linearize(
            &self.vehicle,
            &self.law,
            self.actuation.as_ref(),
            &self.slow,
            self.state.fast.t_s,
            x,
            stations_m,
        )
    }
}
