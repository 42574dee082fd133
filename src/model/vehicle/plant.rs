//! The coupled vehicle: the subsystem models and the one derivative evaluation that wires them,
//! in a fixed order (DESIGN.md):
//!
//! 1. mass properties for the fuel on board (structure),
//! 2. atmosphere at the altitude (US76) and the freestream,
//! 3. the deformed shape from the modal coordinates (structure),
//! 4. the lower-forebody flow and the bow shock (aerodynamics),
//! 5. the scramjet on that flow (propulsion): thrust, inlet turning force, nozzle exit state,
//! 6. the pressures over the whole deformed outline with the plume from that exit state
//!    (aerodynamics),
//! 7. generalized modal forces from the pressure distribution and the point loads (structure),
//! 8. the equations of motion (dynamics).
//!
//! The slow submodels (TPS conduction and the eigen-solution) are not stepped here: the plant
//! sees their latest results through [`SlowState`].

use crate::model::aero::{Aero, AeroInputs, AeroOutputs, ForebodyMarch, PistonTheory};
use crate::model::atmosphere::{us76, Atmosphere};
use crate::model::dynamics::{rigid_derivatives, Loads, RigidState};
use crate::model::error::{ModelError, ModelResult};
use crate::model::flow::FlowState;
use crate::model::propulsion::{Engine, EngineGeometry, EngineInputs, EngineOutputs};
use crate::model::structure::{MassProperties, ModalDeformation, Modes, Structure};
use crate::model::thermal::Thermal;
use crate::numerics::same_bits;

pub use super::layout::{Controls, Layout};
pub use super::slow_state::SlowState;

/// The immutable models of the vehicle, built once from the configuration.
#[derive(Debug, Clone)]
pub struct Plant {
    pub aero: Aero,
    pub engine: Engine,
    pub structure: Structure,
    pub thermal: Thermal,
}

/// Options of the derivative evaluation chosen by the scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantOptions {
    pub piston: PistonTheory,
    /// Integrate the duct-volume states (NASA APSE study) instead of the quasi-steady engine.
    pub dynamic_propulsion: bool,
    /// Neglect the mass change of the fuel burn.
    pub constant_mass: bool,
    /// Body-axis velocity of the reference (trim) flight condition for piston theory's
    /// perturbation form (m/s); `None` during the trim (see `AeroInputs`).
    pub piston_reference_m_s: Option<(f64, f64)>,
}

/// The vehicle as the integrators see it: the models, the options of the evaluation and the
/// layout of the state vector, all fixed once the simulation is built.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub plant: Plant,
    pub opts: PlantOptions,
    pub layout: Layout,
}

/// Reusable buffers of one derivative evaluation (no allocation per call once sized).
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    pub aero: AeroOutputs,
    panels: Vec<(f64, f64, f64)>,
    forces: Vec<f64>,
    eta_ddot: Vec<f64>,
    /// What the last evaluation keeps for one at the same state that differs from it only in
    /// the control surfaces or the engine's controls ([`Kept`]), and that state.
    kept: Option<Kept>,
    kept_x: Vec<f64>,
}

impl Scratch {
    /// Drops what the last evaluation kept: the next one is evaluated in full (for measuring
    /// its cost).
    pub fn forget_kept(&mut self) {
        self.kept = None;
    }
}

/// The parts of an evaluation that the control-surface deflections and the engine's controls
/// do not reach, and what they were computed from besides the state: a controller that moves
/// the elevator (or the equivalence ratio, or the diffuser) between two evaluations at one
/// state, as at the start of a step after the outputs' evaluation, gets the second without the
/// forebody (and without the engine and the fuselage ahead of the aftbody).
#[derive(Debug, Clone, Copy)]
struct Kept {
    slow_epoch: u64,
    /// Bits of the time of the evaluation (what the slow submodels give it depends on it).
    t: u64,
    opts: PlantOptions,
    /// Bits of the gust (vertical and longitudinal: they move the angle of attack and the
    /// airspeed) and of the engine's controls (equivalence ratio, diffuser area ratio).
    gust: [u64; 2],
    engine_controls: [u64; 2],
    front: Front,
    engine: EngineOutputs,
}

