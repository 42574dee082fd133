//! One FMU instance: the FMI 2.0 Co-Simulation state machine, the value arrays, and the
//! simulation it wraps. Everything here is safe Rust; `fmi2_export::entry` turns C arguments
//! into slices.
//!
//! Longer than 500 lines on purpose: the bodies of the FMI functions (life cycle, get/set,
//! stepping, status, FMU state) sit beside the state they guard. The modes and the call table of
//! the standard's state machine (`Mode`, `allowed`) are `fmi2_export::machine`'s, shared with the
//! autopilot FMU.

use super::state_io::{self, InstanceFields};
use super::variables::{self as vars, Causality, VarInfo};
use crate::model::vehicle::options::MAX_SUBSTEPS_PER_STEP;
use crate::model::vehicle::{EventLevel, Inputs, Simulation};
use fmi2_export::logger::Logger;
use fmi2_export::model::Model;
use fmi2_export::types::fmi2Status::{self, *};
use fmi2_export::{resources, uri};
use std::ffi::CString;
use std::path::PathBuf;

pub use fmi2_export::machine::Mode;

/// The saved state's flags: bit 0 terminated, bit 1 dirty, bits 2.. the changed inputs.
const FLAG_CHANGED_INPUTS_SHIFT: u32 = 2;
const _: () = assert!(vars::INPUT_REAL_VRS.len() <= 64 - FLAG_CHANGED_INPUTS_SHIFT as usize);

/// Relative tolerance on the match between the master's communication point and the FMU's time.
const TIME_MATCH_REL_TOL: f64 = 1e-9;

/// The value arrays and the bookkeeping that an FMU state snapshot captures.
#[derive(Debug, Clone)]
struct Values {
    reals: Vec<f64>,
    integers: Vec<i32>,
    booleans: Vec<bool>,
    strings: Vec<String>,
}

impl Values {
    fn start() -> Values {
        Values {
            reals: vars::REAL_START.to_vec(),
            integers: vars::INTEGER_START.to_vec(),
            booleans: vars::BOOLEAN_START.to_vec(),
            strings: vars::STRING_START.iter().map(|s| s.to_string()).collect(),
        }
    }
}

/// An FMU instance.
/// `repr(C)` with the tag first: the pointer check reads only the first 8 bytes behind a
/// pointer, whatever else the struct holds.
#[repr(C)]
pub struct Instance {
    /// Guards against a foreign or freed pointer being passed as fmi2Component.
    pub magic: u64,
    pub logger: Logger,
    pub mode: Mode,
    resource_dir: Option<PathBuf>,
    default_config: String,
    /// The same, parsed.
    default_doc: serde_json::Value,
    values: Values,
    /// Parameters or inputs changed since the outputs were last computed.
    dirty: bool,
    /// Inputs changed after initialization since the outputs were last computed (bits of
    /// `vars::INPUT_REAL_VRS`): a read of an output that depends on one of them (its
    /// `*_FEEDTHROUGH` mask) recomputes the outputs first.
    changed_inputs: u64,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    sim: Option<Simulation>,
    terminated_flag: bool,
    last_status: fmi2Status,
    /// Strings handed out by fmi2GetString stay alive until the next call.
    string_cache: Vec<CString>,
    /// The Real values before a doStep (restored when an output became non-finite): a buffer
    /// kept so that doStep does not allocate.
    reals_before: Vec<f64>,
}

pub const INSTANCE_MAGIC: u64 = 0x4856_5f46_4d55_3230; // "HV_FMU20"

/// Outcome of a function body: a status, errors already logged.
pub type Status = fmi2Status;

impl Instance {
    pub fn new(
        logger: Logger,
        resource_dir: Option<PathBuf>,
        default_config: String,
        default_doc: serde_json::Value,
    ) -> Instance {
        Instance {
            magic: INSTANCE_MAGIC,
            logger,
            mode: Mode::Instantiated,
            resource_dir,
            default_config,
            default_doc,
            values: Values::start(),
            dirty: true,
            changed_inputs: 0,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            sim: None,
            terminated_flag: false,
            last_status: fmi2OK,
            string_cache: Vec::new(),
            reals_before: Vec::new(),
        }
    }

