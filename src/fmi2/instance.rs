//! The vehicle FMU's model behind the shared FMI 2.0 face (`fmi2_export::instance`): the value
//! arrays, the simulation they drive, and its serialized state. The state machine, the
//! experiment's clock, the step checks and the status queries are the face's; everything here
//! is safe Rust.

use super::config_source::ConfigSource;
use super::state_io::{self, InstanceFields};
use super::variables::{self as vars, Causality, Values, VarInfo};
use crate::model::vehicle::options::MAX_SUBSTEPS_PER_STEP;
use crate::model::vehicle::{EventLevel, Inputs, Simulation};
use fmi2_export::logger::Logger;
use fmi2_export::machine::{restorable_mode, Mode};
use fmi2_export::model::{Model, Phase, StepError};
use fmi2_export::policy::Clock;
use fmi2_export::types::fmi2Status::{self, *};
use std::ffi::CString;

/// The saved state's flags: bit 0 terminated, bit 1 dirty, bits 2.. the changed inputs.
const FLAG_CHANGED_INPUTS_SHIFT: u32 = 2;
const _: () = assert!(vars::INPUT_REAL_VRS.len() <= 64 - FLAG_CHANGED_INPUTS_SHIFT as usize);

/// The vehicle FMU's model.
pub struct Vehicle {
    logger: Logger,
    configs: ConfigSource,
    values: Values,
    /// Parameters or inputs changed since the outputs were last computed.
    dirty: bool,
    /// Inputs changed after initialization since the outputs were last computed (bits of
    /// `vars::INPUT_REAL_VRS`): a read of an output that depends on one of them (its
    /// `*_FEEDTHROUGH` mask) recomputes the outputs first.
    changed_inputs: u64,
    sim: Option<Simulation>,
    /// Strings handed out by fmi2GetString stay alive until the next call.
    string_cache: Vec<CString>,
    /// The Real values before a doStep (restored when an output became non-finite): a buffer
    /// kept so that doStep does not allocate.
    reals_before: Vec<f64>,
}

/// The tag of the vehicle's instances: "HV_FMU20".
const INSTANCE_MAGIC: u64 = 0x4856_5f46_4d55_3230;

/// Outcome of a function body: a status, errors already logged.
pub type Status = fmi2Status;

