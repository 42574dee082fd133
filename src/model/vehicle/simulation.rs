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
//! | integrators | [`super::integrator`] |
//! | slow submodels and their coupling | [`super::coupling`] |
//! | outputs | [`super::outputs`] |
//! | the dynamic state and its saved fields | [`super::state`] |
//! | linear models | [`super::linearize`] |
//!
//! Over 500 lines: the executive also holds the two entry points that must see all of its parts at
//! once, save/restore and the feedthrough evaluation of outputs at new inputs.

use super::actuation::Actuation;
use super::autopilot::Reference;
use super::control::{
    gains_of, Applied, ControlLaw, SATURATION_MESSAGES, SAT_CHOKE, SAT_DIFFUSER, SAT_FUEL,
};
use super::coupling::SlowModels;
use super::disturbances::Disturbances;
use super::integrator::{FastState, IntegratorWork, StepFailure, EVENT_TIME_REL_TOL};
use super::linearize::{self, Linearization};
use super::options::Options;
use super::outputs::OutputSources;
use super::plant::{Detail, Layout, Plant, PlantOptions, Scratch, SlowState, Vehicle};
use super::state::{DynamicState, StateFields};
use super::trim::{self, TrimLimits};
use super::{Inputs, Outputs, Scenario};
use crate::model::aero::body_velocity;
use crate::model::constants::K_PER_DEG_R;
use crate::model::dynamics::{RigidState, RIGID_STATES};
use crate::model::error::{ModelError, ModelResult};
use crate::model::numeric::same_bits;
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
    /// dx/dt at the current state as the last output update computed it, and the inputs it was
    /// computed with (None when stale): the first stage of the next Runge-Kutta step when the
    /// inputs have not changed (it saves one of the five evaluations of a short doStep).
    first_dx: Vec<f64>,
    first_inputs: Option<Inputs>,
    /// dx/dt at the current state with the inputs of the integrator's history
    /// (`state.step_inputs`), when `held_valid`: what an input change at the next step shifts
    /// the history by (see [`super::exponential::EtdState::shift_history`]).
    held_dx: Vec<f64>,
    held_valid: bool,
}

/// The full right-hand side: the control law, the vehicle, the autopilot's integrator rates
/// and the hold of the flight condition.
struct Rhs<'a> {
    vehicle: &'a Vehicle,
    law: &'a ControlLaw,
    slow: &'a SlowState,
    inputs: &'a Inputs,
    options: &'a Options,
    air: &'a Disturbances,
    actuation: Option<&'a Actuation>,
}

