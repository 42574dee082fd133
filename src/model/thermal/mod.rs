//! Transient conduction through the three-layer thermal protection system of Doman 2007 (PM2000
//! honeycomb outer skin, SiO2 fibrous insulation, Ti-6Al-4V structure), one-dimensional through
//! the wall, at configured stations on the upper and lower surfaces.
//!
//! * Outer face: the caller's convective flux `q_conv(T_w)` ([`SurfaceHeating`]) minus radiation
//!   `eps sigma (T_w^4 - T_sink^4)`. Inner face: insulated.
//! * Scheme ([`Scheme`]): finite volumes on enthalpy ([`conduction`]), energy conserved to
//!   round-off by both. `Implicit` (default): backward Euler in sub-steps of at most
//!   `max_step_s` ([`IMPLICIT_MAX_STEP_S`] by default), one tridiagonal solve each, cost linear in the nodes, no stability
//!   limit. `Explicit`: forward Euler sub-stepped at each station's stable step (cost growing
//!   with the square of the nodes per layer). Both land exactly on `dt`.
//! * Radiation at the surface (the nonlinear term) is linearised per implicit step about the
//!   start-of-step temperature, `eps sigma T^4 + 4 eps sigma T^3 dT`, as is the convective flux
//!   (with its conductance): one Newton step of the implicit surface balance. Iterating would
//!   remove an error of `6 eps sigma T^2 dT^2` per step, second order in the step like backward
//!   Euler's own error is first order, so it would cost solves without changing the accuracy;
//!   the linearisation keeps every coefficient positive, so the step stays unconditionally
//!   stable. The fluxes actually applied are the linearised ones, and the accumulators record
//!   them, so the energy balance closes to round-off.
//! * Units: SI; temperatures in K, fluxes in W/m^2, energies per unit wall area in J/m^2.
//!
//! Over 500 lines: the TPS model with both conduction schemes' drivers and the per-station
//! accessors the coupling and outputs read.

pub mod conduction;
pub mod config;
pub mod layers;
pub mod material;
pub mod steady;
mod stepping;

use crate::model::constants::STEFAN_BOLTZMANN;
use crate::model::error::{ModelError, ModelResult};
pub use config::{Surface, ThermalConfig, ThermalParams};
pub use layers::Layup;

/// The aerodynamic heating at the outer face of every station, supplied by the caller.
pub trait SurfaceHeating {
    /// Convective heat flux into the wall (W/m^2) at station `station` when the wall is at
    /// `t_wall_k` (K).
    fn convective_flux_w_m2(&self, station: usize, t_wall_k: f64) -> f64;

    /// `-d q_conv / d T_wall` (W/(m^2 K)), the convective part of the surface node's stability
    /// limit (the heat-transfer coefficient for `q = h (T_aw - T_w)`). The default is a one-sided
    /// difference over 1e-3 of the wall temperature; implementations that know `h` should return it.
    fn convective_conductance_w_m2_k(&self, station: usize, t_wall_k: f64) -> f64 {
        let dt = (1e-3 * t_wall_k.abs()).max(1e-3);
        let q0 = self.convective_flux_w_m2(station, t_wall_k);
        let q1 = self.convective_flux_w_m2(station, t_wall_k + dt);
        -(q1 - q0) / dt
    }
}

/// The same convective flux (W/m^2) at every station and wall temperature (tests, analysis).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantFlux(pub f64);

impl SurfaceHeating for ConstantFlux {
    fn convective_flux_w_m2(&self, _station: usize, _t_wall_k: f64) -> f64 {
        self.0
    }
    fn convective_conductance_w_m2_k(&self, _station: usize, _t_wall_k: f64) -> f64 {
        0.0
    }
}

