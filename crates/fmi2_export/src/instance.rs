//! The FMI 2.0 Co-Simulation face over a [`Model`]: the state machine's transitions, the
//! experiment's clock and step checks ([`crate::policy`]), the status queries, the FMU state's
//! phase and the reset rule, written once for every FMU (FMI 2.0.4, sections 4.2.1-4.2.4).
//! [`crate::entry`] calls these bodies after its pointer and call-sequence checks.

use crate::boundary::{Component, Tagged};
use crate::logger::Logger;
use crate::machine::Mode;
use crate::model::{Model, Phase, StepError};
use crate::policy::Clock;
use crate::types::fmi2Status::{self, *};
use crate::types::{fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2PendingStatus, fmi2Terminated};
use libc::c_char;

/// The standard whose C functions an instance answers (the names in its messages).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Api {
    Fmi2,
    Fmi3,
}

impl Api {
    /// The C name of the function `f` (`DoStep` -> `fmi2DoStep`), for messages.
    fn name(self, f: &str) -> String {
        match self {
            Api::Fmi2 => format!("fmi2{f}"),
            Api::Fmi3 => format!("fmi3{f}"),
        }
    }

    /// The name of the step function (no allocation: a step allocates nothing).
    fn do_step(self) -> &'static str {
        match self {
            Api::Fmi2 => "fmi2DoStep",
            Api::Fmi3 => "fmi3DoStep",
        }
    }

    /// The name of the function that gives a serialized FMU state's size.
    pub fn serialized_state_size(self) -> &'static str {
        match self {
            Api::Fmi2 => "fmi2SerializedFMUstateSize",
            Api::Fmi3 => "fmi3SerializedFMUStateSize",
        }
    }
}

/// One FMU instance: the tag, where it stands, and its model.
/// `repr(C)` with the tag first: the pointer check reads only the first 8 bytes behind a
/// pointer, whatever else the struct holds.
#[repr(C)]
pub struct Instance<M> {
    magic: u64,
    phase: Phase,
    api: Api,
    pub model: M,
}

impl<M: Model> Tagged for Instance<M> {
    const MAGIC: u64 = M::MAGIC;
    fn magic(&self) -> u64 {
        self.magic
    }
}

impl<M: Model> Component for Instance<M> {
    fn mode(&self) -> Mode {
        self.phase.mode
    }
    fn set_mode(&mut self, mode: Mode) {
        self.phase.mode = mode;
    }
    fn logger(&self) -> &Logger {
        self.model.logger()
    }
    fn clear_magic(&mut self) {
        self.magic = 0;
    }
}

/// The named status kinds of FMI 2.0 (fmi2StatusKind).
const STATUS_KINDS: [(i32, &str); 4] = [
    (fmi2DoStepStatus, "fmi2DoStepStatus"),
    (fmi2PendingStatus, "fmi2PendingStatus"),
    (fmi2LastSuccessfulTime, "fmi2LastSuccessfulTime"),
    (fmi2Terminated, "fmi2Terminated"),
];

impl<M: Model> Instance<M> {
    /// A new FMI 2.0 instance in the mode `Instantiated`.
    pub fn new(model: M) -> Self {
        Self::for_api(model, Api::Fmi2)
    }

    /// A new instance of the standard `api` in the mode `Instantiated`.
    pub fn for_api(model: M, api: Api) -> Self {
        Instance {
            magic: M::MAGIC,
            phase: Phase {
                mode: Mode::Instantiated,
                clock: Clock::default(),
            },
            api,
            model,
        }
    }

    /// Where the instance stands.
    pub fn phase(&self) -> &Phase {
        &self.phase
    }

    /// The standard whose functions this instance answers.
    pub fn api(&self) -> Api {
        self.api
    }

