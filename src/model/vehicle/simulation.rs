//! The executive: builds the vehicle, trims it, and steps it. One communication step is
//! integrator sub-steps of the fast state, broken at the times of the slow updates (TPS
//! conduction, then the structure check), landing exactly on the end of the step; the outputs
//! are then evaluated at the new state. Each part lives in a module of its own:
//!
//! | part | module |
//! |---|---|
//! | typed options from the scenario | [`super::options`] |
//! | the derivative of the coupled vehicle | [`super::plant`] |
//! | controls: trim + autopilot + inputs, saturations | [`super::control`] |
//! | the trim problem | [`super::trim`] |
//! | the integrator the scenario chose | [`super::integrator`] (over [`crate::numerics`]) |
//! | slow submodels and their coupling | [`super::coupling`] |
//! | outputs | [`super::outputs`] |
//! | the dynamic state and its saved fields | [`super::state`] |
//! | linear models | [`super::linearize`], `linear_models` |
//! | the right-hand side of (t, x) | `rhs` |
//! | dx/dt kept for the next step, keyed | `kept_derivative` |
//! | outputs at a communication point, warnings | `reporting` |
//! | save and restore | `save_restore` |
//! | the thermal state at the start | `thermal_start` |

use super::actuation::Actuation;
use super::autopilot::Reference;
use super::control::{gains_of, ControlLaw};
use super::coupling::SlowModels;
use super::disturbances::Disturbances;
use super::integrator::{FastState, IntegratorWork, StepFailure, EVENT_TIME_REL_TOL};
use super::layout::Layout;
use super::options::Options;
use super::plant::{Plant, PlantOptions, Scratch, Vehicle};
use super::records::{Inputs, Outputs, Scenario};
use super::slow_state::SlowState;
use super::state::DynamicState;
use super::trim::{self, TrimLimits};
use crate::model::aero::body_velocity;
use crate::model::constants::K_PER_DEG_R;
use crate::model::dynamics::RigidState;
use crate::model::error::{ModelError, ModelResult};
use crate::numerics::same_bits;
use serde::Deserialize;

/// Severity of a message the simulation wants the FMU to log.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventLevel {
    Info,
    Warning,
}

/// The `"simulation"` section of the vehicle configuration.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SimulationConfig {
    #[serde(default)]
    #[allow(dead_code)]
    about: String,
    /// Uniform temperature of the TPS and structure at the start (degR).
    initial_wall_temperature_deg_r: f64,
    /// Elevator and canard deflection limit (deg), both directions.
    control_surface_limit_deg: f64,
    /// Largest equivalence ratio the fuel system delivers (-).
    max_equivalence_ratio: f64,
}

/// The most retained modes the FMU interface reports.
const MAX_REPORTED_MODES: usize = 3;

/// Scratch buffers, allocated once.
#[derive(Debug, Clone, Default)]
struct Workspace {
    scratch: Scratch,
    dx: Vec<f64>,
    integrator: IntegratorWork,
    /// dx/dt at the current state as the last output update computed it, with its key: the
    /// first stage of the next step when nothing it depends on has changed (it saves one of
    /// the five evaluations of a short doStep).
    first: KeptDerivative,
    /// dx/dt at the current state with the inputs of the integrator's history
    /// (`state.step_inputs`): what an input change at the next step shifts the history by (see
    /// [`crate::numerics::exponential::EtdState::shift_history`]).
    held: KeptDerivative,
}

/// The running vehicle simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    vehicle: Vehicle,
    options: Options,
    /// The parameters it was built for (a saved state restores only into the same build).
    scenario: Scenario,
    law: ControlLaw,
    state: DynamicState,
    /// The slow submodels' results the derivative reads (derived from `state.models`).
    slow: SlowState,
    ws: Workspace,
    outputs: Outputs,
    events: Vec<(EventLevel, String)>,
    /// Turbulence and the discrete gust (their evolving part is saved in `state`).
    air: Disturbances,
    /// The actuators (None: ideal; their states are in the fast state).
    actuation: Option<Actuation>,
    /// The last trim solved (the warm start of the next).
    trim_solution: Option<trim::Trim>,
}

mod kept_derivative;
mod linear_models;
#[macro_use]
mod rhs;
mod reporting;
mod save_restore;
mod thermal_start;

use kept_derivative::{KeptDerivative, Key};
use rhs::{Derivative, Rhs};
pub use thermal_start::WALL_TOL_K;