impl Vehicle {
    fn with(logger: Logger, configs: ConfigSource) -> Vehicle {
        Vehicle {
            logger,
            configs,
            values: Values::start(),
            dirty: true,
            changed_inputs: 0,
            sim: None,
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
    /// initial outputs at `start` s. Called on exit from initialization and when outputs are
    /// read during it.
    fn build(&mut self, start: f64) -> Status {
        let scenario = vars::scenario_from(
            &self.values.reals,
            &self.values.integers,
            &self.values.booleans,
            &self.values.strings,
        );
        let config = match self.configs.read_config(&scenario.vehicle_config) {
            Ok(c) => c,
            Err(e) => return self.err(&e),
        };
        let inputs = self.inputs();
        match Simulation::from_document(&config, &scenario, start) {
            Ok(sim) => {
                self.sim = Some(sim);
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
    fn ensure_outputs(&mut self, at: &Phase) -> Status {
        if at.mode == Mode::InitializationMode && self.dirty {
            return self.build(at.clock.start);
        }
        fmi2OK
    }

    fn check_settable(&self, func: &str, info: &VarInfo, mode: Mode) -> Result<(), Status> {
        fmi2_export::values::settable(info, mode)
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
        at: &Phase,
        func: &str,
        (table, feedthrough): (&[VarInfo], &[u64]),
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&Values, usize) -> T,
    ) -> Status {
        if let Err(s) = self.check_vrs(func, vrs, table) {
            return s;
        }
        let s = self.ensure_outputs(at);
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

    /// The simulation takes what was set; an error (a tunable parameter it refuses) leaves it
    /// as it was.
    fn after_set(&mut self, tunable_only: bool, mode: Mode) -> Result<(), String> {
        if matches!(mode, Mode::Instantiated | Mode::InitializationMode) {
            self.dirty = true;
        } else if tunable_only {
            let scenario = vars::scenario_from(
                &self.values.reals,
                &self.values.integers,
                &self.values.booleans,
                &self.values.strings,
            );
            if let Some(sim) = &mut self.sim {
                sim.set_tunable(&scenario).map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    }

    /// Shared body of the fmi2Set* functions: every reference and value is checked before any
    /// is written, so a rejected call changes nothing.
    fn set_values<T: Clone + std::fmt::Debug>(
        &mut self,
        at: &Phase,
        (func, table): (&str, &[VarInfo]),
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
            if let Err(s) = self.check_settable(func, info, at.mode) {
                return s;
            }
            if !valid(v) {
                return self.err(&format!("{func}: {} = {v:?} is not finite", info.name));
            }
        }
        let tunable = vrs
            .iter()
            .any(|&vr| table[vr as usize].causality == Causality::Parameter);
        // a parameter the simulation may refuse: what it replaces, to put back then
        let before: Vec<T> = if tunable {
            let old = slot(&mut self.values);
            vrs.iter().map(|&vr| old[vr as usize].clone()).collect()
        } else {
            Vec::new()
        };
        for (&vr, v) in vrs.iter().zip(vals) {
            slot(&mut self.values)[vr as usize] = v.clone();
        }
        if let Err(e) = self.after_set(tunable, at.mode) {
            for (&vr, v) in vrs.iter().zip(before).rev() {
                slot(&mut self.values)[vr as usize] = v;
            }
            return self.err(&format!("{func}: {e}"));
        }
        fmi2OK
    }

    /// The inputs' bit patterns (to see which ones a set changed).
    fn input_bits(&self) -> [u64; vars::INPUT_REAL_VRS.len()] {
        vars::INPUT_REAL_VRS.map(|vr| self.values.reals[vr].to_bits())
    }

    /// Restores a state of [`Model::save_state`] and returns its phase; nothing changes on an
    /// error.
    fn parse_state(&mut self, bytes: &[u8]) -> Result<Phase, String> {
        let counts = [
            vars::N_REAL,
            vars::N_INTEGER,
            vars::N_BOOLEAN,
            vars::N_STRING,
        ];
        let (f, sim_fields) = state_io::decode(bytes, vars::GUID, counts)?;
        let mode = restorable_mode(f.mode)?;
        let clock = Clock::restored(f.start_time, Some(f.stop_time), f.time, f.flags & 1 != 0)?;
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
                        let config = self.configs.read_config(&scenario.vehicle_config)?;
                        Simulation::from_document(&config, &scenario, f.start_time)
                            .map_err(|e| e.to_string())?
                    }
                };
                sim.set_tunable(&scenario).map_err(|e| e.to_string())?;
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
        self.dirty = f.flags & 2 != 0;
        self.changed_inputs = f.flags >> FLAG_CHANGED_INPUTS_SHIFT;
        self.values = values;
        self.sim = sim;
        Ok(Phase { mode, clock })
    }
}

impl Model for Vehicle {
    const GUID: &'static str = vars::GUID;
    const LOG_CATEGORIES: &'static [&'static str] = &vars::LOG_CATEGORIES;
    const MAGIC: u64 = INSTANCE_MAGIC;
    type Setup = ConfigSource;

    fn prepare(resources: Option<&str>, logger: &Logger) -> Result<ConfigSource, String> {
        ConfigSource::open(resources, logger)
    }

    fn new(logger: Logger, configs: ConfigSource) -> Self {
        Vehicle::with(logger, configs)
    }

    fn logger(&self) -> &Logger {
        &self.logger
    }

    fn logger_mut(&mut self) -> &mut Logger {
        &mut self.logger
    }

    /// The envelope only (format, GUID, checksum): the contents are checked when restored.
    fn check_state(bytes: &[u8]) -> Result<(), String> {
        state_io::open(bytes, vars::GUID).map(|_| ())
    }

    fn enter_initialization(&mut self) {
        self.dirty = true;
    }

    fn exit_initialization(&mut self, clock: &Clock) -> Status {
        if self.dirty || self.sim.is_none() {
            return self.build(clock.start);
        }
        fmi2OK
    }

    fn reset(&mut self) {
        self.values = Values::start();
        self.sim = None;
        self.dirty = true;
        self.changed_inputs = 0;
    }

    fn get_real(&mut self, at: &Phase, func: &str, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get_values(
            at,
            func,
            (&vars::REAL_VARS, &vars::REAL_FEEDTHROUGH),
            vrs,
            out,
            |v, i| v.reals[i],
        )
    }

    fn get_integer(&mut self, at: &Phase, func: &str, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values(
            at,
            func,
            (&vars::INTEGER_VARS, &vars::INTEGER_FEEDTHROUGH),
            vrs,
            out,
            |v, i| v.integers[i],
        )
    }

    /// Booleans as fmi2Boolean (C int, 0 or 1).
    fn get_boolean(&mut self, at: &Phase, func: &str, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values(
            at,
            func,
            (&vars::BOOLEAN_VARS, &vars::BOOLEAN_FEEDTHROUGH),
            vrs,
            out,
            |v, i| i32::from(v.booleans[i]),
        )
    }

    /// Returns pointers valid until the next call on this instance.
    fn get_string(
        &mut self,
        _at: &Phase,
        func: &str,
        vrs: &[u32],
    ) -> Result<Vec<*const libc::c_char>, Status> {
        self.check_vrs(func, vrs, &vars::STRING_VARS)?;
        self.string_cache = vrs
            .iter()
            .map(|&vr| fmi2_export::logger::to_cstring(&self.values.strings[vr as usize]))
            .collect();
        Ok(self.string_cache.iter().map(|c| c.as_ptr()).collect())
    }

    fn set_real(&mut self, at: &Phase, func: &str, vrs: &[u32], vals: &[f64]) -> Status {
        let before = self.input_bits();
        let s = self.set_values(
            at,
            (func, &vars::REAL_VARS[..]),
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

    fn set_integer(&mut self, at: &Phase, func: &str, vrs: &[u32], vals: &[i32]) -> Status {
        self.set_values(
            at,
            (func, &vars::INTEGER_VARS[..]),
            vrs,
            vals,
            |_| true,
            |v| &mut v.integers,
        )
    }

    fn set_boolean(&mut self, at: &Phase, func: &str, vrs: &[u32], vals: &[bool]) -> Status {
        self.set_values(
            at,
            (func, &vars::BOOLEAN_VARS[..]),
            vrs,
            vals,
            |_| true,
            |v| &mut v.booleans,
        )
    }

    fn set_string(&mut self, at: &Phase, func: &str, vrs: &[u32], vals: &[String]) -> Status {
        self.set_values(
            at,
            (func, &vars::STRING_VARS[..]),
            vrs,
            vals,
            |_| true,
            |v| &mut v.strings,
        )
    }

    /// fmi2GetDirectionalDerivative, by central differences along the direction
    /// ([`super::directional`]); fmi2Warning at a saturation limit, where the derivative does
    /// not exist.
    fn directional_derivative(
        &mut self,
        at: &Phase,
        func: &str,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Status {
        let idx = match super::directional::check(unknowns, knowns, dv_known) {
            Ok(i) => i,
            Err(e) => return self.err(&format!("{func}: {e}")),
        };
        let s = self.ensure_outputs(at);
        if s != fmi2OK {
            return s;
        }
        let values = (
            &self.values.reals[..],
            &self.values.integers[..],
            &self.values.booleans[..],
        );
        let direction = super::directional::Direction {
            unknowns,
            knowns,
            dv_known,
            inputs: &idx,
        };
        match super::directional::derivative(self.sim.as_mut(), values, &direction, dv_unknown) {
            Ok(false) => fmi2OK,
            Ok(true) => {
                self.logger.warning(&format!(
                    "{func}: a saturation limit lies within the finite-difference step: the \
                     derivative does not exist there; returned the mean of the one-sided slopes"
                ));
                fmi2Warning
            }
            Err(e) => self.err(&format!("{func}: {e}")),
        }
    }

    /// The simulation over one step (the face checked the times); outputs that became
    /// non-finite stop it at `t_c`, with the outputs of `t_c`.
    fn do_step(&mut self, t_c: f64, h: f64) -> Result<(), StepError> {
        let inputs = self.inputs();
        let Some(sim) = &mut self.sim else {
            return Err(StepError::Refused(
                "the simulation was not initialized".into(),
            ));
        };
        if h > sim.max_communication_step_s() {
            let max = sim.max_communication_step_s();
            return Err(StepError::Refused(format!(
                "communicationStepSize {h} s exceeds the {max} s one call may integrate \
                 ({MAX_SUBSTEPS_PER_STEP:e} sub-steps of integrator_step or slow-model updates); use several calls"
            )));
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
        result.map_err(|f| StepError::Stopped {
            t_last_good: f.t_last_good_s,
            reason: f.error.to_string(),
        })
    }

    /// Serializes everything a later restore needs: mode, times, values, simulation state
    /// (the byte layout is `state_io`'s).
    fn save_state(&self, at: &Phase) -> Result<Vec<u8>, String> {
        let terminated = at.clock.terminated;
        let fields = InstanceFields {
            mode: at.mode as u64,
            start_time: at.clock.start,
            stop_time: at.clock.stop.unwrap_or(f64::INFINITY),
            time: at.clock.time,
            flags: terminated as u64
                | (self.dirty as u64) << 1
                | self.changed_inputs << FLAG_CHANGED_INPUTS_SHIFT,
            // the last doStep's status: fmi2Discard once the simulation stopped
            last_status: if terminated { fmi2Discard } else { fmi2OK } as u64,
            reals: self.values.reals.clone(),
            integers: self.values.integers.clone(),
            booleans: self.values.booleans.clone(),
            strings: self.values.strings.clone(),
        };
        state_io::encode(&fields, self.sim.as_ref(), vars::GUID)
    }

    /// Restores a state saved by [`Model::save_state`]; on any error the instance is unchanged.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<Phase, String> {
        self.parse_state(bytes)
    }
}