/// Convective heating in heat-transfer-coefficient form, `q = h_i (T_aw,i - T_w)`, with one
/// coefficient (W/(m^2 K)) and one adiabatic-wall (recovery) temperature (K) per station, e.g.
/// from the Eckert reference-temperature method evaluated at the last wall temperature. A
/// station without an entry gets a NaN flux, which `step` reports as an error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecoveryHeating<'a> {
    /// Heat-transfer coefficient per station (W/(m^2 K)).
    pub h_w_m2_k: &'a [f64],
    /// Adiabatic-wall temperature per station (K).
    pub t_aw_k: &'a [f64],
}

impl SurfaceHeating for RecoveryHeating<'_> {
    fn convective_flux_w_m2(&self, station: usize, t_wall_k: f64) -> f64 {
        match (self.h_w_m2_k.get(station), self.t_aw_k.get(station)) {
            (Some(h), Some(t_aw)) => h * (t_aw - t_wall_k),
            _ => f64::NAN,
        }
    }
    fn convective_conductance_w_m2_k(&self, station: usize, _t_wall_k: f64) -> f64 {
        self.h_w_m2_k.get(station).copied().unwrap_or(f64::NAN)
    }
}

/// Values kept per station besides the node temperatures (part of the serialized state).
const ACCUMULATORS: usize = 2;

/// How [`Thermal::step`] advances the conduction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scheme {
    /// Forward Euler at the stability limit (refused when that limit is below
    /// `min_stable_step_s`).
    Explicit,
    /// Linearly implicit backward Euler in sub-steps of at most `max_step_s` (s).
    Implicit { max_step_s: f64 },
}

impl Default for Scheme {
    /// Implicit with [`IMPLICIT_MAX_STEP_S`].
    fn default() -> Self {
        Scheme::Implicit {
            max_step_s: IMPLICIT_MAX_STEP_S,
        }
    }
}

/// Longest implicit sub-step (s). Chosen for accuracy, independent of the grid: backward Euler's
/// first-order time error at 0.2 s is about that of the explicit scheme on the shipped grid,
/// whose stable step on the hot wall is 0.25-0.74 s (test
/// `analytic_implicit_as_accurate_as_explicit`: at 0.5 s it was 2.7 times larger). Five solves
/// per second of a 32-node wall cost far less than the vehicle's derivative evaluations.
pub const IMPLICIT_MAX_STEP_S: f64 = 0.2;

/// Node temperatures of every station plus two energy accumulators per station, one flat
/// buffer allocated once. Layout, per station `i` in order: the wall node temperatures (K),
/// outermost first, then the convective energy absorbed (J/m^2) and the energy radiated (J/m^2)
/// since the state was created.
#[derive(Debug, Clone)]
pub struct ThermalState {
    data: Vec<f64>,
    /// Work space of the implicit scheme (not state: not serialized, not compared).
    scratch: Vec<f64>,
    /// The structure's mean temperature per station (K), derived from `data` (not serialized,
    /// not compared): what the outputs read at every step, computed when the data changes
    /// ([`Thermal::step`], [`Thermal::load_state`]). Valid only with `means_valid` (cleared
    /// wherever the data may change otherwise).
    structure_means_k: Vec<f64>,
    means_valid: bool,
}

impl PartialEq for ThermalState {
    fn eq(&self, other: &Self) -> bool {
        self.data == other.data
    }
}

impl ThermalState {
    /// The state as plain numbers (for FMU state serialization).
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }
    /// The numbers to overwrite (FMU state restore; check with [`Thermal::load_state`]).
    pub fn values_mut(&mut self) -> &mut Vec<f64> {
        self.means_valid = false;
        &mut self.data
    }
}

/// What one [`Thermal::step`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepReport {
    /// Sub-steps taken by the station that needed the most.
    pub max_substeps: usize,
}

/// The thermal model: layup, stations and boundary-condition parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Thermal {
    params: ThermalParams,
    /// Worst-case stability limit over the valid temperature range (s), before the safety factor.
    worst_case_dt_s: f64,
    scheme: Scheme,
}

