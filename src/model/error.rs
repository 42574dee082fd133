//! The one error type of the physics. The model never panics on bad input; it says which regime
//! it left and why.

use crate::numerics::NumericsError;
use std::fmt;

/// Why a model evaluation could not produce a valid result.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A configuration value is missing, inconsistent or out of its physical range.
    Config(String),
    /// An input (control, parameter or state) is non-finite or outside its documented limits.
    InvalidInput(String),
    /// The altitude is outside the range of the atmosphere model (m).
    AltitudeOutOfRange {
        altitude_m: f64,
        min_m: f64,
        max_m: f64,
    },
    /// The flow deflection exceeds the maximum for an attached oblique shock.
    DetachedShock {
        mach: f64,
        deflection_rad: f64,
        max_deflection_rad: f64,
    },
    /// The Mach number is below the validity of a method (e.g. piston theory needs M >= ~4).
    MachOutOfRange {
        mach: f64,
        min: f64,
        what: &'static str,
    },
    /// The flow expanded beyond the Prandtl-Meyer limit (vacuum).
    ExpansionLimit { mach: f64, turn_rad: f64 },
    /// The combustor is thermally choked and the requested heat addition cannot be realised.
    ThermalChoke {
        mach_in: f64,
        t0_ratio_requested: f64,
        t0_ratio_max: f64,
    },
    /// The state left the region where the equations of motion are valid (altitude <= 0, ...).
    Envelope(String),
    /// A numerical solver failed to converge.
    NoConvergence(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Config(m) => write!(f, "configuration error: {m}"),
            ModelError::InvalidInput(m) => write!(f, "invalid input: {m}"),
            ModelError::AltitudeOutOfRange { altitude_m, min_m, max_m } => write!(
                f,
                "altitude {altitude_m:.1} m is outside the atmosphere model range [{min_m}, {max_m}] m"
            ),
            ModelError::DetachedShock { mach, deflection_rad, max_deflection_rad } => write!(
                f,
                "detached shock: deflection {:.3} deg exceeds the maximum {:.3} deg at Mach {mach:.3}",
                deflection_rad.to_degrees(),
                max_deflection_rad.to_degrees()
            ),
            ModelError::MachOutOfRange { mach, min, what } => {
                write!(
                    f,
                    "Mach {} is below the validity ({min}) of {what}",
                    below(*mach, *min)
                )
            }
            ModelError::ExpansionLimit { mach, turn_rad } => write!(
                f,
                "Prandtl-Meyer expansion of {:.3} deg from Mach {mach:.3} exceeds the vacuum limit",
                turn_rad.to_degrees()
            ),
            ModelError::ThermalChoke { mach_in, t0_ratio_requested, t0_ratio_max } => write!(
                f,
                "combustor thermally choked: total-temperature ratio {t0_ratio_requested:.4} \
                 requested, {t0_ratio_max:.4} possible at inlet Mach {mach_in:.3}"
            ),
            ModelError::Envelope(m) => write!(f, "left the valid flight envelope: {m}"),
            ModelError::NoConvergence(m) => write!(f, "no convergence: {m}"),
        }
    }
}

impl std::error::Error for ModelError {}

/// An integrator's failure as the model reports it: a non-finite state leaves the envelope, a
/// collapsed step or non-finite matrix functions are a failure to converge.
impl From<NumericsError> for ModelError {
    fn from(e: NumericsError) -> ModelError {
        match e {
            NumericsError::NonFinite { .. } => ModelError::Envelope(e.to_string()),
            NumericsError::StepBelowMinimum { .. } | NumericsError::PhiNotFinite => {
                ModelError::NoConvergence(e.to_string())
            }
        }
    }
}

/// Result alias of the physics.
pub type ModelResult<T> = Result<T, ModelError>;

/// Returns `Err(InvalidInput)` naming `what` unless `value` is finite.
pub fn require_finite(value: f64, what: &str) -> ModelResult<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::InvalidInput(format!(
            "{what} is not finite ({value})"
        )))
    }
}

/// `mach` with the fewest decimals (at least three) that still show it below `min` (a local
/// Mach of 3.4996 against a validity of 3.5 reads "3.4996", not "3.500").
fn below(mach: f64, min: f64) -> String {
    (3..=17)
        .map(|p| format!("{mach:.p$}"))
        .find(|s| s.parse::<f64>().is_ok_and(|v| v < min))
        .unwrap_or_else(|| format!("{mach}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The message prints the panel's Mach, to the decimals that show it below the threshold.
    #[test]
    fn mach_below_validity_prints_the_panels_mach() {
        let e = |mach| {
            ModelError::MachOutOfRange {
                mach,
                min: 3.5,
                what: "piston theory",
            }
            .to_string()
        };
        assert!(
            e(3.4996).starts_with("Mach 3.4996 is below the validity (3.5)"),
            "{}",
            e(3.4996)
        );
        assert!(e(2.0).starts_with("Mach 2.000 is below"), "{}", e(2.0));
    }
}
