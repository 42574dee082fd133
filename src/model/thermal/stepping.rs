//! Advancing the conduction: the stable explicit step, one step of every station under a
//! surface heating (explicit or implicit, with radiation and the range check), and the
//! accumulated energies.

use super::{
    conduction, radiative_conductance, Scheme, StepReport, SurfaceHeating, Thermal, ThermalState,
};
use crate::model::error::{ModelError, ModelResult};

impl Thermal {
    /// Largest stable explicit step (s) over all stations at the present temperatures, from
    /// conduction and the surface's radiative linearisation `4 eps sigma T^3` (convection, which
    /// `step` adds from the heating it is given, lowers it further). Without the safety factor.
    pub fn stable_dt_s(&self, state: &ThermalState) -> f64 {
        let n = self.nodes_per_station();
        state
            .data
            .chunks_exact(self.block_len())
            .map(|b| {
                let temps = &b[..n];
                let h = radiative_conductance(
                    self.params.emissivity,
                    temps.first().copied().unwrap_or(0.0),
                );
                conduction::stable_dt_s(self.layup(), temps, h)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Advances every station by `dt_s` seconds under `heating`, landing exactly on `dt_s`:
    /// implicit, in equal sub-steps of at most its `max_step_s`; explicit, in sub-steps no
    /// longer than the safety factor times the stability limit (recomputed every sub-step from the
    /// present temperatures, including the heating's convective conductance).
    ///
    /// Errors: `dt_s` negative or not finite, a non-finite heating flux, (explicit) a stability
    /// limit below `min_stable_step_s` (a convective conductance too large for the grid), or a
    /// wall temperature leaving `(0, max_wall_temperature_k]`. On error the state may be
    /// part-stepped.
    pub fn step(
        &self,
        state: &mut ThermalState,
        dt_s: f64,
        heating: &dyn SurfaceHeating,
    ) -> ModelResult<StepReport> {
        self.step_by(self.scheme, state, dt_s, heating)
    }

    /// [`Thermal::step`] by `scheme` instead of the model's own (a long soak takes implicit
    /// steps far longer than the model's `max_step_s`).
    pub fn step_by(
        &self,
        scheme: Scheme,
        state: &mut ThermalState,
        dt_s: f64,
        heating: &dyn SurfaceHeating,
    ) -> ModelResult<StepReport> {
        if !(dt_s.is_finite() && dt_s >= 0.0) {
            return Err(ModelError::InvalidInput(format!(
                "thermal step dt must be finite and >= 0, got {dt_s}"
            )));
        }
        if state.data.len() != self.state_len() {
            return Err(ModelError::InvalidInput(
                "thermal state does not match the model".into(),
            ));
        }
        let n = self.nodes_per_station();
        let block_len = self.block_len();
        let mut report = StepReport { max_substeps: 0 };
        // the data changes below (also when a station fails part-way)
        state.means_valid = false;
        let scratch = &mut state.scratch;
        if scratch.len() < conduction::IMPLICIT_SCRATCH_PER_NODE * n {
            scratch.resize(conduction::IMPLICIT_SCRATCH_PER_NODE * n, 0.0);
        }
        for (i, block) in state.data.chunks_exact_mut(block_len).enumerate() {
            let (temps, acc) = block.split_at_mut(n);
            let substeps = match scheme {
                Scheme::Explicit => self.step_station(i, temps, acc, dt_s, heating)?,
                Scheme::Implicit { max_step_s } => {
                    let count = (dt_s / max_step_s).ceil() as usize;
                    self.step_station_implicit(i, temps, acc, dt_s, count, heating, scratch)?
                }
            };
            report.max_substeps = report.max_substeps.max(substeps);
        }
        self.refresh_means(state);
        Ok(report)
    }

    /// Convective flux and conductance at station `i` and surface temperature `t_s`, checked.
    pub(super) fn convection(
        &self,
        i: usize,
        t_s: f64,
        heating: &dyn SurfaceHeating,
    ) -> ModelResult<(f64, f64)> {
        let q_conv = heating.convective_flux_w_m2(i, t_s);
        let h_conv = heating.convective_conductance_w_m2_k(i, t_s);
        if !q_conv.is_finite() || !h_conv.is_finite() {
            return Err(ModelError::InvalidInput(format!(
                "thermal station {i}: convective flux {q_conv} W/m2 or conductance {h_conv} W/m2/K not finite"
            )));
        }
        Ok((q_conv, h_conv))
    }

    /// `Envelope` error if a wall temperature of station `i` left `(0, max_wall_temperature_k]`.
    pub(super) fn check_range(&self, i: usize, temps: &[f64]) -> ModelResult<()> {
        let t_max = self.params.max_wall_temperature_k;
        // finite, > 0 and <= t_max as comparisons only (NaN fails each)
        let inside = |t: f64| (t > 0.0) & (t <= t_max) & (t < f64::INFINITY);
        // every node checked without an early exit (the common case, which vectorizes), the
        // first one outside looked for only when there is one
        if temps.iter().fold(true, |ok, &t| ok & inside(t)) {
            return Ok(());
        }
        match temps.iter().enumerate().find(|(_, t)| !inside(**t)) {
            Some((j, t)) => Err(ModelError::Envelope(format!(
                "thermal station {i} node {j}: wall temperature {t:.1} K outside (0, {t_max}] K"
            ))),
            None => Ok(()),
        }
    }

    /// `count` equal backward-Euler sub-steps landing on `dt_s`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn step_station_implicit(
        &self,
        i: usize,
        temps: &mut [f64],
        acc: &mut [f64],
        dt_s: f64,
        count: usize,
        heating: &dyn SurfaceHeating,
        scratch: &mut [f64],
    ) -> ModelResult<usize> {
        if count == 0 {
            return Ok(0);
        }
        let h = dt_s / count as f64;
        for _ in 0..count {
            let t_s = temps.first().copied().unwrap_or(0.0);
            let (q_conv, h_conv) = self.convection(i, t_s, heating)?;
            let (q_rad, h_rad) = (
                self.radiated_flux_w_m2(t_s),
                radiative_conductance(self.params.emissivity, t_s),
            );
            let h_conv = h_conv.max(0.0);
            let surface = conduction::SurfaceFlux {
                q_w_m2: q_conv - q_rad,
                conductance_w_m2_k: h_conv + h_rad,
            };
            let dt0 = conduction::implicit_step(self.layup(), temps, h, surface, scratch)?;
            if let [absorbed, radiated, ..] = acc {
                *absorbed += (q_conv - h_conv * dt0) * h;
                *radiated += (q_rad + h_rad * dt0) * h;
            }
            self.check_range(i, temps)?;
        }
        Ok(count)
    }

    pub(super) fn step_station(
        &self,
        i: usize,
        temps: &mut [f64],
        acc: &mut [f64],
        dt_s: f64,
        heating: &dyn SurfaceHeating,
    ) -> ModelResult<usize> {
        let p = &self.params;
        let mut remaining = dt_s;
        let mut substeps = 0;
        while remaining > 0.0 {
            let t_s = temps.first().copied().unwrap_or(0.0);
            let (q_conv, h_conv) = self.convection(i, t_s, heating)?;
            let q_rad = self.radiated_flux_w_m2(t_s);
            let h_surface = radiative_conductance(p.emissivity, t_s) + h_conv.max(0.0);
            let limit =
                p.stability_safety_factor * conduction::stable_dt_s(self.layup(), temps, h_surface);
            if limit < p.min_stable_step_s && limit < remaining {
                return Err(ModelError::InvalidInput(format!(
                    "thermal station {i}: stable step {limit:.3e} s is below min_stable_step_s = {} s \
                     (surface {t_s:.1} K, convective conductance {h_conv:.1} W/m2/K)",
                    p.min_stable_step_s
                )));
            }
            // Equal sub-steps over what is left, none above the limit; the last lands on dt_s.
            let h = if limit >= remaining {
                remaining
            } else {
                remaining / (remaining / limit).ceil()
            };
            conduction::explicit_step(self.layup(), temps, h, q_conv - q_rad)?;
            if let [absorbed, radiated, ..] = acc {
                *absorbed += q_conv * h;
                *radiated += q_rad * h;
            }
            remaining = if h >= remaining { 0.0 } else { remaining - h };
            substeps += 1;
            self.check_range(i, temps)?;
        }
        Ok(substeps)
    }
}
