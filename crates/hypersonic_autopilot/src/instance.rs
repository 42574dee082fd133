//! One autopilot instance: the FMI state machine over the value array, the control law of
//! `autopilot_law` and its two integrators.
//!
//! The outputs are increments on the vehicle's trim controls: the law is evaluated with zero
//! reference elevator and equivalence ratio, so `delta_elevator` and `delta_equivalence_ratio`
//! go straight to the vehicle inputs of the same names (vehicle run with `sas_enabled = false`).
//! They are direct feedthrough of the inputs, computed whenever they are read. Over a
//! communication step the inputs are held, so the integrators advance exactly by
//! `error * h` (the master's zero-order hold).

use crate::variables::{self as vars, vr, GUID, LOG_CATEGORIES, REAL_VARS};
use autopilot_law::{law, Commands, Feedback, Gains, LawOutput, Reference};
use fmi2_export::envelope::{self, Envelope, Reader, Writer};
use fmi2_export::logger::Logger;
use fmi2_export::machine::Mode;
use fmi2_export::model::Model;
use fmi2_export::types::fmi2Status::{self, *};
use fmi2_export::types::{fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2Terminated};
use fmi2_export::values::{settable, unknown_vr};
use libc::c_char;

pub const INSTANCE_MAGIC: u64 = 0x4841_505f_464d_5532; // "HAP_FMU2"

/// The envelope of this FMU's serialized states.
pub const ENVELOPE: Envelope = Envelope {
    magic: b"HAPFMUS\0",
    version: 1,
    model: "HypersonicAutopilot",
};

/// Relative tolerance on the match between the master's communication point and our time.
const TIME_MATCH_REL_TOL: f64 = 1e-9;

/// `repr(C)` with the tag first: the pointer check reads only the first 8 bytes behind a
/// pointer, whatever else the struct holds.
#[repr(C)]
pub struct Instance {
    pub magic: u64,
    pub logger: Logger,
    pub mode: Mode,
    reals: Vec<f64>,
    time: f64,
    stop_time: Option<f64>,
}

impl Instance {
    pub fn new(logger: Logger) -> Instance {
        Instance {
            magic: INSTANCE_MAGIC,
            logger,
            mode: Mode::Instantiated,
            reals: vars::REAL_START.to_vec(),
            time: 0.0,
            stop_time: None,
        }
    }

    fn err(&self, msg: &str) -> fmi2Status {
        self.logger.error(msg);
        fmi2Error
    }

    /// The control law at the current inputs and integrator states.
    fn evaluate(&self) -> LawOutput {
        let r = &self.reals;
        let gains = Gains {
            k_q: r[vr::K_Q],
            k_alpha: r[vr::K_ALPHA],
            k_gamma: r[vr::K_GAMMA],
            k_h: r[vr::K_H],
            k_h_integral: r[vr::K_H_INTEGRAL],
            k_v: r[vr::K_V],
            k_v_integral: r[vr::K_V_INTEGRAL],
        };
        let reference = Reference {
            alpha_rad: r[vr::REFERENCE_ALPHA],
            elevator_rad: 0.0,
            equivalence_ratio: 0.0,
            altitude_m: r[vr::REFERENCE_ALTITUDE],
            velocity_m_s: r[vr::REFERENCE_VELOCITY],
        };
        let feedback = Feedback {
            alpha_rad: r[vr::ALPHA],
            q_rad_s: r[vr::PITCH_RATE],
            gamma_rad: r[vr::FLIGHT_PATH_ANGLE],
            altitude_m: r[vr::ALTITUDE],
            velocity_m_s: r[vr::VELOCITY],
            v_error_integral_m: r[vr::VELOCITY_ERROR_INTEGRAL],
            h_error_integral_m_s: r[vr::ALTITUDE_ERROR_INTEGRAL],
        };
        let commands = Commands {
            delta_altitude_m: r[vr::COMMAND_DELTA_ALTITUDE],
            delta_velocity_m_s: r[vr::COMMAND_DELTA_VELOCITY],
        };
        law(&gains, &reference, &feedback, &commands)
    }

