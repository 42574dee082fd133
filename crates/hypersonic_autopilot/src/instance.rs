//! The autopilot FMU's model behind the shared FMI 2.0 face (`fmi2_export::instance`): the value
//! array, the control law of `autopilot_law` and its two integrators.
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
use fmi2_export::machine::restorable_mode;
use fmi2_export::model::{Model, Phase, StepError};
use fmi2_export::policy::Clock;
use fmi2_export::types::fmi2Status::{self, *};
use fmi2_export::values::{settable, unknown_vr};
use libc::c_char;

/// The tag of the autopilot's instances: "HAP_FMU2".
const INSTANCE_MAGIC: u64 = 0x4841_505f_464d_5532;

/// The envelope of this FMU's serialized states.
pub const ENVELOPE: Envelope = Envelope {
    magic: b"HAPFMUS\0",
    version: 1,
    model: "HypersonicAutopilot",
};

/// The autopilot FMU's model.
pub struct Autopilot {
    logger: Logger,
    reals: Vec<f64>,
}

impl Autopilot {
    pub fn with(logger: Logger) -> Autopilot {
        Autopilot {
            logger,
            reals: vars::REAL_START.to_vec(),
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
            k_q: r[vr::SAS_K_Q],
            k_alpha: r[vr::SAS_K_ALPHA],
            k_gamma: r[vr::SAS_K_GAMMA],
            k_h: r[vr::SAS_K_H],
            k_h_integral: r[vr::SAS_K_H_INTEGRAL],
            k_v: r[vr::SAS_K_V],
            k_v_integral: r[vr::SAS_K_V_INTEGRAL],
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

    /// The serialized state: mode, time, stop time (NaN for none), every Real (the start time
    /// is not kept: nothing reads it after initialization).
    pub fn save(&self, at: &Phase) -> Vec<u8> {
        let mut w = Writer::default();
        w.u64(at.mode as u64);
        w.f64(at.clock.time);
        w.f64(at.clock.stop.unwrap_or(f64::NAN));
        w.f64s(&self.reals);
        w.finish(&ENVELOPE, vars::GUID)
    }

    /// Restores a state of [`save`](Self::save) and returns its phase; nothing changes when
    /// it is rejected.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<Phase, String> {
        let mut r = Reader {
            buf: envelope::open(bytes, &ENVELOPE, vars::GUID)?,
        };
        let mode = restorable_mode(r.u64()?)?;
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
        if let Some(v) = reals.iter().position(|x| !x.is_finite()) {
            return Err(format!("{} is not finite", REAL_VARS[v].name));
        }
        let clock = Clock::restored(time, (!stop.is_nan()).then_some(stop), time, false)?;
        self.reals = reals;
        Ok(Phase { mode, clock })
    }
}

impl Model for Autopilot {
    const GUID: &'static str = GUID;
    const LOG_CATEGORIES: &'static [&'static str] = &LOG_CATEGORIES;
    const MAGIC: u64 = INSTANCE_MAGIC;
    /// The autopilot reads no resources.
    type Setup = ();

    fn prepare(_resources: Option<&str>, _logger: &Logger) -> Result<(), String> {
        Ok(())
    }
    fn new(logger: Logger, (): ()) -> Self {
        Autopilot::with(logger)
    }
    fn logger(&self) -> &Logger {
        &self.logger
    }
    fn logger_mut(&mut self) -> &mut Logger {
        &mut self.logger
    }
    /// Nothing to build: the law is algebraic and its integrators exact over a step.
    fn exit_initialization(&mut self, _clock: &Clock) -> fmi2Status {
        fmi2OK
    }
    fn reset(&mut self) {
        self.reals = vars::REAL_START.to_vec();
    }
    fn get_real(&mut self, _at: &Phase, func: &str, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        if let Some(bad) = unknown_vr(vrs, REAL_VARS.len()) {
            return self.err(&format!("{func}: unknown value reference {bad}"));
        }
        let o = self.evaluate();
        self.reals[vr::DELTA_ELEVATOR] = o.elevator_rad;
        self.reals[vr::DELTA_EQUIVALENCE_RATIO] = o.equivalence_ratio;
        for (y, &v) in out.iter_mut().zip(vrs) {
            *y = self.reals[v as usize];
        }
        fmi2OK
    }
    fn get_integer(&mut self, _: &Phase, func: &str, vrs: &[u32], _: &mut [i32]) -> fmi2Status {
        self.no_such_type(func, vrs)
    }
    fn get_boolean(&mut self, _: &Phase, func: &str, vrs: &[u32], _: &mut [i32]) -> fmi2Status {
        self.no_such_type(func, vrs)
    }
    fn get_string(
        &mut self,
        _at: &Phase,
        func: &str,
        vrs: &[u32],
    ) -> Result<Vec<*const c_char>, fmi2Status> {
        match self.no_such_type(func, vrs) {
            fmi2OK => Ok(Vec::new()),
            s => Err(s),
        }
    }
    /// Every reference and value is checked before any is written.
    fn set_real(&mut self, at: &Phase, func: &str, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        if let Some(bad) = unknown_vr(vrs, REAL_VARS.len()) {
            return self.err(&format!("{func}: unknown value reference {bad}"));
        }
        for (&v, x) in vrs.iter().zip(vals) {
            let info = &REAL_VARS[v as usize];
            if let Err(why) = settable(info, at.mode) {
                return self.err(&format!("{func}: cannot set {:?} ({why})", info.name));
            }
            if !x.is_finite() {
                return self.err(&format!("{func}: {} = {x} is not finite", info.name));
            }
        }
        for (&v, &x) in vrs.iter().zip(vals) {
            self.reals[v as usize] = x;
        }
        fmi2OK
    }
    fn set_integer(&mut self, _: &Phase, func: &str, vrs: &[u32], _: &[i32]) -> fmi2Status {
        self.no_such_type(func, vrs)
    }
    fn set_boolean(&mut self, _: &Phase, func: &str, vrs: &[u32], _: &[bool]) -> fmi2Status {
        self.no_such_type(func, vrs)
    }
    fn set_string(&mut self, _: &Phase, func: &str, vrs: &[u32], _: &[String]) -> fmi2Status {
        self.no_such_type(func, vrs)
    }
    fn save_state(&self, at: &Phase) -> Result<Vec<u8>, String> {
        Ok(self.save(at))
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<Phase, String> {
        self.restore(bytes)
    }
    /// Checked by restoring into a scratch model, so a bad buffer never becomes a state.
    fn check_state(bytes: &[u8]) -> Result<(), String> {
        Autopilot::with(Logger::none("scratch", &LOG_CATEGORIES))
            .restore(bytes)
            .map(|_| ())
    }
    /// Over a step the inputs are held: the integrators advance exactly by `error * h`.
    fn do_step(&mut self, _t_c: f64, h: f64) -> Result<(), StepError> {
        let o = self.evaluate();
        self.reals[vr::VELOCITY_ERROR_INTEGRAL] += o.v_error_m_s * h;
        self.reals[vr::ALTITUDE_ERROR_INTEGRAL] += o.h_error_m * h;
        Ok(())
    }
}
