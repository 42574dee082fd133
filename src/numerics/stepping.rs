//! Integration between two times: fixed-step Runge-Kutta sub-steps of equal length that land
//! exactly on the end time, error-controlled Dormand-Prince 5(4) steps, or exponential steps,
//! fixed or error-controlled.
//!
//! The error-controlled exponential steps ([`adaptive_exponential_steps`]) take their length
//! from a ladder `h_k = h0 2^k`, k = 0..K, `h_K <= max_step` ([`Ladder`]),
//! each shortened to the equal steps that land on the end of the interval (a communication
//! point or a slow-model update). Before each step the local error of a step of each length
//! is estimated from what the history already holds (the third divided difference of N,
//! [`EtdState::error_estimate`]: no evaluation, no rejected steps) in the norm
//! `max_i |e_i| / (tolerance scale_i)`: the level drops to the longest step within the
//! tolerance as soon as its own step exceeds it, and rises by one after [`LEVEL_HOLD_STEPS`]
//! steps at a level when the next level's step stays within [`LEVEL_UP_MARGIN`] of it (a
//! factor 2 of hysteresis: the estimate grows with h^4, 16 per level). Level 0 is the
//! fixed-step method's step, so the error-controlled method is never less accurate than it
//! where the solution is not smooth; an input change returns it to level 0 (the caller, with
//! [`EtdState::restart`] or [`EtdState::drop_to_level_0`]). The steps use the history at any
//! spacing (the Adams polynomial through unequally spaced points), so a level change costs
//! nothing but the phi functions of the new step, which [`PhiCache`] keeps for a few step sizes.

use super::dormand_prince::{dp45_factor, dp45_trial, DpWork};
use super::exponential::{self, EtdState, PhiCache, Spacing};
use super::runge_kutta::{rk_step, substeps, RkWork, RungeKutta};
use super::{NumericsError, RightHandSide};

/// Smallest step of the error-controlled integrator before it gives up (s).
pub const ADAPTIVE_MIN_STEP_S: f64 = 1e-9;
/// Two times closer than this fraction of the time scale are the same time.
pub const EVENT_TIME_REL_TOL: f64 = 1e-9;

/// Steps at a level before the error-controlled exponential method may rise to the next (the
/// history then spans the new spacing).
pub const LEVEL_HOLD_STEPS: u64 = 4;
/// The next level's estimated error, as a fraction of the tolerance, below which the level
/// rises.
pub const LEVEL_UP_MARGIN: f64 = 0.5;
/// Most levels of the ladder (2^40 integrator steps: beyond any communication step).
const MAX_LEVELS: u64 = 40;

/// A step that could not be completed: the state is left at the last good sub-step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFailure<E> {
    /// Time of the last successfully completed sub-step (s).
    pub t_last_good_s: f64,
    /// Why the step stopped.
    pub error: E,
}

/// What the integrators advance: the time, the state and the step control's memory.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct OdeState {
    /// Time (s).
    pub t_s: f64,
    /// The state vector.
    pub x: Vec<f64>,
    /// Step the error-controlled integrator proposes next (s).
    pub adaptive_h_s: f64,
    /// The exponential integrator's linear part and previous point (empty for the others).
    pub etd: EtdState,
}

/// Work arrays of the integrators, sized once.
#[derive(Debug, Clone, Default)]
pub struct Work {
    rk: RkWork,
    dp: DpWork,
    /// The state at the start of a sub-step (restored when the sub-step fails).
    saved: Vec<f64>,
    /// The trial state of an error-controlled or exponential step.
    trial: Vec<f64>,
    /// dx/dt at the start of an exponential step, and its matrix functions.
    fx: Vec<f64>,
    phi: PhiCache,
    /// Scale of each state entry in the error norm of the error-controlled exponential steps
    /// (its unit; 0 or infinite: not controlled), and 1 / (tolerance scale).
    pub error_scales: Vec<f64>,
    inv_w: Vec<f64>,
}