impl Thermal {
    /// Reads the `"thermal"` section of a parsed vehicle configuration and validates it; the
    /// scheme is [`Scheme::Implicit`] (see [`Thermal::with_scheme`]).
    pub fn from_config(doc: &serde_json::Value) -> ModelResult<Thermal> {
        let cfg: ThermalConfig = crate::model::config::section(doc, "thermal")?;
        Self::from_params(cfg.to_params()?)
    }

    /// Builds the model from parameters validated by [`ThermalConfig::to_params`] (private so
    /// that unvalidated parameters cannot get in).
    fn from_params(params: ThermalParams) -> ModelResult<Thermal> {
        let h_rad_max = radiative_conductance(params.emissivity, params.max_wall_temperature_k);
        let (dt, _) = conduction::worst_case_stable_dt_s(&params.layup, h_rad_max);
        Ok(Thermal {
            params,
            worst_case_dt_s: dt,
            scheme: Scheme::default(),
        })
    }

    /// The same model stepped by `scheme`. Choosing [`Scheme::Explicit`] refuses a wall whose
    /// worst-case explicit stability limit (smallest `c_p`, largest `k`, radiation at
    /// `max_wall_temperature_k`) times the safety factor is below `min_stable_step_s`.
    /// An implicit `max_step_s` must be finite and positive.
    pub fn with_scheme(mut self, scheme: Scheme) -> ModelResult<Thermal> {
        if let Scheme::Implicit { max_step_s } = scheme {
            if !(max_step_s.is_finite() && max_step_s > 0.0) {
                return Err(ModelError::Config(format!(
                    "thermal: the implicit scheme's max_step_s must be finite and > 0, got {max_step_s}"
                )));
            }
        }
        if scheme == Scheme::Explicit {
            let p = &self.params;
            let h_rad_max = radiative_conductance(p.emissivity, p.max_wall_temperature_k);
            let (dt, cell) = conduction::worst_case_stable_dt_s(&p.layup, h_rad_max);
            if dt * p.stability_safety_factor < p.min_stable_step_s {
                let c = p.layup.cells().get(cell);
                let layer = c
                    .and_then(|c| p.layup.layers().get(c.layer))
                    .map_or("?", |l| l.name.as_str());
                return Err(ModelError::Config(format!(
                    "thermal: the explicit scheme cannot be stable within min_stable_step_s = {} s: \
                     the worst-case limit is {dt:.3e} s (x safety {}) at node {cell} (layer \
                     \"{layer}\", {:.3e} m thick); use fewer nodes in that layer, a smaller \
                     min_stable_step_s or the implicit scheme",
                    p.min_stable_step_s,
                    p.stability_safety_factor,
                    c.map_or(f64::NAN, |c| c.thickness_m),
                )));
            }
        }
        self.scheme = scheme;
        Ok(self)
    }

    /// The scheme [`Thermal::step`] uses.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// The validated parameters.
    pub fn params(&self) -> &ThermalParams {
        &self.params
    }

    /// The wall build-up shared by every station.
    pub fn layup(&self) -> &Layup {
        &self.params.layup
    }

    /// Nodes through the wall at each station.
    pub fn nodes_per_station(&self) -> usize {
        self.params.layup.node_count()
    }

    fn block_len(&self) -> usize {
        self.nodes_per_station() + ACCUMULATORS
    }

    /// Length of the serialized state.
    pub fn state_len(&self) -> usize {
        self.station_count() * self.block_len()
    }

    /// Worst-case explicit stability limit over the valid temperature range (s), without the
    /// safety factor and without convection (checked at load time).
    pub fn worst_case_stable_dt_s(&self) -> f64 {
        self.worst_case_dt_s
    }

    /// A wall at the uniform temperature `t_initial_k` everywhere, accumulators zero. A
    /// non-finite or non-positive `t_initial_k` is reported by the first `step`.
    pub fn initial_state(&self, t_initial_k: f64) -> ThermalState {
        let n = self.nodes_per_station();
        let mut data = vec![0.0; self.state_len()];
        for block in data.chunks_exact_mut(self.block_len()) {
            block[..n].fill(t_initial_k);
        }
        let mut state = ThermalState {
            data,
            scratch: self.new_scratch(),
            structure_means_k: Vec::new(),
            means_valid: false,
        };
        self.refresh_means(&mut state);
        state
    }