impl Kept {
    fn gust(c: &Controls) -> [u64; 2] {
        [c.gust_up_m_s, c.gust_forward_m_s].map(f64::to_bits)
    }
    fn engine_controls(c: &Controls) -> [u64; 2] {
        [c.equivalence_ratio, c.diffuser_area_ratio].map(f64::to_bits)
    }
}

/// The first steps of an evaluation (see the module doc).
#[derive(Debug, Clone, Copy)]
struct Front {
    rigid: RigidState,
    mass: MassProperties,
    atmosphere: Atmosphere,
    freestream: FlowState,
    alpha: f64,
    forebody: crate::model::flow::ForebodyFlow,
    engine_in: EngineInputs,
}

/// Everything one evaluation computed, for the outputs.
#[derive(Debug, Clone, Copy)]
pub struct Detail {
    pub atmosphere: Atmosphere,
    pub freestream: FlowState,
    pub mass: MassProperties,
    pub engine: EngineOutputs,
    pub loads: Loads,
    pub rigid_dot: RigidState,
}

/// Normal acceleration of the vehicle at station `s_m` in g, positive up, as an accelerometer
/// fixed to the structure there reads it: the specific force of the cg, the pitch acceleration
/// times the distance ahead of the cg, and the elastic acceleration.
pub fn accelerometer_nz(detail: &Detail, modes: &Modes, eta_ddot: &[f64], s_m: f64) -> f64 {
    let up_specific_force = -detail.loads.z_n_per_m / detail.loads.mass_kg_per_m;
    let ahead_of_cg = detail.mass.cg_station_m - s_m;
    let pitch = detail.rigid_dot.q_rad_s * ahead_of_cg;
    let elastic_down = modes.elastic_acceleration(s_m, eta_ddot);
    (up_specific_force + pitch - elastic_down) / crate::model::constants::G0_M_S2
}

impl Plant {
    /// Builds every subsystem from the parsed vehicle configuration.
    pub fn from_config(doc: &serde_json::Value) -> ModelResult<Plant> {
        let aero = Aero::from_config(doc)?;
        let mut structure = Structure::from_config(doc)?;
        let g = aero.geometry();
        let mut stations = aero.beam_stations();
        // where the engine geometry reads the beam (`engine_geometry`), and the nose and the
        // tail (the deflection outputs)
        stations.extend([
            g.forebody_m,
            g.forebody_m + 0.5 * g.engine_m,
            0.0,
            g.length_m,
        ]);
        structure.tabulate_stations(&stations);
        structure.tabulate_panels(&aero.panel_load_layout());
        Ok(Plant {
            aero,
            engine: Engine::from_config(doc)?,
            structure,
            thermal: Thermal::from_config(doc)?,
        })
    }

    /// Where the engine forces act for the cg at `cg_station_m` and the deformed shape.
    fn engine_geometry(&self, cg_station_m: f64, deformation: &ModalDeformation) -> EngineGeometry {
        use crate::model::deformation::BeamDeformation;
        let g = self.aero.geometry();
        let mut eg = EngineGeometry::rigid(
            g.forebody_m,
            g.tau_lower_rad,
            cg_station_m,
            g.inlet_height_m,
        );
        let inlet = deformation.at(g.forebody_m);
        let mid = deformation.at(g.forebody_m + 0.5 * g.engine_m);
        eg.inlet_z_m += inlet.w_m;
        eg.thrust_line_z_m += mid.w_m;
        eg.axis_pitch_rad = mid.slope;
        eg
    }
}