impl Rhs<'_> {
    fn eval(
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

mod thermal_start;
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

    /// The state vector (see [`super::plant::Layout`]).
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
            // f jumps with the control law or the air: the multistep history ends here
            self.state.fast.etd.restart();
            self.ws.held_valid = false;
        }
        self.law.gains = gains;
        self.scenario.set_tunables(&t);
        self.ws.first_inputs = None; // the gains change the control law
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
                    // f changed with the modes: a first stage computed before is stale
                    self.ws.first_inputs = None;
                }
            }
            if seg_end == t_end {
                break;
            }
        }
        self.air.commit(t_end);
        self.state.turbulence = self.air.state();
        let r = self.update_outputs(inputs);
        self.ws.held_valid = r.is_ok();
        if r.is_ok() {
            self.ws.held_dx.clone_from(&self.ws.first_dx);
        }
        r.map_err(|error| StepFailure {
            t_last_good_s: self.state.fast.t_s,
            error,
        })
    }

    /// Integrates the fast state to `t_b` with the inputs held.
    fn integrate(&mut self, t_b: f64, inputs: &Inputs) -> Result<(), StepFailure> {
        let values = inputs.values();
        let mut cached = self.ws.first_inputs.take() == Some(*inputs);
        if !same_bits(&self.state.step_inputs, &values) {
            // f jumps with the inputs. With f at the present state under the history's inputs
            // at hand, the history moves onto the new inputs (one evaluation, the step's first
            // stage, which a read of the outputs after the change may already have made);
            // without it the multistep history ends here.
            let etd = &mut self.state.fast.etd;
            // the error-controlled steps start again from the shortest step
            etd.drop_to_level_0();
            if self.ws.held_valid && etd.has_history() {
                if !cached {
                    let x = &self.state.fast.x;
                    self.ws.first_dx.resize(x.len(), 0.0);
                    rhs!(self, inputs)
                        .eval(
                            self.state.fast.t_s,
                            x,
                            &mut self.ws.first_dx,
                            &mut self.ws.scratch,
                        )
                        .map_err(|error| StepFailure {
                            t_last_good_s: self.state.fast.t_s,
                            error,
                        })?;
                    cached = true;
                }
                etd.shift_history(&self.ws.first_dx, &self.ws.held_dx);
            } else {
                etd.forget_history();
            }
            let held = &mut self.state.step_inputs;
            held.clear();
            held.extend_from_slice(&values);
        }
        // the state moves: f under the history's inputs is known again at the end of the step
        self.ws.held_valid = false;
        let first = cached.then_some(self.ws.first_dx.as_slice());
        let rhs = rhs!(self, inputs);
        let scratch = &mut self.ws.scratch;
        self.options.integrator.advance(
            self.options.step_s,
            t_b,
            &mut self.state.fast,
            first,
            &mut self.ws.integrator,
            |t, x, dx| rhs.eval(t, x, dx, scratch).map(|_| ()),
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
        self.ws.first_dx.resize(x.len(), 0.0);
        rhs!(self, inputs).eval(t, x, &mut self.ws.first_dx, &mut self.ws.scratch)?;
        self.ws.first_inputs = Some(*inputs);
        Ok(())
    }

    /// Recomputes the outputs at the current state with the given inputs (after a step, and
    /// when an input changed at a communication point). Warns once per saturation episode and
    /// keeps this evaluation as the first stage of the next step with the same inputs.
    pub fn update_outputs(&mut self, inputs: &Inputs) -> ModelResult<()> {
        let r = self.evaluate_outputs(inputs, None);
        if let Ok(flags) = r {
            warn_once(
                &mut self.state.warned,
                &mut self.events,
                flags,
                self.state.fast.t_s,
            );
        }
        self.ws.first_dx.clone_from(&self.ws.dx);
        self.ws.first_inputs = r.is_ok().then_some(*inputs);
        r.map(|_| ())
    }

    /// The outputs at the current state with `inputs` and the `SAT_*` flags of that
    /// evaluation, leaving the simulation as it was (state, outputs, warnings, the cached first
    /// stage): what a directional derivative perturbs.
    pub fn outputs_with(&mut self, inputs: &Inputs) -> ModelResult<(Outputs, u64)> {
        let mut o = self.outputs.clone();
        let flags = self.evaluate_outputs(inputs, Some(&mut o))?;
        Ok((o, flags))
    }

    /// One evaluation of the right-hand side at the current state, written as outputs into
    /// `into` or, without it, into the simulation's own (all but `trim_residual`); returns the
    /// saturation flags.
    fn evaluate_outputs(
        &mut self,
        inputs: &Inputs,
        into: Option<&mut Outputs>,
    ) -> ModelResult<u64> {
        self.air.prepare(self.state.fast.t_s);
        let x = &self.state.fast.x;
        let (detail, applied) = rhs!(self, inputs).eval(
            self.state.fast.t_s,
            x,
            &mut self.ws.dx,
            &mut self.ws.scratch,
        )?;
        let e = &detail.engine;
        let flags = applied.saturated
            | if e.choked { SAT_CHOKE } else { 0 }
            | if e.diffuser_saturated {
                SAT_DIFFUSER
            } else {
                0
            };
        let o = match into {
            Some(o) => o,
            None => &mut self.outputs,
        };
        OutputSources {
            vehicle: &self.vehicle,
            slow: &self.slow,
            models: &self.state.models,
            t_s: self.state.fast.t_s,
            x: &self.state.fast.x,
            dx: &self.ws.dx,
            detail: &detail,
            controls: &applied.controls,
            scratch: &self.ws.scratch,
            reference: &self.law.reference,
            accelerometer_station_m: self.options.accelerometer_station_m,
        }
        .write(o)?;
        if let Some(r) = self.vehicle.layout.actuator() {
            let x = &self.state.fast.x[r];
            o.elevator_rate = x[super::actuation::ELEVATOR_RATE];
            o.canard_rate = x[super::actuation::CANARD_RATE];
        }
        o.actuator_limit_active = applied.actuator_limited;
        let air = self.air.at(self.state.fast.t_s)?;
        [
            o.turbulence_vertical_velocity,
            o.turbulence_longitudinal_velocity,
        ] = air.turbulence;
        o.discrete_gust_velocity = air.gust;
        Ok(flags)
    }

    /// Writes the dynamic state through `io` (FMU state save and serialization).
    pub fn save(&self, io: &mut impl StateFields) -> Result<(), String> {
        let mut omegas = self.slow.modes().omegas_rad_s().to_vec();
        self.state.clone().fields(&mut omegas, io)
    }

    /// Restores what [`Simulation::save`] wrote, into a simulation built for the same
    /// configuration and scenario; on an error nothing changes. The modes are re-solved from
    /// the saved fuel and temperatures (deterministic, so bit for bit) in the saved order.
    pub fn restore(&mut self, io: &mut impl StateFields, inputs: &Inputs) -> Result<(), String> {
        let mut st = self.state.clone();
        let mut omegas = Vec::new();
        st.fields(&mut omegas, io)?;
        let plant = &self.vehicle.plant;
        let nst = plant.thermal.station_count();
        let m = &st.models;
        // Update counters are whole numbers below 2^53 (one more must not overflow).
        let counters_ok = [m.thermal_k, m.structure_k].iter().all(|k| *k < 1u64 << 53);
        let o = &self.options;
        let schedule_ok = counters_ok
            && st.fast.t_s.is_finite()
            && m.dt_thermal_s.to_bits() == o.thermal_interval_s.to_bits()
            && m.schedule_matches(st.fast.t_s, o.structure_interval_s);
        if st.fast.x.len() != self.vehicle.layout.len()
            || !schedule_ok
            || m.modes_temps_k.len() != nst
            || m.heat_h.len() != nst
            || m.heat_taw.len() != nst
            || m.start_surface_k.len() != nst
            || m.start_structure_k.len() != nst
            || [&m.start_surface_k, &m.start_structure_k]
                .iter()
                .any(|v| v.iter().any(|t| !(t.is_finite() && *t > 0.0)))
            || omegas.len() != self.slow.modes().count()
        {
            return Err("saved simulation state does not match this model".into());
        }
        let thermal = plant
            .thermal
            .state_from_slice(m.thermal.as_slice())
            .map_err(|e| e.to_string())?;
        st.models.thermal = thermal;
        let modes = st
            .models
            .resolve_modes(plant, self.slow.modes(), &omegas)
            .map_err(|e| e.to_string())?;
        let mut air = self.air.clone();
        air.set_state(st.turbulence)?;
        self.slow.set_modes(modes);
        self.slow.set_wall(st.models.wall(plant));
        self.state = st;
        self.air = air;
        self.air.prepare(self.state.fast.t_s);
        // f under the history's inputs, as the saved run had it at hand after its last step:
        // the outputs' evaluation below when the inputs are still those, else its own.
        self.ws.held_valid = false;
        let held = <&[f64; Inputs::COUNT]>::try_from(self.state.step_inputs.as_slice())
            .ok()
            .map(Inputs::from_values);
        let inputs_held = same_bits(&self.state.step_inputs, &inputs.values());
        if let Some(held) = held.filter(|_| !inputs_held) {
            let x = &self.state.fast.x;
            self.ws.held_dx.resize(x.len(), 0.0);
            self.ws.held_valid = rhs!(self, &held)
                .eval(
                    self.state.fast.t_s,
                    x,
                    &mut self.ws.held_dx,
                    &mut self.ws.scratch,
                )
                .is_ok();
        }
        // The outputs at the restored state with the saved inputs. An evaluation that fails
        // there (inputs set beyond the envelope just before the save) does not make the state
        // invalid: the importer's values come from the saved state, and the next step reports
        // the failure as the original run would have.
        if self.update_outputs(inputs).is_ok() && inputs_held {
            self.ws.held_dx.clone_from(&self.ws.first_dx);
            self.ws.held_valid = true;
        }
        Ok(())
    }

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
        self.ws.held_valid = false;
        self.ws.first_inputs = None;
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

/// Logs each saturation once per episode: the flags not warned about before get their message;
/// `warned` becomes the present flags (a released limit can warn again).
fn warn_once(warned: &mut u64, events: &mut Vec<(EventLevel, String)>, flags: u64, t_s: f64) {
    let new = flags & !*warned;
    for (bit, msg) in SATURATION_MESSAGES {
        if new & bit != 0 {
            events.push((EventLevel::Warning, format!("t = {t_s} s: {msg}")));
        }
    }
    *warned = flags;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::config::DEFAULT_VEHICLE_JSON;
    use crate::model::vehicle::default_scenario;

    /// The derivative at the current state with `inputs`, taking from the evaluation before
    /// what it shares, as an input change at the start of a step does (the bits).
    fn after(sim: &mut Simulation, inputs: &Inputs) -> Vec<u64> {
        rhs!(sim, inputs)
            .eval(
                sim.state.fast.t_s,
                &sim.state.fast.x,
                &mut sim.ws.dx,
                &mut sim.ws.scratch,
            )
            .unwrap();
        sim.ws.dx.iter().map(|v| v.to_bits()).collect()
    }

    /// An evaluation after one at the same state that differs only in the elevator takes the
    /// fuselage, engine and forebody from the first (only the plates and the equations of
    /// motion are evaluated again); one that differs in the engine's controls as well takes the
    /// forebody and the fuselage ahead of the aftbody; a gust is evaluated in full. Each
    /// derivative has the bits of a full evaluation (`regress_*`: the model's own full
    /// evaluation is the reference).
    #[test]
    fn regress_control_surface_reevaluation_is_bit_identical() {
        let doublet = Inputs {
            delta_elevator: 0.5f64.to_radians(),
            ..Inputs::default()
        };
        // away from the trim: elastic deflections, pitch rate and a flow off the trim's
        let mut base = Simulation::new(DEFAULT_VEHICLE_JSON, &default_scenario(), 0.0).unwrap();
        for k in 0..40 {
            base.do_step(k as f64 * 0.01, 0.01, &doublet).unwrap();
        }
        let elevator = Inputs {
            delta_elevator: 0.3f64.to_radians(),
            ..Inputs::default()
        };
        let phi = Inputs {
            delta_equivalence_ratio: 0.01,
            ..elevator
        };
        let gust = Inputs {
            gust_vertical_velocity: 1.0,
            ..elevator
        };
        let diffuser = Inputs {
            delta_diffuser_area_ratio: 0.02,
            ..phi
        };
        for (first, second) in [
            (doublet, elevator),
            (elevator, phi),
            (elevator, gust),
            (phi, elevator),
            (phi, diffuser),
        ] {
            let mut sim = base.clone();
            after(&mut sim, &first);
            let reused = after(&mut sim, &second);
            let mut full = base.clone();
            full.ws.scratch.forget_kept();
            assert_eq!(
                reused,
                after(&mut full, &second),
                "{second:?} after {first:?}"
            );
        }
    }
}
