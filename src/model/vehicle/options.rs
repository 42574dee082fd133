//! The scenario's options as the model uses them: typed, SI-named, validated once when the
//! simulation is built (the FMU's integer codes are converted here and nowhere else).

use super::records::Scenario;
use crate::model::aero::PistonTheory;
use crate::model::error::{ModelError, ModelResult};
use crate::numerics::runge_kutta::RungeKutta;

/// Most integrator sub-steps one communication step may take: 1e7 (28 simulated hours at the
/// default 0.01 s step, about an hour of computing). The FMU layer quotes it in its message.
pub const MAX_SUBSTEPS_PER_STEP: f64 = 1e7;

/// Shortest interval of the slow-model updates (s): the TPS and the eigen-solution are slow
/// models; an interval below a millisecond is a mistake (and one doStep would run an update per
/// interval).
pub const MIN_SLOW_INTERVAL_S: f64 = 1e-3;

/// How the fast state is integrated (FMU parameter `integrator_method`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator {
    /// Fixed-step Runge-Kutta sub-steps of at most `Options::step_s` (codes 2 and 4).
    Fixed(RungeKutta),
    /// Error-controlled Dormand-Prince 5(4) with this tolerance (relative, and absolute in SI
    /// units), steps no longer than `Options::step_s` (code 5).
    DormandPrince45 { tolerance: f64 },
    /// Exponential time differencing (exponential Adams of order 3, started by ETD2RK,
    /// [`super::exponential`]): the linear part of a Jacobian integrated exactly, equal steps
    /// of at most `Options::step_s` (code 6).
    Exponential,
    /// The same method with error control (code 7): steps of about `Options::step_s` 2^k,
    /// never shorter than the fixed method's and at most `max_step_s`, the level k chosen from
    /// the estimated local error against `tolerance` ([`super::integrator`]).
    AdaptiveExponential { tolerance: f64, max_step_s: f64 },
}

impl Integrator {
    /// The FMU codes of `integrator_method`, with their meaning (for messages and docs).
    pub const CODES: &'static str = "2 (midpoint), 4 (classical Runge-Kutta), 5 (Dormand-Prince \
         5(4)), 6 (exponential, fixed step) or 7 (exponential, error-controlled)";

    /// The method of FMU code `code` (the tolerance and the longest step, checked whatever the
    /// code, are used by codes 5 and 7, and 7, only).
    pub fn from_code(code: i32, tolerance: f64, max_step_s: f64) -> ModelResult<Integrator> {
        if !(tolerance > 0.0 && tolerance < 1.0) {
            return Err(ModelError::InvalidInput(format!(
                "integrator_tolerance must be within (0, 1), not {tolerance}"
            )));
        }
        if !(max_step_s.is_finite() && max_step_s > 0.0) {
            return Err(ModelError::InvalidInput(format!(
                "integrator_max_step must be positive and finite, not {max_step_s}"
            )));
        }
        match code {
            5 => Ok(Integrator::DormandPrince45 { tolerance }),
            6 => Ok(Integrator::Exponential),
            7 => Ok(Integrator::AdaptiveExponential {
                tolerance,
                max_step_s,
            }),
            n => RungeKutta::of_order(n)
                .map(Integrator::Fixed)
                .ok_or_else(|| {
                    ModelError::InvalidInput(format!(
                        "integrator_method must be {}, not {n}",
                        Self::CODES
                    ))
                }),
        }
    }
}

/// The piston-theory order of FMU code `piston_theory_order` (0, 1 or 3).
pub fn piston_theory_from_code(code: i32) -> ModelResult<PistonTheory> {
    match code {
        0 => Ok(PistonTheory::Off),
        1 => Ok(PistonTheory::Linear),
        3 => Ok(PistonTheory::ThirdOrder),
        n => Err(ModelError::InvalidInput(format!(
            "piston_theory_order must be 0, 1 or 3, not {n}"
        ))),
    }
}

/// The flight condition the simulation starts from (and trims at).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialCondition {
    pub mach: f64,
    pub altitude_m: f64,
    pub flight_path_angle_rad: f64,
    /// Solve the trim; otherwise start at `alpha_rad` with the reference controls.
    pub trim: bool,
    pub alpha_rad: f64,
    pub elevator_rad: f64,
    pub equivalence_ratio: f64,
    pub diffuser_area_ratio: f64,
    /// Fuel on board as a fraction of the tank capacity.
    pub fuel_fraction: f64,
}

/// The thermal state of the wall at initialization (`initial_thermal_state`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ThermalStart {
    /// Every layer at the configuration's initial wall temperature.
    Cold,
    /// The TPS in steady conduction under the trimmed flight's heating, its inner face at the
    /// initial structure temperature, solved together with the trim.
    SurfaceEquilibrium,
    /// That state integrated at the trimmed flight condition for `soak_s` seconds, the modes
    /// solved at the resulting structure temperatures, re-trimmed to convergence.
    Soaked { soak_s: f64 },
}

