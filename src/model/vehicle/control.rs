//! The controls applied to the vehicle: the reference (trim) controls, the built-in autopilot
//! when it is on, the FMU's input increments, and the saturations of the surfaces and the fuel
//! system (reported as flags so the executive can warn once per episode).

use super::layout::{Controls, Layout};
use super::records::{Inputs, Tunables};
use crate::model::dynamics::RigidState;
use autopilot_law::{self as autopilot, Commands, Feedback, Gains, Reference};

/// Saturation flags of one evaluation (bits of [`Applied::saturated`]).
pub const SAT_PHI: u64 = 1;
pub const SAT_SURFACE: u64 = 2;
pub const SAT_CHOKE: u64 = 4;
pub const SAT_FUEL: u64 = 8;
pub const SAT_DIFFUSER: u64 = 16;

/// The control law and its limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlLaw {
    pub gains: Gains,
    /// The controls and flight condition the law regulates about (the trim, once solved).
    pub reference: Reference,
    /// Diffuser area ratio reference (not trimmed).
    pub diffuser_ref: f64,
    /// Elevator and canard deflection limit, both directions (rad).
    pub surface_limit_rad: f64,
    /// Largest equivalence ratio the fuel system delivers.
    pub max_phi: f64,
    pub layout: Layout,
}

/// What the law applies for one state and input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Applied {
    pub controls: Controls,
    /// `SAT_*` bits of the limits reached.
    pub saturated: u64,
    /// Rates of the autopilot's airspeed and altitude integrators (m/s, m).
    pub integrator_rates: [f64; 2],
    /// A surface actuator at its rate or position limit (actuator dynamics only).
    pub actuator_limited: bool,
}

/// The autopilot gains of the tunable parameters.
pub fn gains_of(t: &Tunables) -> Gains {
    Gains {
        k_q: t.sas_k_q,
        k_alpha: t.sas_k_alpha,
        k_gamma: t.sas_k_gamma,
        k_h: t.sas_k_h,
        k_h_integral: t.sas_k_h_integral,
        k_v: t.sas_k_v,
        k_v_integral: t.sas_k_v_integral,
    }
}

impl ControlLaw {
    /// Controls for state `x` and the inputs: reference + autopilot (when `autopilot`) + input
    /// increments, saturated at the limits.
    pub fn apply(&self, x: &[f64], inp: &Inputs, autopilot: bool) -> Applied {
        let s = RigidState::read(x);
        let (mut de, mut phi, mut rates) = (
            self.reference.elevator_rad,
            self.reference.equivalence_ratio,
            [0.0; 2],
        );
        if autopilot {
            let fb = Feedback {
                alpha_rad: s.alpha_rad,
                q_rad_s: s.q_rad_s,
                gamma_rad: s.gamma_rad,
                altitude_m: s.h_m,
                velocity_m_s: s.v_m_s,
                v_error_integral_m: x[self.layout.v_integral()],
                h_error_integral_m_s: x[self.layout.h_integral()],
            };
            let cmd = Commands {
                delta_altitude_m: inp.command_delta_altitude,
                delta_velocity_m_s: inp.command_delta_velocity,
            };
            let out = autopilot::law(&self.gains, &self.reference, &fb, &cmd);
            (de, phi, rates) = (
                out.elevator_rad,
                out.equivalence_ratio,
                [out.v_error_m_s, out.h_error_m],
            );
        }
        de += inp.delta_elevator;
        phi += inp.delta_equivalence_ratio;
        let mut canard = inp.delta_canard;
        let mut saturated = 0;
        let lim = self.surface_limit_rad;
        if de.abs() > lim || canard.abs() > lim {
            saturated |= SAT_SURFACE;
            de = de.clamp(-lim, lim);
            canard = canard.clamp(-lim, lim);
        }
        if !(0.0..=self.max_phi).contains(&phi) {
            saturated |= SAT_PHI;
            phi = phi.clamp(0.0, self.max_phi);
        }
        if x[Layout::FUEL] <= 0.0 {
            saturated |= SAT_FUEL;
            phi = 0.0;
        }
        Applied {
            controls: Controls {
                elevator_rad: de,
                canard_rad: canard,
                equivalence_ratio: phi,
                diffuser_area_ratio: self.diffuser_ref + inp.delta_diffuser_area_ratio,
                gust_up_m_s: inp.gust_vertical_velocity,
                gust_forward_m_s: 0.0,
            },
            saturated,
            integrator_rates: rates,
            actuator_limited: false,
        }
    }
}

/// The warning text of each saturation flag.
pub const SATURATION_MESSAGES: [(u64, &str); 5] = [
    (
        SAT_PHI,
        "equivalence ratio command outside [0, max_equivalence_ratio]: saturated",
    ),
    (
        SAT_SURFACE,
        "control-surface command beyond the deflection limit: saturated",
    ),
    (
        SAT_CHOKE,
        "scramjet combustor thermally choked: heat release limited at the choking point",
    ),
    (
        SAT_FUEL,
        "fuel exhausted: the engine is out (equivalence ratio 0)",
    ),
    (
        SAT_DIFFUSER,
        "diffuser area ratio outside its configured limits: saturated",
    ),
];
