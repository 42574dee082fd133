//! Integration of the fast state between two times: fixed-step Runge-Kutta sub-steps of equal
//! length that land exactly on the end time, or error-controlled Dormand-Prince 5(4) steps.
//! The derivative is a closure, so the integrators know nothing of the vehicle.

use super::exponential::{self, EtdState, PhiCache};
pub use super::options::Integrator;
use crate::model::dynamics::{dp45_factor, dp45_trial, rk_step, substeps, DpWork, RkWork};
use crate::model::error::{ModelError, ModelResult};

/// Smallest step of the error-controlled integrator before it gives up (s).
pub const ADAPTIVE_MIN_STEP_S: f64 = 1e-9;
/// Two times closer than this fraction of the time scale are the same time.
pub const EVENT_TIME_REL_TOL: f64 = 1e-9;

/// A step that could not be completed: the state is left at the last good sub-step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFailure {
    /// Time of the last successfully completed sub-step (s).
    pub t_last_good_s: f64,
    /// Why the step stopped.
    pub error: ModelError,
}

/// The integrated part of the dynamic state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FastState {
    /// Model time (s).
    pub t_s: f64,
    /// The state vector (see [`super::plant::Layout`]).
    pub x: Vec<f64>,
    /// Step the error-controlled integrator proposes next (s).
    pub adaptive_h_s: f64,
    /// The exponential integrator's linear part and previous point (empty for the others).
    pub etd: EtdState,
}

/// Work arrays of the integrators, sized once.
#[derive(Debug, Clone, Default)]
pub struct IntegratorWork {
    rk: RkWork,
    dp: DpWork,
    /// The state at the start of a sub-step (restored when the sub-step fails).
    saved: Vec<f64>,
    /// The trial state of an error-controlled or exponential step.
    trial: Vec<f64>,
    /// dx/dt at the start of an exponential step, and its matrix functions.
    fx: Vec<f64>,
    phi: PhiCache,
}

impl Integrator {
    /// Integrates `s` from `s.t_s` to `t_b` with steps no longer than `h_max_s`. `first` is
    /// dx/dt at the start when the caller already has it; `f(x, dx)` writes dx/dt.
    pub fn advance(
        &self,
        h_max_s: f64,
        t_b: f64,
        s: &mut FastState,
        first: Option<&[f64]>,
        work: &mut IntegratorWork,
        mut f: impl FnMut(&[f64], &mut [f64]) -> ModelResult<()>,
    ) -> Result<(), StepFailure> {
        let t_a = s.t_s;
        if t_b - t_a <= 0.0 {
            return Ok(());
        }
        match *self {
            Integrator::Fixed(method) => {
                let n = substeps(t_b - t_a, h_max_s);
                let hs = (t_b - t_a) / n as f64;
                work.saved.resize(s.x.len(), 0.0);
                for i in 0..n {
                    let t = t_a + i as f64 * hs;
                    work.saved.copy_from_slice(&s.x);
                    let first = if i == 0 { first } else { None };
                    let r = rk_step(
                        method,
                        t,
                        hs,
                        &mut s.x,
                        &mut work.rk,
                        first,
                        |_, xs, dxs| f(xs, dxs),
                    )
                    .and_then(|_| check_finite(&s.x));
                    if let Err(error) = r {
                        s.x.copy_from_slice(&work.saved);
                        s.t_s = t;
                        return Err(StepFailure {
                            t_last_good_s: t,
                            error,
                        });
                    }
                    s.t_s = if i + 1 == n { t_b } else { t + hs };
                }
                Ok(())
            }
            Integrator::DormandPrince45 { tolerance } => {
                adaptive(tolerance, h_max_s, t_b, s, work, f)
            }
            Integrator::Exponential => exponential_steps(h_max_s, t_b, s, first, work, f),
        }
    }
}