    fn err(&self, msg: &str) -> Status {
        self.logger.error(msg);
        fmi2Error
    }

    fn flush_events(&mut self) {
        if let Some(sim) = &mut self.sim {
            for (level, msg) in sim.drain_events() {
                match level {
                    EventLevel::Info => self.logger.event(&msg),
                    EventLevel::Warning => self.logger.warning(&msg),
                }
            }
        }
    }

    /// Builds (or rebuilds, after parameter changes) the simulation: configuration, trim,
    /// initial outputs. Called on exit from initialization and when outputs are read during it.
    fn build(&mut self) -> Status {
        let scenario = vars::scenario_from(
            &self.values.reals,
            &self.values.integers,
            &self.values.booleans,
            &self.values.strings,
        );
        let config = match self.read_config(&scenario.vehicle_config) {
            Ok(c) => c,
            Err(e) => return self.err(&e),
        };
        let inputs = self.inputs();
        match Simulation::from_document(&config, &scenario, self.start_time) {
            Ok(sim) => {
                self.sim = Some(sim);
                self.time = self.start_time;
                if let Some(sim) = &mut self.sim {
                    if let Err(e) = sim.update_outputs(&inputs) {
                        self.logger.error(&format!("initial outputs: {e}"));
                        self.flush_events();
                        return fmi2Error;
                    }
                }
                self.flush_events();
                self.copy_outputs();
                self.dirty = false;
                self.changed_inputs = 0;
                fmi2OK
            }
            Err(e) => self.err(&format!("initialization failed: {e}")),
        }
    }

    /// The named configuration, parsed, with its `"base"` layers resolved
    /// (model::config::resolve); the default one from the document parsed at instantiation.
    fn read_config(&self, name: &str) -> Result<serde_json::Value, String> {
        let load = |n: &str| {
            self.read_file(n)
                .map_err(crate::model::error::ModelError::Config)
        };
        let resolved = if name == vars::STRING_START[vars::string::VEHICLE_CONFIG] {
            crate::model::config::resolve_document(self.default_doc.clone(), &load)
        } else {
            crate::model::config::resolve(&self.read_file(name)?, &load)
        };
        resolved.map_err(|e| e.to_string())
    }

    fn read_file(&self, name: &str) -> Result<String, String> {
        if name == vars::STRING_START[vars::string::VEHICLE_CONFIG] {
            return Ok(self.default_config.clone());
        }
        let dir = self.resource_dir.as_ref().ok_or_else(|| {
            format!("vehicle_config {name:?}: this instance has no resources folder")
        })?;
        fmi2_export::resources::read_text(dir, name)
            .map_err(|e| format!("vehicle_config {name:?}: {e}"))
    }