impl Vehicle {
    /// Steps 1-4 of the evaluation and the engine's inputs.
    fn front(
        &self,
        slow: &SlowState,
        x: &[f64],
        controls: &Controls,
        march: Option<&mut ForebodyMarch>,
    ) -> ModelResult<Front> {
        let (plant, layout, opts) = (&self.plant, &self.layout, &self.opts);
        let rigid = RigidState::read(x);
        check_envelope(&rigid)?;
        let fuel = x[Layout::FUEL].max(0.0);
        let mass = plant.structure.mass_properties(fuel)?;
        let atmosphere = us76(rigid.h_m)?;
        // The air-relative velocity: an air mass moving forward lowers the airspeed along the
        // flight path; one moving up raises the angle of attack of the relative wind.
        let v_air = rigid.v_m_s - controls.gust_forward_m_s;
        if v_air.is_nan() || v_air <= 0.0 {
            return Err(ModelError::Envelope(format!(
                "airspeed relative to the air mass {v_air:.3} m/s is not positive"
            )));
        }
        let freestream = atmosphere.flow_at_mach(v_air / atmosphere.a_m_s);
        let alpha = rigid.alpha_rad + (controls.gust_up_m_s / v_air).atan();
        let deformation = slow.deformation(&x[layout.eta()], &x[layout.eta_dot()]);
        let forebody = match march {
            Some(r) => plant
                .aero
                .forebody_recorded(&freestream, alpha, &deformation, r)?,
            None => plant.aero.forebody(&freestream, alpha, &deformation)?,
        };
        let geometry = plant.engine_geometry(mass.cg_station_m, &deformation);
        let duct_state = layout
            .duct()
            .map(|r| [x[r.start], x[r.start + 1], x[r.start + 2]]);
        let engine_in = EngineInputs {
            forebody,
            alpha_rad: alpha,
            equivalence_ratio: controls.equivalence_ratio,
            diffuser_area_ratio: controls.diffuser_area_ratio,
            geometry,
            duct_state: if opts.dynamic_propulsion {
                duct_state
            } else {
                None
            },
        };
        Ok(Front {
            rigid,
            mass,
            atmosphere,
            freestream,
            alpha,
            forebody,
            engine_in,
        })
    }

    /// Equilibrium of the duct-volume states for the state `x` and `controls`.
    pub fn duct_equilibrium(
        &self,
        slow: &SlowState,
        x: &[f64],
        controls: &Controls,
    ) -> ModelResult<[f64; 3]> {
        let f = self.front(slow, x, controls, None)?;
        self.plant.engine.duct_equilibrium(&f.engine_in)
    }

