//! The value-reference table of the autopilot FMU (all Reals); `tests::table_matches_xml`
//! checks it against modelDescription.xml.

use fmi2_export::values::Causality::{self, *};
use fmi2_export::values::VarInfo;
use fmi2_export::values::Variability::{self, *};

/// GUID of modelDescription.xml.
pub const GUID: &str = "{5b0f1c2e-7a43-4d38-9c6e-2f1a8e0d4b71}";

/// Log categories of modelDescription.xml.
pub const LOG_CATEGORIES: &[&str] = &[
    "logEvents",
    "logWarning",
    "logStatusError",
    "logStatusFatal",
    "logAll",
];

const fn v(
    name: &'static str,
    vr: u32,
    causality: Causality,
    variability: Variability,
    unit: &'static str,
) -> VarInfo {
    VarInfo {
        name,
        vr,
        causality,
        variability,
        unit,
    }
}

/// Value references.
pub mod vr {
    pub const K_Q: usize = 0;
    pub const K_ALPHA: usize = 1;
    pub const K_GAMMA: usize = 2;
    pub const K_H: usize = 3;
    pub const K_H_INTEGRAL: usize = 4;
    pub const K_V: usize = 5;
    pub const K_V_INTEGRAL: usize = 6;
    pub const REFERENCE_ALPHA: usize = 7;
    pub const REFERENCE_ALTITUDE: usize = 8;
    pub const REFERENCE_VELOCITY: usize = 9;
    pub const ALPHA: usize = 10;
    pub const PITCH_RATE: usize = 11;
    pub const FLIGHT_PATH_ANGLE: usize = 12;
    pub const ALTITUDE: usize = 13;
    pub const VELOCITY: usize = 14;
    pub const COMMAND_DELTA_ALTITUDE: usize = 15;
    pub const COMMAND_DELTA_VELOCITY: usize = 16;
    pub const DELTA_ELEVATOR: usize = 17;
    pub const DELTA_EQUIVALENCE_RATIO: usize = 18;
    pub const VELOCITY_ERROR_INTEGRAL: usize = 19;
    pub const ALTITUDE_ERROR_INTEGRAL: usize = 20;
}

/// Every Real, by value reference.
pub const REAL_VARS: [VarInfo; 21] = [
    v("sas_k_q", 0, Parameter, Tunable, "s"),
    v("sas_k_alpha", 1, Parameter, Tunable, ""),
    v("sas_k_gamma", 2, Parameter, Tunable, ""),
    v("sas_k_h", 3, Parameter, Tunable, "rad/m"),
    v("sas_k_h_integral", 4, Parameter, Tunable, ""),
    v("sas_k_v", 5, Parameter, Tunable, "s/m"),
    v("sas_k_v_integral", 6, Parameter, Tunable, "1/m"),
    v("reference_alpha", 7, Parameter, Fixed, "rad"),
    v("reference_altitude", 8, Parameter, Fixed, "m"),
    v("reference_velocity", 9, Parameter, Fixed, "m/s"),
    v("alpha", 10, Input, Continuous, "rad"),
    v("pitch_rate", 11, Input, Continuous, "rad/s"),
    v("flight_path_angle", 12, Input, Continuous, "rad"),
    v("altitude", 13, Input, Continuous, "m"),
    v("velocity", 14, Input, Continuous, "m/s"),
    v("command_delta_altitude", 15, Input, Continuous, "m"),
    v("command_delta_velocity", 16, Input, Continuous, "m/s"),
    v("delta_elevator", 17, Output, Continuous, "rad"),
    v("delta_equivalence_ratio", 18, Output, Continuous, ""),
    v("velocity_error_integral", 19, Local, Continuous, "m"),
    v("altitude_error_integral", 20, Local, Continuous, "m.s"),
];

/// Start values (modelDescription.xml); the gains are the vehicle's `sas_k_*` defaults and the
/// references its trim at the default Mach 8, 85 000 ft condition.
pub const REAL_START: [f64; 21] = [
    1.6,
    3.2,
    3.0,
    2.0e-5,
    3.0e-7,
    0.013,
    6.5e-4, // gains
    REFERENCE_ALPHA_START,
    25908.0,
    REFERENCE_VELOCITY_START, // references
    REFERENCE_ALPHA_START,
    0.0,
    0.0,
    25908.0,
    REFERENCE_VELOCITY_START, // measured inputs
    0.0,
    0.0, // commands
    0.0,
    0.0, // outputs
    0.0,
    0.0, // integrators
];

/// The vehicle's trim_alpha and trim_velocity at its default condition (tests/python checks
/// them against the vehicle FMU).
pub const REFERENCE_ALPHA_START: f64 = 0.0241604316;
pub const REFERENCE_VELOCITY_START: f64 = 2391.96091;