    /// Recomputes the structure's mean temperatures of `state` from its data (no allocation
    /// once sized).
    fn refresh_means(&self, state: &mut ThermalState) {
        state.means_valid = false;
        let mut means = std::mem::take(&mut state.structure_means_k);
        means.clear();
        let mut computed = true;
        for i in 0..self.station_count() {
            match self.structure_mean_of(state, i) {
                Ok(t) => means.push(t),
                Err(_) => computed = false,
            }
        }
        state.structure_means_k = means;
        state.means_valid = computed;
    }

    fn new_scratch(&self) -> Vec<f64> {
        vec![0.0; conduction::IMPLICIT_SCRATCH_PER_NODE * self.nodes_per_station()]
    }

    /// Rebuilds a state from [`ThermalState::as_slice`] output, checking its length and that
    /// every temperature is finite and positive.
    pub fn state_from_slice(&self, data: &[f64]) -> ModelResult<ThermalState> {
        let mut state = ThermalState {
            data: vec![0.0; self.state_len()],
            scratch: self.new_scratch(),
            structure_means_k: Vec::new(),
            means_valid: false,
        };
        self.load_state(&mut state, data)?;
        Ok(state)
    }

    /// Overwrites `state` with `data` (same checks as [`Thermal::state_from_slice`]; no allocation
    /// when `state` already has the right length).
    pub fn load_state(&self, state: &mut ThermalState, data: &[f64]) -> ModelResult<()> {
        if data.len() != self.state_len() {
            return Err(ModelError::InvalidInput(format!(
                "thermal state has {} values, {} expected",
                data.len(),
                self.state_len()
            )));
        }
        let n = self.nodes_per_station();
        for block in data.chunks_exact(self.block_len()) {
            if block[..n].iter().any(|t| !(t.is_finite() && *t > 0.0)) {
                return Err(ModelError::InvalidInput(
                    "thermal state: temperatures must be finite and > 0 K".into(),
                ));
            }
            if block[n..].iter().any(|e| !e.is_finite()) {
                return Err(ModelError::InvalidInput(
                    "thermal state: energies must be finite".into(),
                ));
            }
        }
        state.data.clear();
        state.data.extend_from_slice(data);
        state.scratch.resize(self.new_scratch().len(), 0.0);
        self.refresh_means(state);
        Ok(())
    }

    /// Zeroes the energy accumulators of every station of `state` (they count from then on).
    pub fn clear_accumulators(&self, state: &mut ThermalState) {
        let n = self.nodes_per_station();
        for block in state.data.chunks_exact_mut(self.block_len()) {
            block[n..].fill(0.0);
        }
    }

    /// Number of stations.
    pub fn station_count(&self) -> usize {
        self.params.stations.len()
    }

    /// Station `i`: (on the upper surface?, distance aft of the nose in m). `None` if out of range.
    pub fn station(&self, i: usize) -> Option<(bool, f64)> {
        self.params.stations.get(i).copied()
    }