    /// The derivative `dx` of the state vector `x` at the time `t_s` (s) under `controls`, with
    /// the slow submodels' latest results `slow`; fills `scratch` and returns the evaluation's
    /// details. The autopilot's integrator rates are left at zero (the control law sets them).
    pub fn derivatives(
        &self,
        slow: &SlowState,
        t_s: f64,
        x: &[f64],
        controls: &Controls,
        dx: &mut [f64],
        scratch: &mut Scratch,
    ) -> ModelResult<Detail> {
        let (plant, layout, opts) = (&self.plant, &self.layout, &self.opts);
        let kept = scratch.kept.as_ref().filter(|k| {
            k.slow_epoch == slow.epoch()
                && k.t == t_s.to_bits()
                && k.opts == *opts
                && k.gust == Kept::gust(controls)
                && same_bits(&scratch.kept_x, x)
        });
        let after = kept.is_some();
        let (f, engine) = match kept {
            Some(k) if k.engine_controls == Kept::engine_controls(controls) => (k.front, k.engine),
            Some(k) => {
                // the engine's inputs as `front` builds them, with the new controls
                let mut f = k.front;
                f.engine_in.equivalence_ratio = controls.equivalence_ratio;
                f.engine_in.diffuser_area_ratio = controls.diffuser_area_ratio;
                (f, plant.engine.evaluate(&f.engine_in)?)
            }
            None => {
                scratch.kept = None;
                let f = self.front(slow, x, controls, Some(&mut scratch.aero.forebody_march))?;
                (f, plant.engine.evaluate(&f.engine_in)?)
            }
        };
        let modes = slow.modes();
        let deformation = slow.deformation(&x[layout.eta()], &x[layout.eta_dot()]);
        let wall = slow.wall_at(t_s);
        let aero_in = AeroInputs {
            freestream: f.freestream,
            alpha_rad: f.alpha,
            q_rad_s: f.rigid.q_rad_s,
            elevator_rad: controls.elevator_rad,
            canard_rad: controls.canard_rad,
            cg_station_m: f.mass.cg_station_m,
            deformation: &deformation,
            forebody: &f.forebody,
            engine_exit: Some(engine.exit),
            wall: &wall,
            piston: opts.piston,
            piston_reference_m_s: opts.piston_reference_m_s,
        };
        if after {
            plant.aero.evaluate_after(&aero_in, &mut scratch.aero)?;
        } else {
            // `front` has just recorded the forebody (its beam is reused when the keys agree)
            plant.aero.evaluate_recorded(&aero_in, &mut scratch.aero)?;
            scratch.kept_x.clear();
            scratch.kept_x.extend_from_slice(x);
        }
        scratch.kept = Some(Kept {
            slow_epoch: slow.epoch(),
            t: t_s.to_bits(),
            opts: *opts,
            gust: Kept::gust(controls),
            engine_controls: Kept::engine_controls(controls),
            front: f,
            engine,
        });
        let a = &scratch.aero;
        let loads = Loads {
            x_n_per_m: a.x_body_n_per_m + engine.fx_n_per_m,
            z_n_per_m: a.z_body_n_per_m + engine.fz_n_per_m,
            m_nm_per_m: a.moment_nm_per_m + engine.moment_nm_per_m,
            mass_kg_per_m: f.mass.mass_kg_per_m,
            iyy_kg_m2_per_m: f.mass.iyy_kg_m2_per_m,
        };
        let rigid_dot = rigid_derivatives(&f.rigid, &loads);
        rigid_dot.write(dx);
        dx[Layout::FUEL] = if x[Layout::FUEL] > 0.0 && !opts.constant_mass {
            -engine.fuel_mass_flow_kg_s
        } else {
            0.0
        };
        // Generalized forces: aerodynamic line load, control-surface and inlet point loads.
        let n = layout.modes;
        scratch.panels.clear();
        scratch
            .panels
            .extend(a.panels.iter().map(|p| (p.s_m, p.ds_m, p.fz_n_per_m)));
        let g = plant.aero.geometry();
        let points = [
            (a.elevator_station_m, a.elevator_fz_n),
            (a.canard_station_m, a.canard_fz_n),
            (g.forebody_m, engine.inlet_fz_n),
        ];
        scratch.forces.resize(n, 0.0);
        scratch.eta_ddot.resize(n, 0.0);
        modes.generalized_forces(&scratch.panels, &points, &mut scratch.forces)?;
        modes.modal_accelerations(
            &x[layout.eta()],
            &x[layout.eta_dot()],
            &scratch.forces,
            &mut scratch.eta_ddot,
        )?;
        dx[layout.eta()].copy_from_slice(&x[layout.eta_dot()]);
        dx[layout.eta_dot()].copy_from_slice(&scratch.eta_ddot);
        dx[layout.v_integral()] = 0.0; // the autopilot sets its integrator rates
        dx[layout.h_integral()] = 0.0;
        if let Some(r) = layout.actuator() {
            dx[r].fill(0.0); // the actuators' own dynamics set them
        }
        if let Some(r) = layout.duct() {
            if opts.dynamic_propulsion {
                let xd = [x[r.start], x[r.start + 1], x[r.start + 2]];
                let d = plant.engine.duct_derivative(&f.engine_in, &xd)?;
                dx[r].copy_from_slice(&d);
            } else {
                dx[r].fill(0.0);
            }
        }
        Ok(Detail {
            atmosphere: f.atmosphere,
            freestream: f.freestream,
            mass: f.mass,
            engine,
            loads,
            rigid_dot,
        })
    }
}

/// Stops the integration when the state leaves the region where the model is valid.
pub fn check_envelope(s: &RigidState) -> ModelResult<()> {
    if s.h_m.is_nan() || s.h_m <= 0.0 {
        return Err(ModelError::Envelope(format!(
            "altitude {:.1} m is at or below the ground",
            s.h_m
        )));
    }
    if s.v_m_s.is_nan() || s.v_m_s <= 0.0 {
        return Err(ModelError::Envelope(format!(
            "airspeed {:.3} m/s is not positive",
            s.v_m_s
        )));
    }
    if !s.alpha_rad.is_finite() || s.alpha_rad.abs() > 0.5 {
        return Err(ModelError::Envelope(format!(
            "angle of attack {:.2} deg is outside the +-28.6 deg the shock-expansion model covers",
            s.alpha_rad.to_degrees()
        )));
    }
    Ok(())
}
