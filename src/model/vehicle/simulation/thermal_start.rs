//! The wall's thermal state at initialization (`initial_thermal_state`), solved together with
//! the trim:
//!
//! * `cold`: every layer at the configuration's initial wall temperature, as built;
//! * `surface_equilibrium`: at every station the TPS in steady conduction
//!   ([`crate::model::thermal::steady`]) under the convective heating of the trimmed flight, its
//!   inner face at the initial structure temperature, its outer face in balance between the
//!   heating, the radiation and the conduction. The heating depends on the wall (the Eckert
//!   reference temperature) and on the flight (the trim), and the trim on the wall (the skin
//!   friction): heating, wall and trim are iterated until the wall would move by less than
//!   [`WALL_TOL_K`] at the next iteration (estimated from the last two moves), each trim
//!   warm-started from the last and from its Jacobian;
//! * `soaked`: the equilibrium wall integrated at the trimmed flight condition for the soak
//!   time (backward Euler in steps growing from [`SOAK_FIRST_STEP_S`] by [`SOAK_GROWTH`] up to
//!   [`SOAK_MAX_STEP_S`], the heating recomputed at every step from the wall), the modes solved
//!   at the resulting structure temperatures and the vehicle re-trimmed, iterated until the
//!   soaked wall would move by less than [`WALL_TOL_K`].
//!
//! Then the first thermal interval begins: the conduction is advanced over it with the heating
//! of the trimmed flow.

use super::{Inputs, Rhs, Simulation};
use crate::model::error::{ModelError, ModelResult};
use crate::model::thermal::{RecoveryHeating, Scheme, ThermalState};
use crate::model::vehicle::coupling::{FlowHeating, SlowModels};
use crate::model::vehicle::options::ThermalStart;
use crate::model::vehicle::plant::{Plant, Scratch};

/// The coupled iterations stop when no wall temperature (K) would move by more than this at the
/// next one (the wall's distance from its balance with the last trim's heating). A wall
/// that far from its balance relaxes towards it at the skin's own rate; the skin's 400 K jump
/// of the cold start moved the open-loop vehicle by 0.16 rad in 5 s, so 1e-6 K moves it by
/// about 4e-10 rad, far below the 1e-6 rad the trim must hold to (the iterations converge by a
/// factor of about 500 each, and stop at the first whose estimated next move is below it).
pub const WALL_TOL_K: f64 = 1e-6;
/// The coupled iterations' contraction below which the next move is estimated from the last
/// two (see `next_move_k`): a tenth, fifty times weaker than the default condition's.
const TRUSTED_CONTRACTION: f64 = 0.1;
/// Most coupled iterations (each a heating, a wall and a trim) before giving up.
const MAX_ITERATIONS: usize = 30;
/// The soak's first backward-Euler step (s): the conduction model's own longest implicit
/// sub-step, so that the soak starts as a simulated cruise does.
pub const SOAK_FIRST_STEP_S: f64 = crate::model::thermal::IMPLICIT_MAX_STEP_S;
/// Growth of the soak's steps, and the longest (s): a hundredth of the insulation's diffusion
/// time (about 2.6e4 s for 4.5 in of SiO2) and of the structure's heating time constant, where
/// backward Euler's first-order error is a fraction of a kelvin over two hours (test
/// `analytic_soaked_start_matches_a_simulated_cruise`).
pub const SOAK_GROWTH: f64 = 1.25;
pub const SOAK_MAX_STEP_S: f64 = 120.0;

impl Simulation {
    /// Sets the thermal state chosen by the options at the trimmed (or given) initial state,
    /// re-trimming as it goes when the trim is on, and begins the first thermal interval.
    pub(super) fn start_thermal_state(&mut self, t_inner_k: f64) -> ModelResult<()> {
        let start = self.options.thermal_start;
        let hint = |e: ModelError| match e {
            ModelError::Envelope(m) => ModelError::Envelope(format!(
                "initial_thermal_state: {m} (at this flight condition the wall has no steady \
                 state within its limits; initial_thermal_state = cold starts from a cold wall)"
            )),
            other => other,
        };
        if start != ThermalStart::Cold {
            self.settle_wall(t_inner_k, |_, _, _| Ok(()))
                .map_err(hint)?;
        }
        if let ThermalStart::Soaked { soak_s } = start {
            if soak_s > 0.0 {
                self.settle_wall(t_inner_k, |plant, models, scratch| {
                    soak(plant, models, scratch, soak_s)
                })
                .map_err(hint)?;
            }
        }
        self.evaluate_at_start()?;
        let plant = &self.vehicle.plant;
        let dt = self.options.thermal_interval_s;
        self.state
            .models
            .begin_interval(plant, &self.ws.scratch)
            .map_err(|e| match e {
                ModelError::Envelope(m) => ModelError::Envelope(format!(
                    "the wall leaves its range within the first thermal interval \
                     (thermal_update_interval = {dt} s, over which the conduction is advanced at \
                     the start): {m}"
                )),
                other => other,
            })?;
        self.slow.set_wall(self.state.models.wall(plant));
        Ok(())
    }

    /// One evaluation at the present state and time with no input (its flow is the heating's).
    fn evaluate_at_start(&mut self) -> ModelResult<()> {
        let t = self.state.fast.t_s;
        rhs!(self, &Inputs::default()).eval(
            t,
            &self.state.fast.x,
            &mut self.ws.dx,
            &mut self.ws.scratch,
        )?;
        Ok(())
    }

