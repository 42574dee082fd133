//! The simulation's state saved and restored (FMU state get/set and serialization): the
//! dynamic state through one field list, the modes re-solved in the saved order, and the
//! first stages the saved run had at hand evaluated again.

use super::super::records::Inputs;
use super::super::state::StateFields;
use super::{Rhs, Simulation};
use crate::numerics::same_bits;

impl Simulation {
    /// Writes the dynamic state through `io` (FMU state save and serialization).
    pub fn save(&self, io: &mut impl StateFields) -> Result<(), String> {
        let mut omegas = self.slow.modes().omegas_rad_s().to_vec();
        self.state.clone().fields(&mut omegas, io)
    }

    /// Restores what [`Simulation::save`] wrote, into a simulation built for the same
    /// configuration and scenario; on an error nothing changes. The modes are re-solved from
    /// the saved fuel and temperatures (deterministic, so bit for bit) in the saved order.
    pub fn restore(&mut self, io: &mut impl StateFields, inputs: &Inputs) -> Result<(), String> {
        let mut st = self.state.clone();
        let mut omegas = Vec::new();
        st.fields(&mut omegas, io)?;
        let plant = &self.vehicle.plant;
        let nst = plant.thermal.station_count();
        let m = &st.models;
        // Update counters are whole numbers below 2^53 (one more must not overflow).
        let counters_ok = [m.thermal_k, m.structure_k].iter().all(|k| *k < 1u64 << 53);
        let o = &self.options;
        let schedule_ok = counters_ok
            && st.fast.t_s.is_finite()
            && m.dt_thermal_s.to_bits() == o.thermal_interval_s.to_bits()
            && m.schedule_matches(st.fast.t_s, o.structure_interval_s);
        if st.fast.x.len() != self.vehicle.layout.len()
            || !schedule_ok
            || m.modes_temps_k.len() != nst
            || m.heat_h.len() != nst
            || m.heat_taw.len() != nst
            || m.start_surface_k.len() != nst
            || m.start_structure_k.len() != nst
            || [&m.start_surface_k, &m.start_structure_k]
                .iter()
                .any(|v| v.iter().any(|t| !(t.is_finite() && *t > 0.0)))
            || omegas.len() != self.slow.modes().count()
        {
            return Err("saved simulation state does not match this model".into());
        }
        let thermal = plant
            .thermal
            .state_from_slice(m.thermal.as_slice())
            .map_err(|e| e.to_string())?;
        st.models.thermal = thermal;
        let modes = st
            .models
            .resolve_modes(plant, self.slow.modes(), &omegas)
            .map_err(|e| e.to_string())?;
        let mut air = self.air.clone();
        air.set_state(st.turbulence)?;
        self.slow.set_modes(modes);
        self.slow.set_wall(st.models.wall(plant));
        self.state = st;
        self.air = air;
        self.air.prepare(self.state.fast.t_s);
        // f under the history's inputs, as the saved run had it at hand after its last step:
        // the outputs' evaluation below when the inputs are still those, else its own.
        self.ws.held.forget();
        let held = <&[f64; Inputs::COUNT]>::try_from(self.state.step_inputs.as_slice())
            .ok()
            .map(Inputs::from_values);
        let inputs_held = same_bits(&self.state.step_inputs, &inputs.values());
        if let Some(held) = held.filter(|_| !inputs_held) {
            let x = &self.state.fast.x;
            self.ws.held.dx.resize(x.len(), 0.0);
            let r = rhs!(self, &held).eval(
                self.state.fast.t_s,
                x,
                &mut self.ws.held.dx,
                &mut self.ws.scratch,
            );
            if r.is_ok() {
                let key = self.key_at(held);
                self.ws.held.keep(key, &self.state.fast.x);
            }
        }
        // The outputs at the restored state with the saved inputs. An evaluation that fails
        // there (inputs set beyond the envelope just before the save) does not make the state
        // invalid: the importer's values come from the saved state, and the next step reports
        // the failure as the original run would have.
        if self.update_outputs(inputs).is_ok() && inputs_held {
            self.ws.held.copy_from(&self.ws.first);
        }
        Ok(())
    }
}