/// Error-controlled integration to `t_b`: Dormand-Prince 5(4) steps no longer than `h_max`,
/// the last one shortened to land on `t_b`. A trial step whose derivative cannot be evaluated
/// (it overshot out of the valid region) is retried at a quarter of its size; below
/// `ADAPTIVE_MIN_STEP_S` the failure is reported.
fn adaptive(
    tol: f64,
    h_max: f64,
    t_b: f64,
    s: &mut FastState,
    work: &mut IntegratorWork,
    mut f: impl FnMut(&[f64], &mut [f64]) -> ModelResult<()>,
) -> Result<(), StepFailure> {
    let mut t = s.t_s;
    work.trial.resize(s.x.len(), 0.0);
    let end_tol = EVENT_TIME_REL_TOL * t_b.abs().max(1.0);
    while t < t_b - end_tol {
        let remaining = t_b - t;
        let mut h = s.adaptive_h_s.min(h_max).min(remaining);
        loop {
            let trial = dp45_trial(
                t,
                h,
                &s.x,
                &mut work.trial,
                tol,
                tol,
                &mut work.dp,
                |_, xs, dxs| f(xs, dxs),
            );
            let (ok, factor, error) = match trial {
                Ok(err) if err.is_finite() => (err <= 1.0, dp45_factor(err), None),
                Ok(_) => (false, 0.25, None),
                Err(e) => (false, 0.25, Some(e)),
            };
            if ok {
                let last = h >= remaining - end_tol;
                s.x.copy_from_slice(&work.trial);
                t = if last { t_b } else { t + h };
                if !last {
                    s.adaptive_h_s = (h * factor).min(h_max);
                }
                break;
            }
            h *= factor;
            if h < ADAPTIVE_MIN_STEP_S {
                s.t_s = t;
                return Err(StepFailure {
                    t_last_good_s: t,
                    error: error.unwrap_or_else(|| {
                        ModelError::NoConvergence(format!(
                            "error-controlled integrator: step below {ADAPTIVE_MIN_STEP_S} s at t = {t} s"
                        ))
                    }),
                });
            }
        }
        s.t_s = t;
    }
    Ok(())
}

/// Exponential steps of equal length to `t_b` (see [`super::exponential`]). Without `first`
/// (a changed input, a slow-model update since the last point) the previous point is not used.
fn exponential_steps(
    h_max: f64,
    t_b: f64,
    s: &mut FastState,
    first: Option<&[f64]>,
    work: &mut IntegratorWork,
    mut f: impl FnMut(&[f64], &mut [f64]) -> ModelResult<()>,
) -> Result<(), StepFailure> {
    let t_a = s.t_s;
    let n = substeps(t_b - t_a, h_max);
    let hs = s.etd.step_for((t_b - t_a) / n as f64);
    let len = s.x.len();
    work.fx.resize(len, 0.0);
    work.trial.resize(len, 0.0);
    let fail = |t_last_good_s, error| StepFailure {
        t_last_good_s,
        error,
    };
    match first {
        Some(d) if d.len() == len => work.fx.copy_from_slice(d),
        _ => {
            s.etd.forget_history();
            f(&s.x, &mut work.fx).map_err(|e| fail(t_a, e))?;
        }
    }
    for i in 0..n {
        let t = t_a + i as f64 * hs;
        exponential::step(
            &mut s.etd,
            &mut work.phi,
            hs,
            &s.x,
            &work.fx,
            &mut work.trial,
            &mut f,
        )
        .and_then(|_| check_finite(&work.trial))
        .map_err(|e| fail(t, e))?;
        s.x.copy_from_slice(&work.trial);
        s.t_s = if i + 1 == n { t_b } else { t + hs };
        if i + 1 < n {
            f(&s.x, &mut work.fx).map_err(|e| fail(s.t_s, e))?;
        }
    }
    Ok(())
}

/// A state entry that became NaN or infinite ends the step.
fn check_finite(x: &[f64]) -> ModelResult<()> {
    match x.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(ModelError::Envelope(format!(
            "state entry {i} became non-finite"
        ))),
    }
}