    /// Iterates the equilibrium wall under the present flow's heating, then `then` (a soak, or
    /// nothing) on it, the modes at its structure temperatures and the trim, until the wall
    /// settles.
    fn settle_wall(
        &mut self,
        t_inner_k: f64,
        mut then: impl FnMut(&Plant, &mut SlowModels, &Scratch) -> ModelResult<()>,
    ) -> ModelResult<()> {
        let mut previous: Option<ThermalState> = None;
        // the last equilibrium wall: the next one starts from it (its surface fluxes are the
        // steady solver's guesses), not from what `then` made of it
        let mut equilibrium: Option<Vec<f64>> = None;
        let mut moved_before = f64::INFINITY;
        for _ in 0..MAX_ITERATIONS {
            self.evaluate_at_start()?;
            let plant = &self.vehicle.plant;
            let models = &mut self.state.models;
            if let Some(eq) = &equilibrium {
                plant.thermal.load_state(&mut models.thermal, eq)?;
            }
            surface_equilibrium(plant, models, &self.ws.scratch, t_inner_k)?;
            equilibrium = Some(models.thermal.as_slice().to_vec());
            then(plant, models, &self.ws.scratch)?;
            models.hold_thermal_state(plant)?;
            let moved = match &previous {
                Some(p) => largest_change(&plant.thermal, p, &models.thermal)?,
                None => f64::INFINITY,
            };
            let wall_now = models.thermal.clone();
            self.slow.set_wall(models.wall(plant));
            let structure_moved = (models.modes_temps_k.iter())
                .zip(&models.start_structure_k)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            // the modes are solved again by the rule a simulation follows
            // (`structure.resolve.temperature_change_k`): a wall whose structure moved less
            // keeps the modes the vehicle was built with, as a simulation would
            if structure_moved >= plant.structure.resolve_policy().temperature_change_k {
                models.modes_temps_k.clone_from(&models.start_structure_k);
                models.solve_modes_in_force(plant, &mut self.slow, false)?;
            }
            if self.options.initial.trim {
                self.trim()?;
            }
            // without the trim the flight, and so the heating, does not change
            if !self.options.initial.trim || next_move_k(moved, moved_before) <= WALL_TOL_K {
                return Ok(());
            }
            previous = Some(wall_now);
            moved_before = moved;
        }
        Err(ModelError::NoConvergence(format!(
            "initial_thermal_state: the wall and the trim did not settle in {MAX_ITERATIONS} \
             iterations"
        )))
    }
}

/// What the wall will move (K) at the next coupled iteration, estimated from its last two
/// moves: the iterations contract geometrically (by a factor of about 500 at the default
/// condition), so after a move `moved` at the ratio `moved / moved_before` the next is their
/// product. The estimate is trusted only after two moves and when the contraction is strong (a
/// ratio below [`TRUSTED_CONTRACTION`]); otherwise the next move is taken to be the last.
fn next_move_k(moved: f64, moved_before: f64) -> f64 {
    let ratio = moved / moved_before;
    if moved_before.is_finite() && ratio < TRUSTED_CONTRACTION {
        moved * ratio
    } else {
        moved
    }
}

/// The largest change (K) of a node temperature between two states of the TPS `th`.
fn largest_change(
    th: &crate::model::thermal::Thermal,
    a: &ThermalState,
    b: &ThermalState,
) -> ModelResult<f64> {
    let mut moved = 0.0f64;
    for i in 0..th.station_count() {
        let (x, y) = (th.wall_temperatures_k(a, i)?, th.wall_temperatures_k(b, i)?);
        for (x, y) in x.iter().zip(y) {
            moved = moved.max((x - y).abs());
        }
    }
    Ok(moved)
}

/// The TPS of `models` set to the steady wall under the heating of the flow in `scratch`
/// (evaluated at each trial surface temperature, so that the wall and its heating agree), its
/// heating held at that wall; the energy accumulators are zeroed (they count from the start).
pub fn surface_equilibrium(
    plant: &Plant,
    models: &mut SlowModels,
    scratch: &Scratch,
    t_inner_k: f64,
) -> ModelResult<()> {
    let th = &plant.thermal;
    let flow = FlowHeating::new(plant, scratch)?;
    for i in 0..th.station_count() {
        th.set_steady_station(&mut models.thermal, i, &flow, t_inner_k)?;
    }
    th.clear_accumulators(&mut models.thermal);
    models.compute_heating(plant, scratch)
}

/// Integrates the TPS of `models` for `soak_s` seconds at the flow in `scratch`: backward Euler
/// in steps from [`SOAK_FIRST_STEP_S`] growing by [`SOAK_GROWTH`] to at most
/// [`SOAK_MAX_STEP_S`], the last one landing on `soak_s`, with the heating recomputed at the
/// wall of each step's start (as the simulation recomputes it at every thermal update).
pub fn soak(
    plant: &Plant,
    models: &mut SlowModels,
    scratch: &Scratch,
    soak_s: f64,
) -> ModelResult<()> {
    let mut t = 0.0;
    let mut h = SOAK_FIRST_STEP_S;
    while t < soak_s {
        let step = h.min(soak_s - t);
        models.compute_heating(plant, scratch)?;
        let heating = RecoveryHeating {
            h_w_m2_k: &models.heat_h,
            t_aw_k: &models.heat_taw,
        };
        plant.thermal.step_by(
            Scheme::Implicit { max_step_s: step },
            &mut models.thermal,
            step,
            &heating,
        )?;
        t = if step < h { soak_s } else { t + step };
        h = (h * SOAK_GROWTH).min(SOAK_MAX_STEP_S);
    }
    Ok(())
}