impl Simulation {
    /// Builds the vehicle from the configuration and the scenario, trims it (when asked) and
    /// sets the initial condition.
    pub fn new(config_json: &str, scenario: &Scenario, t_start_s: f64) -> ModelResult<Simulation> {
        Self::from_document(
            &crate::model::config::parse(config_json)?,
            scenario,
            t_start_s,
        )
    }

    /// [`Simulation::new`] from the parsed (and resolved) configuration `doc`.
    pub fn from_document(
        doc: &serde_json::Value,
        scenario: &Scenario,
        t_start_s: f64,
    ) -> ModelResult<Simulation> {
        let options = Options::from_scenario(scenario)?;
        let plant = Plant::from_config(doc)?;
        let simcfg: SimulationConfig = crate::model::config::section(doc, "simulation")?;
        let nmodes = plant.structure.retained_modes();
        if nmodes > MAX_REPORTED_MODES {
            return Err(ModelError::Config(format!(
                "structure.retained_modes = {nmodes}: the FMU interface reports {MAX_REPORTED_MODES} modes at most"
            )));
        }
        let actuation =
            Actuation::from_scenario(scenario, simcfg.control_surface_limit_deg.to_radians())?;
        let layout = Layout {
            modes: nmodes,
            duct: options.dynamic_propulsion,
            actuators: actuation.is_some(),
        };
        let ic = options.initial;
        let t_wall0 = simcfg.initial_wall_temperature_deg_r * K_PER_DEG_R;
        let fuel0 = ic.fuel_fraction * plant.structure.fuel_capacity_kg_per_m();
        let models = SlowModels::new(
            &plant,
            plant.thermal.initial_state(t_wall0),
            fuel0,
            t_start_s,
            options.thermal_interval_s,
        )?;
        let mut slow = SlowState::new(models.wall(&plant));
        models.solve_modes_in_force(&plant, &mut slow, false)?;
        let atm = crate::model::atmosphere::us76(ic.altitude_m)?;
        let v0 = ic.mach * atm.a_m_s;
        let mut x = vec![0.0; layout.len()];
        RigidState {
            v_m_s: v0,
            gamma_rad: ic.flight_path_angle_rad,
            h_m: ic.altitude_m,
            alpha_rad: ic.alpha_rad,
            q_rad_s: 0.0,
            range_m: 0.0,
        }
        .write(&mut x);
        x[Layout::FUEL] = fuel0;
        let air = Disturbances::from_scenario(scenario, t_start_s, ic.altitude_m, v0)?;
        let mut sim = Simulation {
            vehicle: Vehicle {
                plant,
                // The trim uses the quasi-steady engine; the duct volume, if any, starts at its
                // equilibrium afterwards.
                opts: PlantOptions {
                    piston: options.piston,
                    dynamic_propulsion: false,
                    constant_mass: options.constant_mass,
                    piston_reference_m_s: None,
                },
                layout,
            },
            options,
            scenario: scenario.clone(),
            law: ControlLaw {
                gains: gains_of(&scenario.tunables()),
                reference: Reference {
                    alpha_rad: ic.alpha_rad,
                    elevator_rad: ic.elevator_rad,
                    equivalence_ratio: ic.equivalence_ratio,
                    altitude_m: ic.altitude_m,
                    velocity_m_s: v0,
                },
                diffuser_ref: ic.diffuser_area_ratio,
                surface_limit_rad: simcfg.control_surface_limit_deg.to_radians(),
                max_phi: simcfg.max_equivalence_ratio,
                layout,
            },
            state: DynamicState {
                fast: FastState {
                    t_s: t_start_s,
                    x,
                    adaptive_h_s: options.step_s,
                    etd: Default::default(),
                },
                models,
                warned: 0,
                step_inputs: Vec::with_capacity(Inputs::COUNT),
                turbulence: Default::default(),
            },
            slow,
            ws: Workspace::default(),
            outputs: Outputs::default(),
            events: Vec::new(),
            air: air.without_turbulence(),
            actuation,
            trim_solution: None,
        };
        sim.ws.dx = vec![0.0; layout.len()];
        // the actuators rest at the reference controls, and at each trim's (the thermal start's
        // heating is that of the flow with the controls the actuators hold)
        sim.actuators_at_rest();
        if ic.trim {
            sim.trim()?;
        }
        sim.start_thermal_state(t_wall0)?;
        sim.air = air;
        // L will first be computed for the modes in force now
        sim.state.fast.etd.omega_ref = sim.slow.modes().omegas_rad_s().to_vec();
        sim.vehicle.opts.dynamic_propulsion = options.dynamic_propulsion;
        sim.vehicle.opts.piston_reference_m_s = Some(body_velocity(
            sim.state.fast.x[Layout::V],
            sim.law.reference.alpha_rad,
        ));
        if let Some(r) = layout.duct() {
            let x = &sim.state.fast.x;
            let ctl = sim
                .law
                .apply(x, &Inputs::default(), options.autopilot)
                .controls;
            let eq = sim.vehicle.duct_equilibrium(&sim.slow, x, &ctl)?;
            sim.state.fast.x[r].copy_from_slice(&eq);
        }
        sim.ws.integrator.error_scales = error_scales(&layout, &sim.state.fast.x);
        sim.update_outputs(&Inputs::default())?;
        sim.events.push((
            EventLevel::Info,
            format!(
                "initialized at Mach {:.3}, {:.0} m: alpha {:.4} deg, elevator {:.4} deg, \
                 equivalence ratio {:.5}, first bending {:.3} rad/s",
                ic.mach,
                ic.altitude_m,
                sim.law.reference.alpha_rad.to_degrees(),
                sim.law.reference.elevator_rad.to_degrees(),
                sim.law.reference.equivalence_ratio,
                sim.slow.modes().omega_rad_s(0)
            ),
        ));
        Ok(sim)
    }