    /// The name of the first Real that is not finite (a model fault must not reach the host).
    fn non_finite_real(reals: &[f64]) -> Option<&'static str> {
        let i = reals.iter().position(|v| !v.is_finite())?;
        Some(vars::REAL_VARS[i].name)
    }

    fn inputs(&self) -> Inputs {
        vars::inputs_from(&self.values.reals)
    }

    fn copy_outputs(&mut self) {
        if let Some(sim) = &self.sim {
            vars::write_outputs(
                sim.outputs(),
                &mut self.values.reals,
                &mut self.values.integers,
                &mut self.values.booleans,
            );
        }
    }

    // ---- get / set ----

    fn check_vrs(&self, func: &str, vrs: &[u32], table: &[VarInfo]) -> Result<(), Status> {
        for &vr in vrs {
            if vr as usize >= table.len() {
                return Err(self.err(&format!("{func}: unknown value reference {vr}")));
            }
        }
        Ok(())
    }

    /// Outputs are refreshed lazily in initialization mode (trim on first read).
    fn ensure_outputs(&mut self) -> Status {
        if self.mode == Mode::InitializationMode && self.dirty {
            return self.build();
        }
        fmi2OK
    }

    fn check_settable(&self, func: &str, info: &VarInfo) -> Result<(), Status> {
        fmi2_export::values::settable(info, self.mode)
            .map_err(|why| self.err(&format!("{func}: cannot set {:?} ({why})", info.name)))
    }

    /// Direct feedthrough: when one of `vrs` depends on an input set since the outputs were
    /// computed (`feedthrough`, a mask per value reference), the outputs are recomputed at the
    /// current state with the present inputs. The state is not touched: the next doStep starts
    /// from the same state with the same inputs (and reuses this evaluation as its first stage).
    fn refresh_feedthrough(&mut self, func: &str, vrs: &[u32], feedthrough: &[u64]) -> Status {
        let changed = self.changed_inputs;
        if changed == 0
            || !vrs
                .iter()
                .any(|&vr| feedthrough[vr as usize] & changed != 0)
        {
            return fmi2OK;
        }
        let inputs = self.inputs();
        let Some(sim) = &mut self.sim else {
            return fmi2OK;
        };
        let r = sim.update_outputs(&inputs);
        self.flush_events();
        if let Err(e) = r {
            return self.err(&format!("{func}: outputs with the new inputs: {e}"));
        }
        self.copy_outputs();
        self.changed_inputs = 0;
        fmi2OK
    }

    /// Shared body of the fmi2Get* functions: outputs refreshed first (initialization mode;
    /// feedthrough outputs after an input changed), nothing written unless every reference is
    /// known.
    fn get_values<T>(
        &mut self,
        func: &str,
        (table, feedthrough): (&[VarInfo], &[u64]),
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&Values, usize) -> T,
    ) -> Status {
        if let Err(s) = self.check_vrs(func, vrs, table) {
            return s;
        }
        let s = self.ensure_outputs();
        if s != fmi2OK {
            return s;
        }
        let s = self.refresh_feedthrough(func, vrs, feedthrough);
        if s != fmi2OK {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = read(&self.values, vr as usize);
        }
        fmi2OK
    }

    fn after_set(&mut self, tunable_only: bool) {
        if matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) {
            self.dirty = true;
        } else if tunable_only {
            let scenario = vars::scenario_from(
                &self.values.reals,
                &self.values.integers,
                &self.values.booleans,
                &self.values.strings,
            );
            if let Some(sim) = &mut self.sim {
                sim.set_tunable(&scenario);
            }
        }
    }

    /// Shared body of the fmi2Set* functions: every reference and value is checked before any
    /// is written, so a rejected call changes nothing.
    fn set_values<T: Clone + std::fmt::Debug>(
        &mut self,
        func: &str,
        table: &[VarInfo],
        vrs: &[u32],
        vals: &[T],
        valid: impl Fn(&T) -> bool,
        slot: fn(&mut Values) -> &mut Vec<T>,
    ) -> Status {
        if let Err(s) = self.check_vrs(func, vrs, table) {
            return s;
        }
        for (&vr, v) in vrs.iter().zip(vals) {
            let info = &table[vr as usize];
            if let Err(s) = self.check_settable(func, info) {
                return s;
            }
            if !valid(v) {
                return self.err(&format!("{func}: {} = {v:?} is not finite", info.name));
            }
        }
        let mut tunable = false;
        for (&vr, v) in vrs.iter().zip(vals) {
            tunable |= table[vr as usize].causality == Causality::Parameter;
            slot(&mut self.values)[vr as usize] = v.clone();
        }
        self.after_set(tunable);
        fmi2OK
    }

    /// The inputs' bit patterns (to see which ones a set changed).
    fn input_bits(&self) -> [u64; vars::INPUT_REAL_VRS.len()] {
        vars::INPUT_REAL_VRS.map(|vr| self.values.reals[vr].to_bits())
    }

    // ---- partial derivatives ----

    // ---- stepping ----

    // ---- FMU state ----

    fn parse_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let counts = [
            vars::N_REAL,
            vars::N_INTEGER,
            vars::N_BOOLEAN,
            vars::N_STRING,
        ];
        let (f, sim_fields) = state_io::decode(bytes, vars::GUID, counts)?;
        let mode = [
            Mode::Instantiated,
            Mode::InitializationMode,
            Mode::StepComplete,
            Mode::StepFailed,
            Mode::Terminated,
            Mode::Error,
        ]
        .into_iter()
        .find(|m| *m as u64 == f.mode)
        .ok_or_else(|| format!("bad mode {}", f.mode))?;
        let last = match f.last_status {
            0 => fmi2OK,
            1 => fmi2Warning,
            2 => fmi2Discard,
            _ => fmi2Error,
        };
        if let Some(name) = Self::non_finite_real(&f.reals) {
            return Err(format!("{name} is not finite"));
        }
        let values = Values {
            reals: f.reals,
            integers: f.integers,
            booleans: f.booleans,
            strings: f.strings,
        };
        // Rebuild the simulation for the saved parameters (same configuration), then load the state.
        // A state saved with parameters changed since the last build (dirty) holds a simulation
        // that the next build replaces anyway, and parameters that may not build at all: keep none.
        let sim = match sim_fields {
            Some(_) if f.flags & 2 != 0 => None,
            None => None,
            Some(reader) => {
                let scenario = vars::scenario_from(
                    &values.reals,
                    &values.integers,
                    &values.booleans,
                    &values.strings,
                );
                let mut sim = match &self.sim {
                    Some(existing) if existing.built_for(&scenario) => existing.clone(),
                    _ => {
                        let config = self.read_config(&scenario.vehicle_config)?;
                        Simulation::from_document(&config, &scenario, f.start_time)
                            .map_err(|e| e.to_string())?
                    }
                };
                sim.set_tunable(&scenario);
                state_io::restore_simulation(reader, &mut sim, &vars::inputs_from(&values.reals))?;
                let mut reals = values.reals.clone();
                let (mut ints, mut bools) = (values.integers.clone(), values.booleans.clone());
                vars::write_outputs(sim.outputs(), &mut reals, &mut ints, &mut bools);
                if let Some(name) = Self::non_finite_real(&reals) {
                    return Err(format!("restored output {name} is not finite"));
                }
                sim.drain_events();
                Some(sim)
            }
        };
        self.mode = mode;
        self.start_time = f.start_time;
        self.stop_time = f.stop_time.is_finite().then_some(f.stop_time);
        self.time = f.time;
        self.terminated_flag = f.flags & 1 != 0;
        self.dirty = f.flags & 2 != 0;
        self.changed_inputs = f.flags >> FLAG_CHANGED_INPUTS_SHIFT;
        self.last_status = last;
        self.values = values;
        self.sim = sim;
        Ok(())
    }
}

