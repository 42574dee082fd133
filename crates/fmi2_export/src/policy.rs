//! The co-simulation policy every FMU of this workspace follows, written without FMI 2.0 types
//! so that another FMI version's face can share it: the experiment's time interval, the checks
//! of a communication step against the FMU's time and the stop time, and the tolerance of those
//! checks. The FMI 2.0 face ([`crate::instance`]) applies it; the models never see it.
//!
//! The rules are FMI 2.0.4's (Modelica Association, "Functional Mock-up Interface for Model
//! Exchange and Co-Simulation", version 2.0.4, 2022): section 4.2.1 for fmi2SetupExperiment's
//! interval, section 4.2.2 for fmi2DoStep's communication point and step size.

/// Relative tolerance (on `max(|t|, 1)` s) of the match between the master's communication
/// point and the FMU's time, and of a step's end against the stop time: the master sums step
/// sizes in floating point, so its `t_c` may differ from ours in the last bits.
pub const TIME_MATCH_REL_TOL: f64 = 1e-9;

/// The time line of one experiment: its interval, where the FMU stands on it, and whether the
/// model stopped itself (FMI's fmi2Terminated). All times in s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// The experiment's start time (fmi2SetupExperiment; 0 until it is called).
    pub start: f64,
    /// Its stop time, when the master gave a finite one.
    pub stop: Option<f64>,
    /// The FMU's time: the end of the last successful communication step.
    pub time: f64,
    /// The model stopped itself (it left its envelope): no step may follow.
    pub terminated: bool,
}

impl Default for Clock {
    fn default() -> Self {
        Clock {
            start: 0.0,
            stop: None,
            time: 0.0,
            terminated: false,
        }
    }
}

impl Clock {
    /// fmi2SetupExperiment's checks: a finite start, a positive tolerance when one is given, a
    /// stop time not before the start. An infinite stop time is none. Nothing changes on a
    /// refusal.
    pub fn setup(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("startTime {start} is not finite"));
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!("tolerance {t} must be positive"));
            }
        }
        if let Some(s) = stop {
            if s.is_nan() || s < start {
                return Err(format!("stopTime {s} before startTime {start}"));
            }
        }
        self.start = start;
        self.time = start;
        self.stop = stop.filter(|s| s.is_finite());
        Ok(())
    }

    /// The clock a restored FMU state holds, checked as a clock of [`Clock::setup`] and steps
    /// can be: a finite start, a finite time not before it, a stop time (an infinite one is
    /// none) not before the start. A serialized state that fails is refused, so the FMU's time
    /// (FMI 3.0's `time`, fmi2LastSuccessfulTime) is never NaN.
    pub fn restored(
        start: f64,
        stop: Option<f64>,
        time: f64,
        terminated: bool,
    ) -> Result<Clock, String> {
        if !(start.is_finite() && time.is_finite() && time >= start) {
            return Err(format!(
                "the time {time} s or the start time {start} s is not finite, or the time is \
                 before the start"
            ));
        }
        if stop.is_some_and(|s| s.is_nan() || s < start) {
            return Err(format!("stopTime {stop:?} before startTime {start}"));
        }
        Ok(Clock {
            start,
            stop: stop.filter(|s| s.is_finite()),
            time,
            terminated,
        })
    }

    /// The tolerance of the time checks at the FMU's time, s.
    fn tolerance(&self) -> f64 {
        TIME_MATCH_REL_TOL * self.time.abs().max(1.0)
    }

    /// fmi2DoStep's checks of a step from `t_c` by `h` s: both finite, `h` positive, `t_c` the
    /// FMU's time, the end not past the stop time (landing on it is fine).
    pub fn check_step(&self, t_c: f64, h: f64) -> Result<(), String> {
        if !t_c.is_finite() || !h.is_finite() {
            return Err(format!(
                "communication point {t_c} or step {h} is not finite"
            ));
        }
        if h <= 0.0 {
            return Err(format!("communicationStepSize must be > 0, got {h}"));
        }
        let tol = self.tolerance();
        if (t_c - self.time).abs() > tol {
            return Err(format!(
                "currentCommunicationPoint {t_c} does not match the FMU time {}",
                self.time
            ));
        }
        if let Some(stop) = self.stop {
            if t_c + h > stop + tol {
                return Err(format!("step to {} passes stopTime {stop}", t_c + h));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn clock(start: f64, stop: Option<f64>) -> Clock {
        let mut c = Clock::default();
        c.setup(None, start, stop).unwrap();
        c
    }

    /// FMI 2.0.4 section 4.2.1: the interval [start, stop] must be one; refusals change nothing.
    #[test]
    fn ref_fmi2_setup_refuses_an_interval_that_is_not_one() {
        let mut c = clock(1.0, Some(2.0));
        let before = c;
        assert!(c.setup(None, f64::NAN, None).is_err());
        assert!(c.setup(None, 0.0, Some(-1.0)).is_err());
        assert!(c.setup(None, 0.0, Some(f64::NAN)).is_err());
        assert!(c.setup(Some(0.0), 0.0, None).is_err());
        assert!(c.setup(Some(f64::INFINITY), 0.0, None).is_err());
        assert_eq!(c, before);
        assert!(c.setup(Some(1e-6), 0.0, Some(f64::INFINITY)).is_ok());
        assert_eq!(c.stop, None, "an infinite stop time is none");
    }

    /// FMI 2.0.4 section 4.2.2: the step starts at the FMU's time (within the tolerance),
    /// is positive and may land on, not pass, the stop time.
    #[test]
    fn ref_fmi2_step_checked_against_the_time_and_the_stop_time() {
        let c = clock(0.0, Some(1.0));
        assert!(c.check_step(0.0, 1.0).is_ok());
        assert!(c.check_step(0.0, 1.0 + 0.5 * TIME_MATCH_REL_TOL).is_ok());
        assert!(c.check_step(0.0, 1.0 + 2.0 * TIME_MATCH_REL_TOL).is_err());
        assert!(c.check_step(0.5 * TIME_MATCH_REL_TOL, 0.5).is_ok());
        assert!(c.check_step(2.0 * TIME_MATCH_REL_TOL, 0.5).is_err());
        assert!(c.check_step(0.0, 0.0).is_err());
        assert!(c.check_step(0.0, -0.1).is_err());
        assert!(c.check_step(f64::NAN, 0.1).is_err());
        assert!(c.check_step(0.0, f64::INFINITY).is_err());
    }
}
