//! The dynamic state of the simulation, and the one definition of how it is saved: every field
//! is visited in a fixed order by [`DynamicState::fields`], which the FMU layer's byte writer and
//! reader both drive (the model knows no byte format).

use super::coupling::SlowModels;
use super::integrator::FastState;
use crate::model::disturbance::TurbulenceState;

/// Version of the field list below; the FMU state format carries it. Bump it whenever
/// [`DynamicState::fields`] changes.
pub const STATE_FIELDS_VERSION: u64 = 13;

/// Everything that evolves in time; the rest of the simulation is fixed once it is built or
/// derived from this (the eigen-solution is re-solved from `models` on restore).
#[derive(Debug, Clone, PartialEq)]
pub struct DynamicState {
    pub fast: FastState,
    pub models: SlowModels,
    /// Saturation flags already warned about (a held saturation is logged once).
    pub warned: u64,
    /// The inputs of the last step ([`super::records::Inputs::values`]; empty before the first): a step
    /// with other inputs ends the exponential integrator's history (f jumps with them),
    /// whether or not the importer read outputs in between.
    pub step_inputs: Vec<f64>,
    /// The turbulence's grid origin, committed sample and filter state (zeros when it is off).
    pub turbulence: TurbulenceState,
}

/// A sink or source of state fields: a writer records each value, a reader overwrites it.
pub trait StateFields {
    fn f64(&mut self, v: &mut f64) -> Result<(), String>;
    fn u64(&mut self, v: &mut u64) -> Result<(), String>;
    /// A vector of any length (a reader replaces the contents; the caller checks the length).
    fn f64s(&mut self, v: &mut Vec<f64>) -> Result<(), String>;
}

impl DynamicState {
    /// Visits every field, and the frequencies `omegas` of the eigen-solution in force (they
    /// fix the mode order on restore), in the format's one order.
    pub fn fields(
        &mut self,
        omegas: &mut Vec<f64>,
        io: &mut impl StateFields,
    ) -> Result<(), String> {
        let mut version = STATE_FIELDS_VERSION;
        io.u64(&mut version)?;
        if version != STATE_FIELDS_VERSION {
            return Err(format!(
                "simulation state version {version}, this FMU reads {STATE_FIELDS_VERSION}"
            ));
        }
        let (f, m) = (&mut self.fast, &mut self.models);
        io.f64(&mut f.t_s)?;
        io.f64s(&mut f.x)?;
        io.f64(&mut f.adaptive_h_s)?;
        let e = &mut f.etd;
        io.f64s(e.l_mut())?;
        io.f64s(&mut e.x_ref)?;
        let mut stale = e.stale as u64;
        io.u64(&mut stale)?;
        e.stale = stale != 0;
        io.f64s(&mut e.x_prev)?;
        io.f64s(&mut e.f_prev)?;
        io.f64(&mut e.h_prev)?;
        io.f64s(&mut e.x_prev2)?;
        io.f64s(&mut e.f_prev2)?;
        io.f64(&mut e.h_prev2)?;
        io.f64s(&mut e.x_prev3)?;
        io.f64s(&mut e.f_prev3)?;
        io.f64(&mut e.h_prev3)?;
        io.u64(&mut e.level)?;
        io.u64(&mut e.level_steps)?;
        io.f64s(&mut e.omega_ref)?;
        io.f64(&mut m.t0_s)?;
        io.u64(&mut m.thermal_k)?;
        io.u64(&mut m.structure_k)?;
        io.u64(&mut self.warned)?;
        io.f64s(&mut self.step_inputs)?;
        if !(self.step_inputs.is_empty() || self.step_inputs.len() == super::records::Inputs::COUNT)
        {
            return Err(format!(
                "saved state holds {} step inputs, this FMU has {}",
                self.step_inputs.len(),
                super::records::Inputs::COUNT
            ));
        }
        io.f64(&mut m.modes_fuel_kg_m)?;
        io.f64(&mut m.modes_time_s)?;
        io.f64s(&mut m.modes_temps_k)?;
        io.f64s(omegas)?;
        io.f64s(&mut m.heat_h)?;
        io.f64s(&mut m.heat_taw)?;
        io.f64s(&mut m.start_surface_k)?;
        io.f64s(&mut m.start_structure_k)?;
        let tb = &mut self.turbulence;
        io.f64(&mut tb.t0_s)?;
        io.u64(&mut tb.index)?;
        for v in &mut tb.filter {
            io.f64(v)?;
        }
        io.f64s(m.thermal.values_mut())
    }
}

/// The state fields as a plain list of 64-bit words (an f64 as its bits), for in-process
/// save/restore (tests, tools); the FMU writes its own checksummed byte format instead.
/// `Words::default()` records; [`Words::reading`] plays a recording back.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Words {
    pub words: Vec<u64>,
    /// Position of the next word to read; None while recording.
    read: Option<usize>,
}

impl Words {
    /// A source that reads `words` from the start.
    pub fn reading(words: &[u64]) -> Words {
        Words {
            words: words.to_vec(),
            read: Some(0),
        }
    }

    /// Records `w`, or reads the next word in its place.
    fn word(&mut self, w: u64) -> Result<u64, String> {
        match &mut self.read {
            None => {
                self.words.push(w);
                Ok(w)
            }
            Some(i) => {
                let got = self.words.get(*i).copied();
                *i += 1;
                got.ok_or_else(|| "saved state is truncated".to_string())
            }
        }
    }
}

impl StateFields for Words {
    fn f64(&mut self, v: &mut f64) -> Result<(), String> {
        *v = f64::from_bits(self.word(v.to_bits())?);
        Ok(())
    }
    fn u64(&mut self, v: &mut u64) -> Result<(), String> {
        *v = self.word(*v)?;
        Ok(())
    }
    fn f64s(&mut self, v: &mut Vec<f64>) -> Result<(), String> {
        let n = self.word(v.len() as u64)? as usize;
        if self.read.is_some() {
            if n > self.words.len() {
                return Err("saved state is truncated".into());
            }
            v.clear();
            for _ in 0..n {
                v.push(f64::from_bits(self.word(0)?));
            }
        } else {
            for x in v.iter() {
                self.word(x.to_bits())?;
            }
        }
        Ok(())
    }
}
