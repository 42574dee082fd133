//! What the simulation reports at a communication point: the outputs at the current state
//! (after a step, or at new inputs without a step), the saturation warnings, once per episode.

use super::super::actuation;
use super::super::control::{SATURATION_MESSAGES, SAT_CHOKE, SAT_DIFFUSER};
use super::super::outputs::OutputSources;
use super::super::records::{Inputs, Outputs};
use super::{EventLevel, Rhs, Simulation};
use crate::model::error::ModelResult;

impl Simulation {
    /// Recomputes the outputs at the current state with the given inputs (after a step, and
    /// when an input changed at a communication point). Warns once per saturation episode and
    /// keeps this evaluation as the first stage of the next step with the same inputs.
    pub fn update_outputs(&mut self, inputs: &Inputs) -> ModelResult<()> {
        let r = self.evaluate_outputs(inputs, None);
        if let Ok(flags) = r {
            warn_once(
                &mut self.state.warned,
                &mut self.events,
                flags,
                self.state.fast.t_s,
            );
        }
        self.ws.first.dx.clone_from(&self.ws.dx);
        if r.is_ok() {
            let key = self.key_at(*inputs);
            self.ws.first.keep(key, &self.state.fast.x);
        } else {
            self.ws.first.forget();
        }
        r.map(|_| ())
    }

    /// The outputs at the current state with `inputs` and the `SAT_*` flags of that
    /// evaluation, leaving the simulation as it was (state, outputs, warnings, the cached first
    /// stage): what a directional derivative perturbs.
    pub fn outputs_with(&mut self, inputs: &Inputs) -> ModelResult<(Outputs, u64)> {
        let mut o = self.outputs.clone();
        let flags = self.evaluate_outputs(inputs, Some(&mut o))?;
        Ok((o, flags))
    }

    /// One evaluation of the right-hand side at the current state, written as outputs into
    /// `into` or, without it, into the simulation's own (all but `trim_residual`); returns the
    /// saturation flags.
    fn evaluate_outputs(
        &mut self,
        inputs: &Inputs,
        into: Option<&mut Outputs>,
    ) -> ModelResult<u64> {
        self.air.prepare(self.state.fast.t_s);
        let x = &self.state.fast.x;
        let (detail, applied) = rhs!(self, inputs).eval(
            self.state.fast.t_s,
            x,
            &mut self.ws.dx,
            &mut self.ws.scratch,
        )?;
        let e = &detail.engine;
        let flags = applied.saturated
            | if e.choked { SAT_CHOKE } else { 0 }
            | if e.diffuser_saturated {
                SAT_DIFFUSER
            } else {
                0
            };
        let o = match into {
            Some(o) => o,
            None => &mut self.outputs,
        };
        OutputSources {
            vehicle: &self.vehicle,
            slow: &self.slow,
            models: &self.state.models,
            t_s: self.state.fast.t_s,
            x: &self.state.fast.x,
            dx: &self.ws.dx,
            detail: &detail,
            controls: &applied.controls,
            scratch: &self.ws.scratch,
            reference: &self.law.reference,
            accelerometer_station_m: self.options.accelerometer_station_m,
        }
        .write(o)?;
        if let Some(r) = self.vehicle.layout.actuator() {
            let x = &self.state.fast.x[r];
            o.elevator_rate = x[actuation::ELEVATOR_RATE];
            o.canard_rate = x[actuation::CANARD_RATE];
        }
        o.actuator_limit_active = applied.actuator_limited;
        let air = self.air.at(self.state.fast.t_s)?;
        [
            o.turbulence_vertical_velocity,
            o.turbulence_longitudinal_velocity,
        ] = air.turbulence;
        o.discrete_gust_velocity = air.gust;
        Ok(flags)
    }
}

/// Logs each saturation once per episode: the flags not warned about before get their message;
/// `warned` becomes the present flags (a released limit can warn again).
pub(super) fn warn_once(
    warned: &mut u64,
    events: &mut Vec<(EventLevel, String)>,
    flags: u64,
    t_s: f64,
) {
    let new = flags & !*warned;
    for (bit, msg) in SATURATION_MESSAGES {
        if new & bit != 0 {
            events.push((EventLevel::Warning, format!("t = {t_s} s: {msg}")));
        }
    }
    *warned = flags;
}