    /// Solves the trim and makes it the initial state and the reference controls.
    fn trim(&mut self) -> ModelResult<()> {
        let limits = TrimLimits {
            surface_rad: self.law.surface_limit_rad,
            max_phi: self.law.max_phi,
        };
        let t = trim::solve(
            &self.vehicle,
            &self.slow,
            self.state.fast.t_s,
            &self.state.fast.x,
            self.law.diffuser_ref,
            &self.options.initial,
            &limits,
            self.trim_solution.as_ref(),
        )?;
        let x = &mut self.state.fast.x;
        x[Layout::ALPHA] = t.alpha_rad;
        for (e, eta) in self.vehicle.layout.eta().zip(&t.eta) {
            x[e] = *eta;
        }
        let r = &mut self.law.reference;
        r.alpha_rad = t.alpha_rad;
        r.elevator_rad = t.elevator_rad;
        r.equivalence_ratio = t.equivalence_ratio;
        self.outputs.trim_residual = t.residual;
        self.events.push((
            EventLevel::Info,
            format!(
                "trim converged in {} iterations ({} evaluations), residual {:.3e}",
                t.iterations, t.evaluations, t.residual
            ),
        ));
        self.trim_solution = Some(t);
        self.actuators_at_rest();
        Ok(())
    }

    /// Puts the actuators at rest at the reference (trimmed) controls.
    fn actuators_at_rest(&mut self) {
        if let Some(r) = self.vehicle.layout.actuator() {
            let x = &self.state.fast.x;
            let c = self.law.apply(x, &Inputs::default(), false).controls;
            self.state.fast.x[r].copy_from_slice(&Actuation::at_rest(&c));
        }
    }

    /// The time derivative of the full state vector at the current state with `inputs`: one
    /// full evaluation of the coupled model (nothing is taken from the evaluation before).
    pub fn state_derivative(&mut self, inputs: &Inputs) -> ModelResult<&[f64]> {
        self.ws.scratch.forget_kept();
        self.air.prepare(self.state.fast.t_s);
        rhs!(self, inputs).eval(
            self.state.fast.t_s,
            &self.state.fast.x,
            &mut self.ws.dx,
            &mut self.ws.scratch,
        )?;
        Ok(&self.ws.dx)
    }

    /// The state vector (see [`super::layout::Layout`]).
    pub fn state(&self) -> &[f64] {
        &self.state.fast.x
    }

    /// The error-controlled exponential integrator's level k (its steps about
    /// `integrator_step` 2^k; 0 for the other methods).
    pub fn integrator_level(&self) -> u64 {
        self.state.fast.etd.level
    }

    /// Whether this simulation was built for `s` (every parameter but the tunable ones equal):
    /// a saved state can then be restored into it.
    pub fn built_for(&self, s: &Scenario) -> bool {
        let mut mine = self.scenario.clone();
        mine.set_tunables(&s.tunables());
        mine == *s
    }

    /// The longest communication step one call may take (s).
    pub fn max_communication_step_s(&self) -> f64 {
        self.options.max_communication_step_s()
    }