/// Fixed steps of `method` to `t_b`: the fewest equal sub-steps no longer than `h_max` that
/// land on `t_b`. `first` is f at the start when the caller already has it.
pub fn runge_kutta_steps<R: RightHandSide>(
    method: RungeKutta,
    h_max: f64,
    t_b: f64,
    s: &mut OdeState,
    first: Option<&[f64]>,
    work: &mut Work,
    f: &mut R,
) -> Result<(), StepFailure<R::Error>> {
    let t_a = s.t_s;
    if t_b - t_a <= 0.0 {
        return Ok(());
    }
    let n = substeps(t_b - t_a, h_max);
    let hs = (t_b - t_a) / n as f64;
    work.saved.resize(s.x.len(), 0.0);
    for i in 0..n {
        let t = t_a + i as f64 * hs;
        work.saved.copy_from_slice(&s.x);
        let first = if i == 0 { first } else { None };
        let r = rk_step(method, t, hs, &mut s.x, &mut work.rk, first, f)
            .and_then(|_| check_finite(&s.x).map_err(R::Error::from));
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

/// Error-controlled integration to `t_b`: Dormand-Prince 5(4) steps no longer than `h_max`,
/// the last one shortened to land on `t_b`. A trial step whose derivative cannot be evaluated
/// (it overshot out of the valid region) is retried at a quarter of its size; below
/// `ADAPTIVE_MIN_STEP_S` the failure is reported.
pub fn dormand_prince_steps<R: RightHandSide>(
    tol: f64,
    h_max: f64,
    t_b: f64,
    s: &mut OdeState,
    work: &mut Work,
    f: &mut R,
) -> Result<(), StepFailure<R::Error>> {
    let mut t = s.t_s;
    work.trial.resize(s.x.len(), 0.0);
    let end_tol = EVENT_TIME_REL_TOL * t_b.abs().max(1.0);
    while t < t_b - end_tol {
        let remaining = t_b - t;
        let mut h = s.adaptive_h_s.min(h_max).min(remaining);
        loop {
            let trial = dp45_trial(t, h, &s.x, &mut work.trial, tol, tol, &mut work.dp, f);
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
                        R::Error::from(NumericsError::StepBelowMinimum {
                            min_step_s: ADAPTIVE_MIN_STEP_S,
                            t_s: t,
                        })
                    }),
                });
            }
        }
        s.t_s = t;
    }
    Ok(())
}

/// Exponential steps of equal length to `t_b`, none longer than `h_max` (see [`super::exponential`]). Without `first`
/// (a changed input, a slow-model update since the last point) the previous point is not used.
pub fn exponential_steps<R: RightHandSide>(
    h_max: f64,
    t_b: f64,
    s: &mut OdeState,
    first: Option<&[f64]>,
    work: &mut Work,
    f: &mut R,
) -> Result<(), StepFailure<R::Error>> {
    let t_a = s.t_s;
    if t_b - t_a <= 0.0 {
        return Ok(());
    }
    let n = substeps(t_b - t_a, h_max);
    let hs = s.etd.step_for((t_b - t_a) / n as f64);
    let fail = |t_last_good_s, error| StepFailure {
        t_last_good_s,
        error,
    };
    start_exponential(s, first, work, f).map_err(|e| fail(t_a, e))?;
    for i in 0..n {
        let t = t_a + i as f64 * hs;
        exponential_step(s, work, Spacing::Equal, hs, f).map_err(|e| fail(t, e))?;
        s.t_s = if i + 1 == n { t_b } else { t + hs };
        if i + 1 < n {
            f.derivative(s.t_s, &s.x, &mut work.fx)
                .map_err(|e| fail(s.t_s, e))?;
        }
    }
    Ok(())
}

/// The step lengths of the error-controlled exponential steps: `h0 2^k`, k = 0..=top.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ladder {
    pub h0: f64,
    pub top: u64,
}

impl Ladder {
    /// The ladder from `h0` up to `max_step` (below `h0`, the ladder is `h0` alone).
    pub fn new(h0: f64, max_step: f64) -> Ladder {
        let mut top = 0;
        while top < MAX_LEVELS && h0 * 2f64.powi(top as i32 + 1) <= max_step * (1.0 + 1e-12) {
            top += 1;
        }
        Ladder { h0, top }
    }

    /// The step of level `k` over the remaining `rem` (s): equal steps of at most `h0 2^k` that
    /// land on its end, and how many.
    fn step(&self, k: u64, rem: f64, etd: &EtdState) -> (usize, f64) {
        let n = substeps(rem, self.h0 * 2f64.powi(k as i32));
        (n, etd.step_for(rem / n as f64))
    }
}

/// The level of the next error-controlled step over the remaining `rem` (s), from the error
/// estimate `estimate()` (None: no estimate yet, the level stays), which is made only where the
/// level could change: the longest step within the tolerance below a level whose step exceeds
/// it; one level up when the next level's step is longer, `LEVEL_HOLD_STEPS` steps have been
/// taken at this one and the next one's estimate is within `LEVEL_UP_MARGIN` of the tolerance.
fn choose_level(
    ladder: &Ladder,
    rem: f64,
    etd: &mut EtdState,
    estimate: impl FnOnce(&EtdState) -> Option<exponential::ErrorPolynomial>,
) {
    let k0 = etd.level.min(ladder.top);
    let longer =
        |k: u64, etd: &EtdState| ladder.step(k + 1, rem, etd).1 > ladder.step(k, rem, etd).1;
    let may_rise = k0 < ladder.top && etd.level_steps >= LEVEL_HOLD_STEPS && longer(k0, etd);
    if k0 == 0 && !may_rise {
        return;
    }
    let Some(e) = estimate(etd) else { return };
    let at = |k: u64, etd: &EtdState| e.at(ladder.step(k, rem, etd).1);
    let mut k = k0;
    while k > 0 && at(k, etd) > 1.0 {
        k -= 1;
    }
    if k == k0 && may_rise && at(k + 1, etd) <= LEVEL_UP_MARGIN {
        k += 1;
    }
    if k != etd.level {
        etd.level = k;
        etd.level_steps = 0;
    }
}