    /// This FMU has Reals only: any other type's reference is unknown.
    pub fn no_such_type(&self, func: &str, vrs: &[u32]) -> fmi2Status {
        match vrs.first() {
            None => fmi2OK,
            Some(v) => self.err(&format!(
                "{func}: unknown value reference {v} (this FMU has Reals only)"
            )),
        }
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// The serialized state: mode, time, stop time (NaN for none), every Real.
    pub fn save(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.u64(self.mode as u64);
        w.f64(self.time);
        w.f64(self.stop_time.unwrap_or(f64::NAN));
        w.f64s(&self.reals);
        w.finish(&ENVELOPE, vars::GUID)
    }

    /// Restores a state of [`save`](Self::save); nothing changes when it is rejected.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = Reader {
            buf: envelope::open(bytes, &ENVELOPE, vars::GUID)?,
        };
        let mode = mode_of(r.u64()?)?;
        let time = r.f64()?;
        let stop = r.f64()?;
        let reals = r.f64s()?;
        r.done()?;
        if reals.len() != REAL_VARS.len() {
            return Err(format!(
                "serialized state has {} Reals, this FMU {}",
                reals.len(),
                REAL_VARS.len()
            ));
        }
        (self.mode, self.time, self.reals) = (mode, time, reals);
        self.stop_time = (!stop.is_nan()).then_some(stop);
        Ok(())
    }
}

/// The mode of a serialized state (the modes a state can be taken in).
fn mode_of(bits: u64) -> Result<Mode, String> {
    use Mode::*;
    [
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]
    .into_iter()
    .find(|m| *m as u64 == bits)
    .ok_or_else(|| format!("serialized state has an unknown mode {bits}"))
}