    fn block<'a>(&self, state: &'a ThermalState, i: usize) -> ModelResult<&'a [f64]> {
        let b = self.block_len();
        state
            .data
            .get(i * b..(i + 1) * b)
            .ok_or_else(|| ModelError::InvalidInput(format!("thermal: no station {i}")))
    }

    /// Node temperatures (K) through the wall at station `i`, outermost first.
    pub fn wall_temperatures_k<'a>(
        &self,
        state: &'a ThermalState,
        i: usize,
    ) -> ModelResult<&'a [f64]> {
        Ok(&self.block(state, i)?[..self.nodes_per_station()])
    }

    /// Outer-face temperature (K) of station `i` (the wall temperature for the boundary layer).
    pub fn surface_temperature_k(&self, state: &ThermalState, i: usize) -> ModelResult<f64> {
        Ok(self.block(state, i)?[0])
    }

    /// Mass-weighted mean temperature (K) of the structure (innermost) layer at station `i`
    /// (kept with the state since its data last changed).
    pub fn structure_mean_temperature_k(&self, state: &ThermalState, i: usize) -> ModelResult<f64> {
        match state.structure_means_k.get(i) {
            Some(&t) if state.means_valid => Ok(t),
            _ => self.structure_mean_of(state, i),
        }
    }

    /// [`Thermal::layer_mean_temperature_k`] of the structure layer (the same sums), with its
    /// cells and mass found once in the layup.
    fn structure_mean_of(&self, state: &ThermalState, i: usize) -> ModelResult<f64> {
        let temps = self.wall_temperatures_k(state, i)?;
        let layup = self.layup();
        let cells = layup.structure();
        let mt = (layup.cells()[cells.clone()].iter())
            .zip(&temps[cells])
            .fold(0.0, |mt, (c, t)| mt + c.mass_kg_m2 * t);
        Ok(mt / layup.structure_mass_kg_m2())
    }

    /// Mass-weighted mean temperature (K) of layer `layer` (0 = outermost) at station `i`.
    pub fn layer_mean_temperature_k(
        &self,
        state: &ThermalState,
        i: usize,
        layer: usize,
    ) -> ModelResult<f64> {
        let temps = self.wall_temperatures_k(state, i)?;
        let cells = self.layup().layer_cells(layer);
        let (mut m, mut mt) = (0.0, 0.0);
        for (c, t) in self.layup().cells()[cells.clone()]
            .iter()
            .zip(&temps[cells])
        {
            m += c.mass_kg_m2;
            mt += c.mass_kg_m2 * t;
        }
        if m > 0.0 {
            Ok(mt / m)
        } else {
            Err(ModelError::InvalidInput(format!(
                "thermal: no layer {layer}"
            )))
        }
    }

    /// Radiative loss eps sigma (T^4 - T_sink^4) (W/m^2) of a face at `t_k`.
    pub fn radiated_flux_w_m2(&self, t_k: f64) -> f64 {
        let ts = self.params.sink_temperature_k;
        self.params.emissivity * STEFAN_BOLTZMANN * (t_k.powi(4) - ts.powi(4))
    }

    /// Net heat flux into the wall (W/m^2) at station `i`: convective minus radiated.
    pub fn net_surface_flux_w_m2(
        &self,
        state: &ThermalState,
        i: usize,
        heating: &dyn SurfaceHeating,
    ) -> ModelResult<f64> {
        let t = self.surface_temperature_k(state, i)?;
        Ok(heating.convective_flux_w_m2(i, t) - self.radiated_flux_w_m2(t))
    }

    /// Energy stored in the wall of station `i` (J/m^2, relative to each material's enthalpy
    /// datum, the first temperature of its specific-heat table).
    pub fn stored_energy_j_m2(&self, state: &ThermalState, i: usize) -> ModelResult<f64> {
        Ok(conduction::stored_energy_j_m2(
            self.layup(),
            self.wall_temperatures_k(state, i)?,
        ))
    }

    /// Convective energy absorbed (J/m^2) at station `i` since the state was created.
    pub fn absorbed_energy_j_m2(&self, state: &ThermalState, i: usize) -> ModelResult<f64> {
        Ok(self.block(state, i)?[self.nodes_per_station()])
    }

    /// Energy radiated (J/m^2) from station `i` since the state was created.
    pub fn radiated_energy_j_m2(&self, state: &ThermalState, i: usize) -> ModelResult<f64> {
        Ok(self.block(state, i)?[self.nodes_per_station() + 1])
    }
}

/// Linearised radiative loss coefficient 4 eps sigma T^3 (W/(m^2 K)).
fn radiative_conductance(emissivity: f64, t_k: f64) -> f64 {
    4.0 * emissivity * STEFAN_BOLTZMANN * t_k.max(0.0).powi(3)
}

#[cfg(test)]
mod tests;
