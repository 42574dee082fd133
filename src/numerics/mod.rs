//! Numerical integration of dx/dt = f(t, x), knowing nothing of what x describes: fixed-step
//! Runge-Kutta methods, the embedded Dormand-Prince 5(4) pair, and exponential Adams (ETD)
//! steps with their matrix functions. The right-hand side is a [`RightHandSide`]; every
//! integrator is generic over it (monomorphized, no dynamic dispatch), and works in buffers
//! sized once (no allocation after the first step).
//!
//! | part | module |
//! |---|---|
//! | the classical fixed-step methods | [`runge_kutta`] |
//! | the Dormand-Prince 5(4) pair | [`dormand_prince`] |
//! | exponential Adams steps, their state and phi functions | [`exponential`] |
//! | stepping over an interval (sub-steps, step control, the level ladder) | [`stepping`] |

pub mod dormand_prince;
pub mod exponential;
pub mod runge_kutta;
pub mod stepping;

use std::fmt;

/// The right-hand side of dx/dt = f(t, x).
pub trait RightHandSide {
    /// Why f could not be evaluated; an integrator's own failures convert into it.
    type Error: From<NumericsError>;

    /// Writes f(t, x) into `dx` (`t` in s, `x` and `dx` of the same length).
    fn derivative(&mut self, t_s: f64, x: &[f64], dx: &mut [f64]) -> Result<(), Self::Error>;

    /// Whether a linear part L computed at `x_ref` should be recomputed at `x` before the next
    /// exponential step (the scheme's order holds for any L; a near Jacobian keeps the
    /// remainder f - L x small). Default: never, beside the refreshes the state asks for.
    fn linearization_drifted(&self, _x: &[f64], _x_ref: &[f64]) -> bool {
        false
    }
}

/// A closure `f(t, x, dx)` is a right-hand side.
impl<F, E> RightHandSide for F
where
    F: FnMut(f64, &[f64], &mut [f64]) -> Result<(), E>,
    E: From<NumericsError>,
{
    type Error = E;

    fn derivative(&mut self, t_s: f64, x: &[f64], dx: &mut [f64]) -> Result<(), E> {
        self(t_s, x, dx)
    }
}

/// The integrators' own failures.
#[derive(Debug, Clone, PartialEq)]
pub enum NumericsError {
    /// State entry `entry` became NaN or infinite.
    NonFinite { entry: usize },
    /// The error-controlled step fell below `min_step_s` at the time `t_s` (s).
    StepBelowMinimum { min_step_s: f64, t_s: f64 },
    /// The phi functions of the linear part are not finite.
    PhiNotFinite,
}

impl fmt::Display for NumericsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NumericsError::NonFinite { entry } => {
                write!(f, "state entry {entry} became non-finite")
            }
            NumericsError::StepBelowMinimum { min_step_s, t_s } => write!(
                f,
                "error-controlled integrator: step below {min_step_s} s at t = {t_s} s"
            ),
            NumericsError::PhiNotFinite => write!(
                f,
                "exponential integrator: phi functions of the Jacobian are not finite"
            ),
        }
    }
}

impl std::error::Error for NumericsError {}

/// Whether `a` and `b` hold the same values to the bit (same length, and NaN equal to itself
/// only with the same payload): what a cache of results keyed on numbers must compare. No early
/// exit: the differences of all entries are or-ed together, which vectorizes.
pub fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .fold(0, |d, (x, y)| d | (x.to_bits() ^ y.to_bits()))
            == 0
}

#[cfg(test)]
mod tests;