    /// Current model time (s).
    pub fn time_s(&self) -> f64 {
        self.state.fast.t_s
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Takes the messages produced since the last call.
    pub fn drain_events(&mut self) -> Vec<(EventLevel, String)> {
        std::mem::take(&mut self.events)
    }

    /// Takes new values of the tunable parameters (the autopilot gains; the turbulence's
    /// intensity and seed, a change of which starts the turbulence afresh at the present time,
    /// [`Disturbances::retune`]); on an error (a bad value) nothing changes.
    pub fn set_tunable(&mut self, s: &Scenario) -> ModelResult<()> {
        let t = s.tunables();
        if t == self.scenario.tunables() {
            return Ok(()); // the values in force: nothing to redo
        }
        let t_s = self.state.fast.t_s;
        let retuned = self
            .air
            .retune(t.turbulence_intensity, t.turbulence_seed, t_s)?;
        if retuned {
            self.air.prepare(t_s);
            self.state.turbulence = self.air.state();
        }
        let gains = gains_of(&t);
        if gains != self.law.gains || retuned {
            // f jumps with the control law or the air: the multistep history ends here (the
            // kept derivatives are refused by their keys, which hold both)
            self.state.fast.etd.restart();
        }
        self.law.gains = gains;
        self.scenario.set_tunables(&t);
        Ok(())
    }

    /// Advances from `t_start_s` by `h_s`: sub-steps no longer than the integrator step, broken
    /// at the slow-update times, landing exactly on `t_start_s + h_s`.
    pub fn do_step(
        &mut self,
        t_start_s: f64,
        h_s: f64,
        inputs: &Inputs,
    ) -> Result<(), StepFailure> {
        let t_end = t_start_s + h_s;
        let tol = EVENT_TIME_REL_TOL * t_end.abs().max(1.0);
        let dt_structure = self.options.structure_interval_s;
        self.state.fast.t_s = t_start_s;
        loop {
            let m = &self.state.models;
            let next = m.next_thermal_t().min(m.next_structure_t(dt_structure));
            let seg_end = if next < t_end - tol { next } else { t_end };
            // the turbulence samples of this segment (no earlier time is asked again)
            self.air.commit(self.state.fast.t_s);
            self.air.prepare(seg_end);
            self.integrate(seg_end, inputs)?;
            let at = |error| StepFailure {
                t_last_good_s: seg_end,
                error,
            };
            if self.state.models.next_thermal_t() <= seg_end + tol {
                self.thermal_update(inputs).map_err(at)?;
                // The wall the derivative sees is continuous across the update (the next
                // interval starts where this one ends), but its rate of change jumps there:
                // an Adams polynomial through the kink would carry that jump as an O(h^2)
                // error, a one-step restart from the update's first stage does not.
                self.state.fast.etd.forget_history();
            }
            if self.state.models.next_structure_t(dt_structure) <= seg_end + tol {
                let (plant, fast) = (&self.vehicle.plant, &mut self.state.fast);
                let solved_at = self.state.models.modes_time_s;
                self.state
                    .models
                    .structure_update(plant, &fast.x, fast.t_s, &mut self.slow)
                    .map_err(at)?;
                if self.state.models.modes_time_s != solved_at {
                    fast.etd.modes_resolved(self.slow.modes().omegas_rad_s());
                    // f changed with the modes (a new slow epoch): the history ended above
                    self.ws.first.forget();
                }
            }
            if seg_end == t_end {
                break;
            }
        }
        self.air.commit(t_end);
        self.state.turbulence = self.air.state();
        let r = self.update_outputs(inputs);
        if r.is_ok() {
            // the step's inputs are now the history's
            self.ws.held.copy_from(&self.ws.first);
        } else {
            self.ws.held.forget();
        }
        r.map_err(|error| StepFailure {
            t_last_good_s: self.state.fast.t_s,
            error,
        })
    }

    /// Integrates the fast state to `t_b` with the inputs held.
    fn integrate(&mut self, t_b: f64, inputs: &Inputs) -> Result<(), StepFailure> {
        let values = inputs.values();
        let key = self.key_at(*inputs);
        let mut cached = self.ws.first.take(&key, &self.state.fast.x);
        if !same_bits(&self.state.step_inputs, &values) {
            // f jumps with the inputs. With f at the present state under the history's inputs
            // at hand, the history moves onto the new inputs (one evaluation, the step's first
            // stage, which a read of the outputs after the change may already have made);
            // without it the multistep history ends here.
            let etd = &mut self.state.fast.etd;
            // the error-controlled steps start again from the shortest step
            etd.drop_to_level_0();
            let held = <&[f64; Inputs::COUNT]>::try_from(self.state.step_inputs.as_slice())
                .ok()
                .map(|v| Key {
                    inputs: Inputs::from_values(v),
                    ..key
                });
            let x = &self.state.fast.x;
            if held.is_some_and(|k| self.ws.held.holds(&k, x)) && etd.has_history() {
                if !cached {
                    self.ws.first.dx.resize(x.len(), 0.0);
                    rhs!(self, inputs)
                        .eval(
                            self.state.fast.t_s,
                            x,
                            &mut self.ws.first.dx,
                            &mut self.ws.scratch,
                        )
                        .map_err(|error| StepFailure {
                            t_last_good_s: self.state.fast.t_s,
                            error,
                        })?;
                    cached = true;
                }
                etd.shift_history(&self.ws.first.dx, &self.ws.held.dx);
            } else {
                etd.forget_history();
            }
            let held = &mut self.state.step_inputs;
            held.clear();
            held.extend_from_slice(&values);
        }
        // the state moves: f under the history's inputs is known again at the end of the step
        self.ws.held.forget();
        let first = cached.then_some(self.ws.first.dx.as_slice());
        let rhs = rhs!(self, inputs);
        let mut f = Derivative {
            rhs: &rhs,
            scratch: &mut self.ws.scratch,
        };
        self.options.integrator.advance(
            self.options.step_s,
            t_b,
            &mut self.state.fast,
            first,
            &mut self.ws.integrator,
            &mut f,
        )
    }

    /// The thermal update at the end of an interval: the next interval begins (the TPS
    /// conduction advanced over it with the convective heating of the present flow, held over
    /// it) and the wall is refreshed; then dx/dt at the present state and time under the new
    /// wall (equal to the old one's at the interval's end, to rounding) becomes the first
    /// stage of the next step.
    fn thermal_update(&mut self, inputs: &Inputs) -> ModelResult<()> {
        let t = self.state.fast.t_s;
        rhs!(self, inputs).eval(t, &self.state.fast.x, &mut self.ws.dx, &mut self.ws.scratch)?;
        let plant = &self.vehicle.plant;
        self.state.models.thermal_update(plant, &self.ws.scratch)?;
        self.state.models.refresh_wall(plant, self.slow.wall_mut());
        let x = &self.state.fast.x;
        self.ws.first.dx.resize(x.len(), 0.0);
        rhs!(self, inputs).eval(t, x, &mut self.ws.first.dx, &mut self.ws.scratch)?;
        let key = self.key_at(*inputs);
        self.ws.first.keep(key, &self.state.fast.x);
        Ok(())
    }

    /// The key of an evaluation at the present time and slow contents with `inputs`.
    fn key_at(&self, inputs: Inputs) -> Key {
        Key {
            t_s: self.state.fast.t_s,
            slow_epoch: self.slow.epoch(),
            inputs,
            law: self.law,
            air: self.air.key(),
        }
    }

    /// Solves the trim again at the current airspeed, altitude, flight-path angle, fuel and
    /// slow state (after a thermal soak with `hold_flight_condition`, say), and makes it the
    /// state and the reference controls.
    pub fn retrim(&mut self) -> ModelResult<()> {
        if self.options.dynamic_propulsion {
            return Err(ModelError::InvalidInput(
                "retrim needs the quasi-steady engine (dynamic_propulsion = false)".into(),
            ));
        }
        self.trim()?;
        self.actuators_at_rest();
        self.state.fast.x[Layout::Q] = 0.0;
        for e in self.vehicle.layout.eta_dot() {
            self.state.fast.x[e] = 0.0;
        }
        // the state jumped: the multistep history does not belong to it
        self.state.fast.etd.restart();
        self.ws.held.forget();
        self.ws.first.forget();
        self.update_outputs(&Inputs::default())
    }
}

/// The scale of each state entry in the error norm of the error-controlled exponential steps:
/// the local error of a step is held below `integrator_tolerance` times it. An absolute 1 in
/// the entry's SI unit (m/s, m, rad, rad/s, the modal coordinates and rates, kg/m of fuel, the
/// autopilot's integrals), as the Dormand-Prince method's absolute tolerance, with two
/// exceptions: the range, which nothing depends on and which grows without bound, is not
/// controlled, and the duct states of the dynamic engine (kg/m^3, kg/(s m), kg K/m^3, orders
/// of magnitude apart) are controlled relative to their values `x0` at the start.
fn error_scales(layout: &Layout, x0: &[f64]) -> Vec<f64> {
    let mut s = vec![1.0; layout.len()];
    s[Layout::RANGE] = 0.0;
    if let Some(duct) = layout.duct() {
        for i in duct {
            s[i] = x0[i].abs();
        }
    }
    s
}

#[cfg(test)]
mod tests;