impl Model for Instance {
    const GUID: &'static str = vars::GUID;
    const LOG_CATEGORIES: &'static [&'static str] = &vars::LOG_CATEGORIES;
    /// The resources directory (None: none given) and the vehicle configuration's text and
    /// parsed document.
    type Setup = (Option<PathBuf>, String, serde_json::Value);

    /// Reads the vehicle configuration: `resources/<vehicle_config>` (checked by parsing it),
    /// or the one built into the library when no resource location is given.
    fn prepare(resources: Option<&str>, logger: &Logger) -> Result<Self::Setup, String> {
        let config_name = vars::STRING_START[vars::string::VEHICLE_CONFIG];
        match resources {
            None => {
                logger.event(
                    "no resource location given: using the vehicle configuration built into the library",
                );
                let text = crate::model::config::DEFAULT_VEHICLE_JSON;
                let doc = crate::model::config::parse(text).map_err(|e| e.to_string())?;
                Ok((None, text.to_string(), doc))
            }
            Some(loc) => {
                let dir = uri::resource_dir(loc)?;
                let text = resources::read_text(&dir, config_name)?;
                let doc = crate::model::config::parse(&text)
                    .map_err(|e| format!("{}: {e}", dir.join(config_name).display()))?;
                Ok((Some(dir), text, doc))
            }
        }
    }

    fn new(logger: Logger, (dir, config, doc): Self::Setup) -> Self {
        Instance::new(logger, dir, config, doc)
    }

    /// The envelope only (format, GUID, checksum): the contents are checked when restored.
    fn check_state(bytes: &[u8]) -> Result<(), String> {
        state_io::open(bytes, vars::GUID).map(|_| ())
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => fmi2OK,
            Err(e) => self.err(&e),
        }
    }

    fn setup_experiment(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        if !start.is_finite() {
            return self.err(&format!(
                "fmi2SetupExperiment: startTime {start} is not finite"
            ));
        }
        if let Some(t) = tol {
            if !(t.is_finite() && t > 0.0) {
                return self.err(&format!(
                    "fmi2SetupExperiment: tolerance {t} must be positive"
                ));
            }
        }
        if let Some(s) = stop {
            if s.is_nan() || s < start {
                return self.err(&format!(
                    "fmi2SetupExperiment: stopTime {s} before startTime {start}"
                ));
            }
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop.filter(|s| s.is_finite());
        fmi2OK
    }

    fn enter_initialization_mode(&mut self) -> Status {
        self.mode = Mode::InitializationMode;
        self.dirty = true;
        fmi2OK
    }

    fn exit_initialization_mode(&mut self) -> Status {
        if self.dirty || self.sim.is_none() {
            let s = self.build();
            if s != fmi2OK {
                return s;
            }
        }
        self.mode = Mode::StepComplete;
        fmi2OK
    }

    fn terminate(&mut self) -> Status {
        self.mode = Mode::Terminated;
        fmi2OK
    }

    fn reset(&mut self) -> Status {
        self.values = Values::start();
        self.sim = None;
        self.dirty = true;
        self.changed_inputs = 0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.terminated_flag = false;
        self.last_status = fmi2OK;
        self.mode = Mode::Instantiated;
        fmi2OK
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get_values(
            "fmi2GetReal",
            (&vars::REAL_VARS, &vars::REAL_FEEDTHROUGH),
            vrs,
            out,
            |v, i| v.reals[i],
        )
    }

    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values(
            "fmi2GetInteger",
            (&vars::INTEGER_VARS, &vars::INTEGER_FEEDTHROUGH),
            vrs,
            out,
            |v, i| v.integers[i],
        )
    }

    /// Booleans as fmi2Boolean (C int, 0 or 1).
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values(
            "fmi2GetBoolean",
            (&vars::BOOLEAN_VARS, &vars::BOOLEAN_FEEDTHROUGH),
            vrs,
            out,
            |v, i| i32::from(v.booleans[i]),
        )
    }

    /// Returns pointers valid until the next call on this instance.
    fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const libc::c_char>, Status> {
        self.check_vrs("fmi2GetString", vrs, &vars::STRING_VARS)?;
        self.string_cache = vrs
            .iter()
            .map(|&vr| fmi2_export::logger::to_cstring(&self.values.strings[vr as usize]))
            .collect();
        Ok(self.string_cache.iter().map(|c| c.as_ptr()).collect())
    }

    fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Status {
        let before = self.input_bits();
        let s = self.set_values(
            "fmi2SetReal",
            &vars::REAL_VARS,
            vrs,
            vals,
            |v| v.is_finite(),
            |v| &mut v.reals,
        );
        for (k, (now, then)) in self.input_bits().iter().zip(before).enumerate() {
            if *now != then {
                self.changed_inputs |= 1 << k;
            }
        }
        s
    }

    fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Status {
        self.set_values(
            "fmi2SetInteger",
            &vars::INTEGER_VARS,
            vrs,
            vals,
            |_| true,
            |v| &mut v.integers,
        )
    }

    fn set_boolean(&mut self, vrs: &[u32], vals: &[bool]) -> Status {
        self.set_values(
            "fmi2SetBoolean",
            &vars::BOOLEAN_VARS,
            vrs,
            vals,
            |_| true,
            |v| &mut v.booleans,
        )
    }

    fn set_string(&mut self, vrs: &[u32], vals: &[String]) -> Status {
        self.set_values(
            "fmi2SetString",
            &vars::STRING_VARS,
            vrs,
            vals,
            |_| true,
            |v| &mut v.strings,
        )
    }

    /// fmi2GetDirectionalDerivative (see [`super::directional`]): `dv_unknown = (dh/du)
    /// dv_known` at the current state and inputs, by central differences along the direction.
    /// Pairs the ModelStructure declares independent give exactly 0. At a saturation limit the
    /// derivative does not exist; the FMU then returns the mean of the two one-sided slopes with
    /// fmi2Warning.
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        const FUNC: &str = "fmi2GetDirectionalDerivative";
        let idx = match super::directional::check(unknowns, knowns, dv_known) {
            Ok(i) => i,
            Err(e) => return self.err(&format!("{FUNC}: {e}")),
        };
        let s = self.ensure_outputs();
        if s != fmi2OK {
            return s;
        }
        let direction: u64 = idx
            .iter()
            .zip(dv_known)
            .filter(|(_, dv)| **dv != 0.0)
            .fold(0, |m, (&k, _)| m | 1 << k);
        dv_unknown.fill(0.0);
        if direction == 0 {
            return fmi2OK;
        }
        let h = super::directional::step(&idx, dv_known);
        let base = self.inputs();
        let at = |sign: f64| {
            let mut reals = self.values.reals.clone();
            for (&vr, dv) in knowns.iter().zip(dv_known) {
                reals[vr as usize] += sign * h * dv;
            }
            vars::inputs_from(&reals)
        };
        let (plus, minus) = (at(1.0), at(-1.0));
        let Some(sim) = &mut self.sim else {
            return self.err(&format!("{FUNC}: the simulation was not initialized"));
        };
        let r = sim.outputs_with(&base).and_then(|(_, f0)| {
            let (p, fp) = sim.outputs_with(&plus)?;
            let (m, fm) = sim.outputs_with(&minus)?;
            Ok((p, m, f0 != fp || f0 != fm))
        });
        let (p, m, kink) = match r {
            Ok(x) => x,
            Err(e) => return self.err(&format!("{FUNC}: {e}")),
        };
        let (mut rp, mut rm) = (self.values.reals.clone(), self.values.reals.clone());
        let (mut ip, mut bp) = (self.values.integers.clone(), self.values.booleans.clone());
        vars::write_outputs(&p, &mut rp, &mut ip, &mut bp);
        vars::write_outputs(&m, &mut rm, &mut ip, &mut bp);
        for (d, &vr) in dv_unknown.iter_mut().zip(unknowns) {
            let vr = vr as usize;
            if vars::REAL_FEEDTHROUGH[vr] & direction != 0 {
                *d = (rp[vr] - rm[vr]) / (2.0 * h);
            }
        }
        if kink {
            self.logger.warning(&format!(
                "{FUNC}: a saturation limit lies within the finite-difference step: the \
                 derivative does not exist there; returned the mean of the one-sided slopes"
            ));
            return fmi2Warning;
        }
        fmi2OK
    }

    fn do_step(&mut self, t_c: f64, h: f64) -> Status {
        if !t_c.is_finite() || !h.is_finite() {
            return self.err(&format!(
                "fmi2DoStep: communication point {t_c} or step {h} is not finite"
            ));
        }
        if h <= 0.0 {
            return self.err(&format!(
                "fmi2DoStep: communicationStepSize must be > 0, got {h}"
            ));
        }
        let tol = TIME_MATCH_REL_TOL * self.time.abs().max(1.0);
        if (t_c - self.time).abs() > tol {
            return self.err(&format!(
                "fmi2DoStep: currentCommunicationPoint {t_c} does not match the FMU time {}",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if t_c + h > stop + tol {
                return self.err(&format!(
                    "fmi2DoStep: step to {} passes stopTime {stop}",
                    t_c + h
                ));
            }
        }
        let inputs = self.inputs();
        let Some(sim) = &mut self.sim else {
            return self.err("fmi2DoStep: the simulation was not initialized");
        };
        if h > sim.max_communication_step_s() {
            let max = sim.max_communication_step_s();
            return self.err(&format!(
                "fmi2DoStep: communicationStepSize {h} s exceeds the {max} s one call may \
                 integrate ({MAX_SUBSTEPS_PER_STEP:e} sub-steps of integrator_step or slow-model updates); use several calls"
            ));
        }
        let mut result = sim.do_step(t_c, h, &inputs);
        self.changed_inputs = 0;
        self.reals_before.clone_from(&self.values.reals);
        self.flush_events();
        self.copy_outputs();
        if let (Ok(()), Some(name)) = (&result, Self::non_finite_real(&self.values.reals)) {
            // The outputs stay those of t_c, the last time they were all finite.
            self.values.reals.clone_from(&self.reals_before);
            result = Err(crate::model::vehicle::StepFailure {
                t_last_good_s: t_c,
                error: crate::model::error::ModelError::Envelope(format!(
                    "output {name} became non-finite"
                )),
            });
        }
        match result {
            Ok(()) => {
                self.time = t_c + h;
                self.last_status = fmi2OK;
                fmi2OK
            }
            Err(f) => {
                self.time = f.t_last_good_s;
                self.terminated_flag = true;
                self.mode = Mode::StepFailed;
                self.last_status = fmi2Discard;
                self.logger.log(
                    fmi2Discard,
                    "logStatusError",
                    &format!(
                        "fmi2DoStep stopped at t = {} s: {}; the simulation cannot continue \
                         (fmi2Terminated is true)",
                        f.t_last_good_s, f.error
                    ),
                );
                fmi2Discard
            }
        }
    }

    fn status(&self, kind: i32) -> Result<Status, Status> {
        match kind {
            0 => Ok(self.last_status),
            _ => Err(self.err(&format!(
                "fmi2GetStatus: status kind {kind} has no fmi2Status value"
            ))),
        }
    }

    fn real_status(&self, kind: i32) -> Result<f64, Status> {
        match kind {
            2 => Ok(self.time),
            _ => Err(self.err(&format!(
                "fmi2GetRealStatus: status kind {kind} has no Real value"
            ))),
        }
    }

    fn integer_status(&self, kind: i32) -> Result<i32, Status> {
        Err(self.err(&format!(
            "fmi2GetIntegerStatus: status kind {kind} has no Integer value"
        )))
    }

    fn boolean_status(&self, kind: i32) -> Result<bool, Status> {
        match kind {
            3 => Ok(self.terminated_flag),
            _ => Err(self.err(&format!(
                "fmi2GetBooleanStatus: status kind {kind} has no Boolean value"
            ))),
        }
    }

    fn string_status(&self, kind: i32) -> Result<*const libc::c_char, Status> {
        match kind {
            1 => Ok(c"no asynchronous step is pending (this FMU steps synchronously)".as_ptr()),
            _ => Err(self.err(&format!(
                "fmi2GetStringStatus: status kind {kind} has no String value"
            ))),
        }
    }

    /// Serializes everything a later restore needs: mode, times, values, simulation state
    /// (the byte layout is `state_io`'s).
    fn save_state(&self) -> Result<Vec<u8>, String> {
        let fields = InstanceFields {
            mode: self.mode as u64,
            start_time: self.start_time,
            stop_time: self.stop_time.unwrap_or(f64::INFINITY),
            time: self.time,
            flags: self.terminated_flag as u64
                | (self.dirty as u64) << 1
                | self.changed_inputs << FLAG_CHANGED_INPUTS_SHIFT,
            last_status: self.last_status as u64,
            reals: self.values.reals.clone(),
            integers: self.values.integers.clone(),
            booleans: self.values.booleans.clone(),
            strings: self.values.strings.clone(),
        };
        state_io::encode(&fields, self.sim.as_ref(), vars::GUID)
    }

    /// Restores a state saved by [`Model::save_state`]; on any error the instance is unchanged.
    fn restore_state(&mut self, bytes: &[u8]) -> Status {
        match self.parse_state(bytes) {
            Ok(()) => fmi2OK,
            Err(e) => self.err(&format!("FMU state rejected: {e}")),
        }
    }
}