impl Model for Instance {
    const GUID: &'static str = GUID;
    const LOG_CATEGORIES: &'static [&'static str] = LOG_CATEGORIES;
    /// The autopilot reads no resources.
    type Setup = ();

    fn prepare(_resources: Option<&str>, _logger: &Logger) -> Result<(), String> {
        Ok(())
    }
    fn new(logger: Logger, (): ()) -> Self {
        Instance::new(logger)
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => fmi2OK,
            Err(e) => self.err(&e),
        }
    }
    /// The tolerance is not used: the law is algebraic and its integrators exact over a step.
    fn setup_experiment(&mut self, _tol: Option<f64>, start: f64, stop: Option<f64>) -> fmi2Status {
        if !start.is_finite() || stop.is_some_and(|s| s.is_nan() || s < start) {
            return self.err(&format!(
                "fmi2SetupExperiment: startTime {start} and stopTime {stop:?} are not a time interval"
            ));
        }
        self.time = start;
        self.stop_time = stop;
        fmi2OK
    }
    fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.mode = Mode::InitializationMode;
        fmi2OK
    }
    fn exit_initialization_mode(&mut self) -> fmi2Status {
        self.mode = Mode::StepComplete;
        fmi2OK
    }
    fn terminate(&mut self) -> fmi2Status {
        self.mode = Mode::Terminated;
        fmi2OK
    }
    fn reset(&mut self) -> fmi2Status {
        self.reals = vars::REAL_START.to_vec();
        (self.time, self.stop_time) = (0.0, None);
        self.mode = Mode::Instantiated;
        fmi2OK
    }
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        if let Some(bad) = unknown_vr(vrs, REAL_VARS.len()) {
            return self.err(&format!("fmi2GetReal: unknown value reference {bad}"));
        }
        let o = self.evaluate();
        self.reals[vr::DELTA_ELEVATOR] = o.elevator_rad;
        self.reals[vr::DELTA_EQUIVALENCE_RATIO] = o.equivalence_ratio;
        for (y, &v) in out.iter_mut().zip(vrs) {
            *y = self.reals[v as usize];
        }
        fmi2OK
    }
    fn get_integer(&mut self, vrs: &[u32], _out: &mut [i32]) -> fmi2Status {
        self.no_such_type("fmi2GetInteger", vrs)
    }
    fn get_boolean(&mut self, vrs: &[u32], _out: &mut [i32]) -> fmi2Status {
        self.no_such_type("fmi2GetBoolean", vrs)
    }
    fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const c_char>, fmi2Status> {
        match self.no_such_type("fmi2GetString", vrs) {
            fmi2OK => Ok(Vec::new()),
            s => Err(s),
        }
    }
    /// Every reference and value is checked before any is written.
    fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        if let Some(bad) = unknown_vr(vrs, REAL_VARS.len()) {
            return self.err(&format!("fmi2SetReal: unknown value reference {bad}"));
        }
        for (&v, x) in vrs.iter().zip(vals) {
            let info = &REAL_VARS[v as usize];
            if let Err(why) = settable(info, self.mode) {
                return self.err(&format!("fmi2SetReal: cannot set {:?} ({why})", info.name));
            }
            if !x.is_finite() {
                return self.err(&format!("fmi2SetReal: {} = {x} is not finite", info.name));
            }
        }
        for (&v, &x) in vrs.iter().zip(vals) {
            self.reals[v as usize] = x;
        }
        fmi2OK
    }
    fn set_integer(&mut self, vrs: &[u32], _values: &[i32]) -> fmi2Status {
        self.no_such_type("fmi2SetInteger", vrs)
    }
    fn set_boolean(&mut self, vrs: &[u32], _values: &[bool]) -> fmi2Status {
        self.no_such_type("fmi2SetBoolean", vrs)
    }
    fn set_string(&mut self, vrs: &[u32], _values: &[String]) -> fmi2Status {
        self.no_such_type("fmi2SetString", vrs)
    }
    fn save_state(&self) -> Result<Vec<u8>, String> {
        Ok(self.save())
    }
    fn restore_state(&mut self, bytes: &[u8]) -> fmi2Status {
        match self.restore(bytes) {
            Ok(()) => fmi2OK,
            Err(e) => {
                self.logger
                    .error(&format!("fmi2SetFMUstate: FMU state rejected: {e}"));
                fmi2Error
            }
        }
    }
    /// Checked by restoring into a scratch instance, so a bad buffer never becomes a state.
    fn check_state(bytes: &[u8]) -> Result<(), String> {
        Instance::new(Logger::none("scratch", LOG_CATEGORIES)).restore(bytes)
    }
    fn do_step(&mut self, t_c: f64, h: f64) -> fmi2Status {
        if !(t_c.is_finite() && h.is_finite() && h > 0.0) {
            return self.err(&format!(
                "fmi2DoStep: communication point {t_c} and step {h} must be finite, the step positive"
            ));
        }
        if (t_c - self.time).abs() > TIME_MATCH_REL_TOL * self.time.abs().max(1.0) {
            return self.err(&format!(
                "fmi2DoStep: communication point {t_c} is not the FMU's time {}",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if t_c + h > stop * (1.0 + TIME_MATCH_REL_TOL) + TIME_MATCH_REL_TOL {
                return self.err(&format!(
                    "fmi2DoStep: step to {} goes past the stop time {stop}",
                    t_c + h
                ));
            }
        }
        let o = self.evaluate();
        self.reals[vr::VELOCITY_ERROR_INTEGRAL] += o.v_error_m_s * h;
        self.reals[vr::ALTITUDE_ERROR_INTEGRAL] += o.h_error_m * h;
        self.time = t_c + h;
        fmi2OK
    }

    // The status queries: only fmi2DoStepStatus, fmi2LastSuccessfulTime (Real) and
    // fmi2Terminated (Boolean) mean anything for a synchronous FMU that never terminates itself.
    fn status(&self, kind: i32) -> Result<fmi2Status, fmi2Status> {
        self.status_of(
            "fmi2GetStatus",
            (kind == fmi2DoStepStatus).then_some(fmi2OK),
        )
    }
    fn real_status(&self, kind: i32) -> Result<f64, fmi2Status> {
        self.status_of(
            "fmi2GetRealStatus",
            (kind == fmi2LastSuccessfulTime).then(|| self.time()),
        )
    }
    fn integer_status(&self, _kind: i32) -> Result<i32, fmi2Status> {
        self.status_of("fmi2GetIntegerStatus", None)
    }
    fn boolean_status(&self, kind: i32) -> Result<bool, fmi2Status> {
        self.status_of(
            "fmi2GetBooleanStatus",
            (kind == fmi2Terminated).then_some(false),
        )
    }
    fn string_status(&self, _kind: i32) -> Result<*const c_char, fmi2Status> {
        self.status_of("fmi2GetStringStatus", None)
    }
}

impl Instance {
    /// A status value, or fmi2Discard (logged) when the kind has none for this type.
    fn status_of<T>(&self, func: &str, value: Option<T>) -> Result<T, fmi2Status> {
        value.ok_or_else(|| {
            self.logger.error(&format!(
                "{func}: this status kind is not defined for this type"
            ));
            fmi2Discard
        })
    }
}