impl ThermalStart {
    /// The names the FMU parameter takes.
    pub const NAMES: [&'static str; 3] = ["cold", "surface_equilibrium", "soaked"];

    /// From the parameter's value and `initial_soak_time` (s, finite and >= 0).
    pub fn from_name(name: &str, soak_s: f64) -> ModelResult<ThermalStart> {
        match name {
            "cold" => Ok(ThermalStart::Cold),
            "surface_equilibrium" => Ok(ThermalStart::SurfaceEquilibrium),
            "soaked" if soak_s.is_finite() && soak_s >= 0.0 => Ok(ThermalStart::Soaked { soak_s }),
            "soaked" => Err(ModelError::InvalidInput(format!(
                "initial_soak_time must be finite and >= 0, not {soak_s}"
            ))),
            other => Err(ModelError::InvalidInput(format!(
                "initial_thermal_state {other:?} is not one of {}",
                Self::NAMES.join(", ")
            ))),
        }
    }
}

/// Everything of the scenario that is not a tunable gain, typed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    pub initial: InitialCondition,
    pub integrator: Integrator,
    /// Longest integrator step (s).
    pub step_s: f64,
    /// Interval of the TPS conduction update (s).
    pub thermal_interval_s: f64,
    /// The wall's thermal state at initialization.
    pub thermal_start: ThermalStart,
    /// Interval at which the need to re-solve the modes is checked (s).
    pub structure_interval_s: f64,
    pub piston: PistonTheory,
    pub dynamic_propulsion: bool,
    /// Hold the rigid-body state at the initial condition (soak studies).
    pub hold_flight_condition: bool,
    /// Neglect the mass change of the fuel burn.
    pub constant_mass: bool,
    /// Body station of the accelerometer output (m aft of the nose).
    pub accelerometer_station_m: f64,
    /// The built-in SAS and autopilot.
    pub autopilot: bool,
}

impl Options {
    /// Converts and validates the scenario's options.
    pub fn from_scenario(s: &Scenario) -> ModelResult<Options> {
        let pos = |v: f64, what: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(ModelError::InvalidInput(format!(
                    "{what} must be positive and finite, not {v}"
                )))
            }
        };
        pos(s.trim_mach, "trim_mach")?;
        pos(s.trim_altitude, "trim_altitude")?;
        pos(s.integrator_step, "integrator_step")?;
        pos(s.thermal_update_interval, "thermal_update_interval")?;
        pos(s.structure_update_interval, "structure_update_interval")?;
        for (v, what) in [
            (s.thermal_update_interval, "thermal_update_interval"),
            (s.structure_update_interval, "structure_update_interval"),
        ] {
            if v < MIN_SLOW_INTERVAL_S {
                return Err(ModelError::InvalidInput(format!(
                    "{what} must be at least {MIN_SLOW_INTERVAL_S} s, not {v}"
                )));
            }
        }
        if !(0.0..=1.0).contains(&s.initial_fuel_fraction) {
            return Err(ModelError::InvalidInput(format!(
                "initial_fuel_fraction must be within [0, 1], not {}",
                s.initial_fuel_fraction
            )));
        }
        if s.reference_diffuser_area_ratio <= 0.0 {
            return Err(ModelError::InvalidInput(
                "reference_diffuser_area_ratio must be positive".into(),
            ));
        }
        Ok(Options {
            initial: InitialCondition {
                mach: s.trim_mach,
                altitude_m: s.trim_altitude,
                flight_path_angle_rad: s.trim_flight_path_angle,
                trim: s.trim_enabled,
                alpha_rad: s.initial_alpha,
                elevator_rad: s.reference_elevator,
                equivalence_ratio: s.reference_equivalence_ratio,
                diffuser_area_ratio: s.reference_diffuser_area_ratio,
                fuel_fraction: s.initial_fuel_fraction,
            },
            integrator: Integrator::from_code(
                s.integrator_method,
                s.integrator_tolerance,
                s.integrator_max_step,
            )?,
            step_s: s.integrator_step,
            thermal_interval_s: s.thermal_update_interval,
            thermal_start: ThermalStart::from_name(&s.initial_thermal_state, s.initial_soak_time)?,
            structure_interval_s: s.structure_update_interval,
            piston: piston_theory_from_code(s.piston_theory_order)?,
            dynamic_propulsion: s.dynamic_propulsion,
            hold_flight_condition: s.hold_flight_condition,
            constant_mass: s.constant_mass,
            accelerometer_station_m: s.accelerometer_station,
            autopilot: s.sas_enabled,
        })
    }

    /// The longest communication step one call may take (s): `MAX_SUBSTEPS_PER_STEP` integrator
    /// steps or slow-model updates, so that an absurd step size is refused instead of running
    /// for days.
    pub fn max_communication_step_s(&self) -> f64 {
        MAX_SUBSTEPS_PER_STEP
            * self
                .step_s
                .min(self.thermal_interval_s)
                .min(self.structure_interval_s)
    }
}