    fn err(&self, msg: &str) -> fmi2Status {
        self.model.logger().error(msg);
        fmi2Error
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        match self.model.logger_mut().set_debug_logging(on, categories) {
            Ok(()) => fmi2OK,
            Err(e) => self.err(&format!("{}: {e}", self.api.name("SetDebugLogging"))),
        }
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> fmi2Status {
        match self.phase.clock.setup(tolerance, start, stop) {
            Ok(()) => fmi2OK,
            Err(e) => {
                let f = match self.api {
                    Api::Fmi2 => "fmi2SetupExperiment",
                    Api::Fmi3 => "fmi3EnterInitializationMode",
                };
                self.err(&format!("{f}: {e}"))
            }
        }
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.phase.mode = Mode::InitializationMode;
        self.model.enter_initialization();
        fmi2OK
    }

    /// The model readied; the instance stays in initialization mode when it cannot be.
    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        let clock = self.phase.clock;
        let s = self.model.exit_initialization(&clock);
        if s <= fmi2Warning {
            self.phase.mode = Mode::StepComplete;
        }
        s
    }

    pub fn terminate(&mut self) -> fmi2Status {
        self.phase.mode = Mode::Terminated;
        fmi2OK
    }

    /// Back to the instantiated instance: start values, no experiment (FMI 2.0.4 section 4.2.4).
    pub fn reset(&mut self) -> fmi2Status {
        self.model.reset();
        self.phase = Phase {
            mode: Mode::Instantiated,
            clock: Clock::default(),
        };
        fmi2OK
    }