/// Error-controlled exponential steps to `t_b` (see the module doc). Without `first` the
/// history is forgotten, as for the fixed steps; the level stays.
pub fn adaptive_exponential_steps<R: RightHandSide>(
    tolerance: f64,
    ladder: Ladder,
    t_b: f64,
    s: &mut OdeState,
    first: Option<&[f64]>,
    work: &mut Work,
    f: &mut R,
) -> Result<(), StepFailure<R::Error>> {
    if t_b - s.t_s <= 0.0 {
        return Ok(());
    }
    // sized here (allocation-free in later calls), filled at the first estimate
    work.inv_w.resize(s.x.len(), 0.0);
    let fail = |t_last_good_s, error| StepFailure {
        t_last_good_s,
        error,
    };
    let mut t = s.t_s;
    start_exponential(s, first, work, f).map_err(|e| fail(t, e))?;
    // the weights of the error norm, computed at the first estimate (most steps make none)
    let mut weighted = false;
    loop {
        let rem = t_b - t;
        let (x, fx, phi) = (&s.x, &work.fx, &mut work.phi);
        let (inv_w, scales) = (&mut work.inv_w, &work.error_scales);
        choose_level(&ladder, rem, &mut s.etd, |etd| {
            if !weighted {
                inverse_weights(inv_w, scales, tolerance);
                weighted = true;
            }
            etd.error_estimate(x, fx, inv_w, phi)
        });
        let (n, hs) = ladder.step(s.etd.level.min(ladder.top), rem, &s.etd);
        exponential_step(s, work, Spacing::Any, hs, f).map_err(|e| fail(t, e))?;
        s.etd.level_steps = s.etd.level_steps.saturating_add(1);
        t = if n == 1 { t_b } else { t + hs };
        s.t_s = t;
        if n == 1 {
            return Ok(());
        }
        f.derivative(t, &s.x, &mut work.fx)
            .map_err(|e| fail(t, e))?;
    }
}

/// `inv_w[i] = 1 / (tolerance scales[i])`, 0 where the scale is missing, zero or not finite
/// (the entry is not controlled).
fn inverse_weights(inv_w: &mut [f64], scales: &[f64], tolerance: f64) {
    for (i, w) in inv_w.iter_mut().enumerate() {
        let scale = scales.get(i).copied().unwrap_or(0.0);
        *w = if scale > 0.0 && scale.is_finite() {
            1.0 / (tolerance * scale)
        } else {
            0.0
        };
    }
}

/// Sizes the exponential steps' work space and puts f at the start in `work.fx`: `first` when
/// the caller has it, else evaluated, with the history forgotten (a changed input or a
/// slow-model update since the last point).
fn start_exponential<R: RightHandSide>(
    s: &mut OdeState,
    first: Option<&[f64]>,
    work: &mut Work,
    f: &mut R,
) -> Result<(), R::Error> {
    let len = s.x.len();
    work.fx.resize(len, 0.0);
    work.trial.resize(len, 0.0);
    match first {
        Some(d) if d.len() == len => work.fx.copy_from_slice(d),
        _ => {
            s.etd.forget_history();
            f.derivative(s.t_s, &s.x, &mut work.fx)?;
        }
    }
    Ok(())
}

/// One exponential step of length `h` from `s.x` (with `work.fx` = f there), checked finite
/// and taken into `s.x`.
fn exponential_step<R: RightHandSide>(
    s: &mut OdeState,
    work: &mut Work,
    spacing: Spacing,
    h: f64,
    f: &mut R,
) -> Result<(), R::Error> {
    exponential::step(
        &mut s.etd,
        &mut work.phi,
        spacing,
        s.t_s,
        h,
        &s.x,
        &work.fx,
        &mut work.trial,
        f,
    )
    .and_then(|_| check_finite(&work.trial).map_err(R::Error::from))?;
    s.x.copy_from_slice(&work.trial);
    Ok(())
}

/// A state entry that became NaN or infinite ends the step.
fn check_finite(x: &[f64]) -> Result<(), NumericsError> {
    match x.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(entry) => Err(NumericsError::NonFinite { entry }),
    }
}