    // The getters, setters and the directional derivative of the model, told `func`, the C
    // function the importer called (the name their messages start with).
    pub fn get_real(&mut self, func: &str, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        self.model.get_real(&self.phase, func, vrs, out)
    }
    pub fn get_integer(&mut self, func: &str, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.model.get_integer(&self.phase, func, vrs, out)
    }
    pub fn get_boolean(&mut self, func: &str, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.model.get_boolean(&self.phase, func, vrs, out)
    }
    pub fn get_string(
        &mut self,
        func: &str,
        vrs: &[u32],
    ) -> Result<Vec<*const c_char>, fmi2Status> {
        self.model.get_string(&self.phase, func, vrs)
    }
    pub fn set_real(&mut self, func: &str, vrs: &[u32], values: &[f64]) -> fmi2Status {
        self.model.set_real(&self.phase, func, vrs, values)
    }
    pub fn set_integer(&mut self, func: &str, vrs: &[u32], values: &[i32]) -> fmi2Status {
        self.model.set_integer(&self.phase, func, vrs, values)
    }
    pub fn set_boolean(&mut self, func: &str, vrs: &[u32], values: &[bool]) -> fmi2Status {
        self.model.set_boolean(&self.phase, func, vrs, values)
    }
    pub fn set_string(&mut self, func: &str, vrs: &[u32], values: &[String]) -> fmi2Status {
        self.model.set_string(&self.phase, func, vrs, values)
    }
    pub fn directional_derivative(
        &mut self,
        func: &str,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> fmi2Status {
        self.model
            .directional_derivative(&self.phase, func, unknowns, knowns, dv_known, dv_unknown)
    }

    /// fmi2DoStep: the clock's checks, the model's step, then the time advanced to the step's
    /// end, or, when the model stopped, to its last good time with fmi2Terminated set and the
    /// state machine in stepFailed (fmi2Discard).
    pub fn do_step(&mut self, t_c: f64, h: f64) -> fmi2Status {
        let f = self.api.do_step();
        if let Err(e) = self.phase.clock.check_step(t_c, h) {
            return self.err(&format!("{f}: {e}"));
        }
        match self.model.do_step(t_c, h) {
            Ok(()) => {
                self.phase.clock.time = t_c + h;
                fmi2OK
            }
            Err(StepError::Refused(e)) => self.err(&format!("{f}: {e}")),
            Err(StepError::Stopped {
                t_last_good,
                reason,
            }) => {
                self.phase.clock.time = t_last_good;
                self.phase.clock.terminated = true;
                self.phase.mode = Mode::StepFailed;
                let flag = match self.api {
                    Api::Fmi2 => "fmi2Terminated",
                    Api::Fmi3 => "terminateSimulation",
                };
                self.model.logger().log(
                    fmi2Discard,
                    "logStatusError",
                    &format!(
                        "{f} stopped at t = {t_last_good} s: {reason}; the simulation \
                         cannot continue ({flag} is true)"
                    ),
                );
                fmi2Discard
            }
        }
    }

    pub fn save_state(&self) -> Result<Vec<u8>, String> {
        self.model.save_state(&self.phase)
    }

    /// The model's state and the phase it was saved in; nothing changes on a refusal.
    pub fn restore_state(&mut self, bytes: &[u8]) -> fmi2Status {
        match self.model.restore_state(bytes) {
            Ok(phase) => {
                self.phase = phase;
                fmi2OK
            }
            Err(e) => self.err(&format!("FMU state rejected: {e}")),
        }
    }

    /// Checks that `kind` is the status kind `want` that `func` has a value for (FMI 2.0.4
    /// section 4.2.3). A number that is no fmi2StatusKind, or a kind whose value is of another
    /// type (another fmi2Get*Status function's), is an invalid argument: fmi2Error. A kind this
    /// synchronous FMU cannot give (fmi2PendingStatus: no step is ever pending) is "a status
    /// which cannot be retrieved by the slave": fmi2Discard, as the standard says.
    fn status_kind(&self, func: &str, kind: i32, want: Option<i32>) -> Result<(), fmi2Status> {
        let Some((_, name)) = STATUS_KINDS.iter().find(|(k, _)| *k == kind) else {
            return Err(self.err(&format!(
                "{func}: {kind} is not a status kind (fmi2StatusKind)"
            )));
        };
        if want != Some(kind) {
            return Err(self.err(&format!(
                "{func}: status kind {name} has no value of this function's type"
            )));
        }
        if kind == fmi2PendingStatus {
            self.model.logger().log(
                fmi2Discard,
                "logStatusError",
                &format!(
                    "{func}: no value for {name}: this FMU steps synchronously, no step is pending"
                ),
            );
            return Err(fmi2Discard);
        }
        Ok(())
    }

    /// fmi2GetStatus(fmi2DoStepStatus): the status of the last doStep (fmi2Discard once the
    /// model stopped).
    pub fn status(&self, kind: i32) -> Result<fmi2Status, fmi2Status> {
        self.status_kind("fmi2GetStatus", kind, Some(fmi2DoStepStatus))?;
        Ok(if self.phase.clock.terminated {
            fmi2Discard
        } else {
            fmi2OK
        })
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last good step, s.
    pub fn real_status(&self, kind: i32) -> Result<f64, fmi2Status> {
        self.status_kind("fmi2GetRealStatus", kind, Some(fmi2LastSuccessfulTime))?;
        Ok(self.phase.clock.time)
    }

    /// fmi2GetIntegerStatus: no kind has an Integer value (fmi2Error for each).
    pub fn integer_status(&self, kind: i32) -> Result<i32, fmi2Status> {
        self.status_kind("fmi2GetIntegerStatus", kind, None)?;
        Ok(0)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): whether the model stopped itself.
    pub fn boolean_status(&self, kind: i32) -> Result<bool, fmi2Status> {
        self.status_kind("fmi2GetBooleanStatus", kind, Some(fmi2Terminated))?;
        Ok(self.phase.clock.terminated)
    }

    /// fmi2GetStringStatus(fmi2PendingStatus): nothing is ever pending.
    pub fn string_status(&self, kind: i32) -> Result<*const c_char, fmi2Status> {
        self.status_kind("fmi2GetStringStatus", kind, Some(fmi2PendingStatus))?;
        Ok(std::ptr::null())
    }
}
