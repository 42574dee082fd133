//! The slow submodels and how they couple to the fast state: the TPS conduction advanced at
//! fixed times t0 + k dt with the convective heating of the present flow, the wall temperatures
//! it gives the skin friction, and the eigen-solution re-solved when the fuel or the structure
//! temperature changed enough.

use super::layout::Layout;
use super::plant::{Plant, Scratch};
use super::slow_state::{blend, interval_fraction, SlowState, StationWall, WallField};
use crate::model::boundary_layer::{turbulent_flat_plate, BoundaryLayerPoint, BoundaryLayerProps};
use crate::model::error::{ModelError, ModelResult};
use crate::model::flow::FlowState;
use crate::model::structure::{Modes, TemperatureProfile};
use crate::model::thermal::{RecoveryHeating, SurfaceHeating, ThermalState};

/// The slow submodels' dynamic state.
///
/// The TPS conduction runs one interval ahead: at the start of each thermal interval
/// `[t0 + k dt, t0 + (k + 1) dt]` it is advanced over the whole interval with the convective
/// heating of the flow at that start (held over the interval), and what the vehicle sees in
/// between (the wall temperatures of the skin friction and heating, the reported temperatures)
/// moves linearly from the interval's start values (`start_*`) to the conduction's end values,
/// so that it is continuous in time ([`StationWall`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SlowModels {
    /// Start time (s): the thermal intervals begin at t0 + k dt.
    pub t0_s: f64,
    /// Length of a thermal interval (s; the scenario's `thermal_update_interval`).
    pub dt_thermal_s: f64,
    /// The TPS at the end of the present thermal interval.
    pub thermal: ThermalState,
    /// Index k of the present thermal interval; the next update is at t0 + (k + 1) dt.
    pub thermal_k: u64,
    /// Surface and structure mean temperature (K) per thermal station at the start of the
    /// present thermal interval.
    pub start_surface_k: Vec<f64>,
    pub start_structure_k: Vec<f64>,
    /// Count of structure checks done; the next one is at t0 + (k + 1) dt.
    pub structure_k: u64,
    /// Fuel (kg/m), structure temperatures per thermal station (K) and time (s) of the
    /// eigen-solution in force.
    pub modes_fuel_kg_m: f64,
    pub modes_temps_k: Vec<f64>,
    pub modes_time_s: f64,
    /// Convective heating coefficient (W/(m^2 K)) and recovery temperature (K) per thermal
    /// station, held over a thermal interval.
    pub heat_h: Vec<f64>,
    pub heat_taw: Vec<f64>,
}

impl SlowModels {
    /// The start at `t_s`: the TPS in the state `thermal` (held until the first
    /// [`SlowModels::begin_interval`]), the modes to be solved for `fuel_kg_m` at its structure
    /// temperatures, thermal intervals of `dt_thermal_s`.
    pub fn new(
        plant: &Plant,
        thermal: ThermalState,
        fuel_kg_m: f64,
        t_s: f64,
        dt_thermal_s: f64,
    ) -> ModelResult<SlowModels> {
        let nst = plant.thermal.station_count();
        let mut m = SlowModels {
            t0_s: t_s,
            dt_thermal_s,
            thermal,
            thermal_k: 0,
            start_surface_k: Vec::with_capacity(nst),
            start_structure_k: Vec::with_capacity(nst),
            structure_k: 0,
            modes_fuel_kg_m: fuel_kg_m,
            modes_temps_k: Vec::with_capacity(nst),
            modes_time_s: t_s,
            heat_h: vec![0.0; nst],
            heat_taw: vec![0.0; nst],
        };
        m.hold_thermal_state(plant)?;
        m.modes_temps_k.clone_from(&m.start_structure_k);
        Ok(m)
    }

    /// Makes the TPS state the start of the present interval too (the wall held, until the
    /// next [`SlowModels::begin_interval`]).
    pub fn hold_thermal_state(&mut self, plant: &Plant) -> ModelResult<()> {
        let th = &plant.thermal;
        self.start_surface_k.clear();
        self.start_structure_k.clear();
        for i in 0..th.station_count() {
            self.start_surface_k
                .push(th.surface_temperature_k(&self.thermal, i)?);
            self.start_structure_k
                .push(th.structure_mean_temperature_k(&self.thermal, i)?);
        }
        Ok(())
    }

    /// Time of the next thermal update.
    pub fn next_thermal_t(&self) -> f64 {
        self.t0_s + (self.thermal_k + 1) as f64 * self.dt_thermal_s
    }

    /// Start time (s) of the present thermal interval.
    pub fn interval_start_t(&self) -> f64 {
        self.t0_s + self.thermal_k as f64 * self.dt_thermal_s
    }

    /// Where the time `t_s` lies in the present thermal interval (0 at its start, 1 at its
    /// end).
    pub fn interval_fraction(&self, t_s: f64) -> f64 {
        interval_fraction(t_s, self.interval_start_t(), self.dt_thermal_s)
    }

    /// Time of the next structure check.
    pub fn next_structure_t(&self, dt_s: f64) -> f64 {
        self.t0_s + (self.structure_k + 1) as f64 * dt_s
    }

    /// Whether both update schedules are consistent with the time `t_s`: the next update of
    /// each lies ahead of it by at most one interval (a saved state that breaks this would make
    /// one step run every update it skipped).
    pub fn schedule_matches(&self, t_s: f64, dt_structure_s: f64) -> bool {
        let ok = |next: f64, dt: f64| {
            let slack = 1e-6 * dt + 1e-9 * t_s.abs().max(1.0);
            next >= t_s - slack && next <= t_s + dt + slack
        };
        ok(self.next_thermal_t(), self.dt_thermal_s)
            && ok(self.next_structure_t(dt_structure_s), dt_structure_s)
    }

    /// The convective heating held over the present thermal interval.
    pub fn heating(&self) -> RecoveryHeating<'_> {
        RecoveryHeating {
            h_w_m2_k: &self.heat_h,
            t_aw_k: &self.heat_taw,
        }
    }

    /// The surface and structure mean temperatures (K) of station `i` at the time `t_s`.
    pub fn temperatures_at(&self, plant: &Plant, i: usize, t_s: f64) -> ModelResult<(f64, f64)> {
        let th = &plant.thermal;
        let frac = self.interval_fraction(t_s);
        let (s0, c0) = match (self.start_surface_k.get(i), self.start_structure_k.get(i)) {
            (Some(s), Some(c)) => (*s, *c),
            _ => return Err(ModelError::InvalidInput(format!("thermal: no station {i}"))),
        };
        Ok((
            blend(s0, th.surface_temperature_k(&self.thermal, i)?, frac),
            blend(c0, th.structure_mean_temperature_k(&self.thermal, i)?, frac),
        ))
    }

    /// The update at the end of the present thermal interval: the next interval begins.
    pub fn thermal_update(&mut self, plant: &Plant, scratch: &Scratch) -> ModelResult<()> {
        self.thermal_k += 1;
        self.begin_interval(plant, scratch)
    }

    /// Begins the present thermal interval: its start values are the TPS as it stands, and the
    /// conduction is advanced over the interval with the heating of the flow that the last
    /// evaluation (`scratch`) computed, held over it.
    pub fn begin_interval(&mut self, plant: &Plant, scratch: &Scratch) -> ModelResult<()> {
        self.hold_thermal_state(plant)?;
        self.compute_heating(plant, scratch)?;
        let heating = RecoveryHeating {
            h_w_m2_k: &self.heat_h,
            t_aw_k: &self.heat_taw,
        };
        plant
            .thermal
            .step(&mut self.thermal, self.dt_thermal_s, &heating)?;
        Ok(())
    }

    /// Heat-transfer coefficient and recovery temperature at every thermal station from the
    /// flow of the last evaluation (`scratch`; [`FlowHeating`]), at the surface temperature of
    /// the TPS state.
    pub fn compute_heating(&mut self, plant: &Plant, scratch: &Scratch) -> ModelResult<()> {
        let props = plant.aero.boundary_layer_props();
        for i in 0..plant.thermal.station_count() {
            let (edge, run) = station_edge(plant, scratch, i)?;
            let tw = plant.thermal.surface_temperature_k(&self.thermal, i)?;
            let bl = turbulent_flat_plate(edge, run, tw, &props)?;
            self.heat_h[i] = bl.h_w_m2k;
            self.heat_taw[i] = bl.t_recovery_k;
        }
        Ok(())
    }

    /// The wall field of the surface temperatures `temps` (K, per thermal station).
    fn wall_field(plant: &Plant, temps: &[f64]) -> WallField {
        let th = &plant.thermal;
        let (mut up, mut lo) = (Vec::new(), Vec::new());
        for (i, &t) in temps.iter().enumerate() {
            if let Some((upper, s)) = th.station(i) {
                if upper {
                    up.push((s, t))
                } else {
                    lo.push((s, t))
                }
            }
        }
        let profile = |mut pts: Vec<(f64, f64)>| {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            TemperatureProfile::new(
                pts.iter().map(|p| p.0).collect(),
                pts.iter().map(|p| p.1).collect(),
            )
            .ok()
        };
        let mut field = WallField {
            upper: profile(up),
            lower: profile(lo),
            default_k: plant.aero.options().default_wall_k,
            panels: Vec::new(),
        };
        field.tabulate(plant.aero.panel_stations());
        field
    }

    /// The TPS surface temperatures (K) per station (the end of the present interval).
    fn end_surface_k(&self, plant: &Plant) -> Vec<f64> {
        let th = &plant.thermal;
        (0..th.station_count())
            .map(|i| {
                th.surface_temperature_k(&self.thermal, i)
                    .unwrap_or(f64::NAN)
            })
            .collect()
    }

    /// The wall the skin friction sees over the present thermal interval.
    pub fn wall(&self, plant: &Plant) -> StationWall {
        StationWall {
            start: Self::wall_field(plant, &self.start_surface_k),
            end: Self::wall_field(plant, &self.end_surface_k(plant)),
            t_start_s: self.interval_start_t(),
            span_s: self.dt_thermal_s,
        }
    }

    /// [`SlowModels::wall`] written into `wall` in place (no allocation) when its profiles
    /// have the stations of this TPS, else rebuilt.
    pub fn refresh_wall(&self, plant: &Plant, wall: &mut StationWall) {
        let th = &plant.thermal;
        let mut in_place = true;
        for i in 0..th.station_count() {
            let end = th.surface_temperature_k(&self.thermal, i);
            in_place &= match (th.station(i), self.start_surface_k.get(i), end) {
                (Some((upper, s)), Some(&t0), Ok(t1)) => {
                    [(&mut wall.start, t0), (&mut wall.end, t1)]
                        .into_iter()
                        .all(|(field, t)| {
                            let side = if upper {
                                &mut field.upper
                            } else {
                                &mut field.lower
                            };
                            side.as_mut().is_some_and(|p| p.set_at_station(s, t))
                        })
                }
                _ => false,
            };
        }
        if in_place {
            wall.start.tabulate(plant.aero.panel_stations());
            wall.end.tabulate(plant.aero.panel_stations());
            wall.t_start_s = self.interval_start_t();
            wall.span_s = self.dt_thermal_s;
        } else {
            *wall = self.wall(plant);
        }
    }

    /// One structure check at time `t_s` with the fuel of state `x`: re-solves the modes in
    /// `slow` when the fuel or the structure temperature changed enough (structure config
    /// `resolve`), tracked against the previous solution.
    pub fn structure_update(
        &mut self,
        plant: &Plant,
        x: &[f64],
        t_s: f64,
        slow: &mut SlowState,
    ) -> ModelResult<()> {
        self.structure_k += 1;
        let fuel = x[Layout::FUEL].max(0.0);
        let th = &plant.thermal;
        let mut dtemp = 0.0f64;
        for (i, before) in self.modes_temps_k.iter().enumerate() {
            let (_, t) = self.temperatures_at(plant, i, t_s)?;
            dtemp = dtemp.max((t - before).abs());
        }
        let policy = plant.structure.resolve_policy();
        if !policy.due(t_s - self.modes_time_s, fuel - self.modes_fuel_kg_m, dtemp) {
            return Ok(());
        }
        let (modes, w) = slow.modes_mut();
        w.temps.clear();
        for i in 0..th.station_count() {
            w.temps.push(self.temperatures_at(plant, i, t_s)?.1);
        }
        let profile = w
            .profile
            .get_or_insert_with(|| TemperatureProfile::uniform(0.0));
        structure_profile_into(plant, &w.temps, &mut w.points, profile)?;
        plant
            .structure
            .solve_modes_into(fuel, profile, true, modes, &mut w.modes)?;
        self.modes_fuel_kg_m = fuel;
        self.modes_temps_k.clone_from(&w.temps);
        self.modes_time_s = t_s;
        Ok(())
    }

    /// Solves the modes for the fuel and structure temperatures recorded as in force
    /// (`modes_fuel_kg_m`, `modes_temps_k`) into `slow.modes`, tracked against what it holds
    /// when `track`; sizes the scratch of later re-solutions (at initialization).
    pub fn solve_modes_in_force(
        &self,
        plant: &Plant,
        slow: &mut SlowState,
        track: bool,
    ) -> ModelResult<()> {
        let (modes, w) = slow.modes_mut();
        w.temps.reserve(self.modes_temps_k.len());
        let profile = w
            .profile
            .get_or_insert_with(|| TemperatureProfile::uniform(0.0));
        structure_profile_into(plant, &self.modes_temps_k, &mut w.points, profile)?;
        plant
            .structure
            .solve_modes_into(self.modes_fuel_kg_m, profile, track, modes, &mut w.modes)
    }

    /// The eigen-solution in force, re-solved from the fuel and temperatures it was solved for
    /// (deterministic, so bit for bit) and put in the order of the frequencies `omegas`:
    /// tracked against `previous` (the order they share unless two modes crossed since), else
    /// sorted by frequency; the frequencies must match exactly.
    pub fn resolve_modes(
        &self,
        plant: &Plant,
        previous: &Modes,
        omegas: &[f64],
    ) -> ModelResult<Modes> {
        let profile = structure_profile(plant, &self.modes_temps_k)?;
        let fuel = self.modes_fuel_kg_m;
        let matches = |m: &Modes| {
            m.count() == omegas.len() && (0..m.count()).all(|i| m.omega_rad_s(i) == omegas[i])
        };
        let tracked = plant
            .structure
            .solve_modes(fuel, &profile, Some(previous))?;
        if matches(&tracked) {
            return Ok(tracked);
        }
        let sorted = plant.structure.solve_modes(fuel, &profile, None)?;
        if matches(&sorted) {
            return Ok(sorted);
        }
        Err(ModelError::InvalidInput(
            "saved state: the mode order cannot be reproduced (modes crossed since it was saved)"
                .into(),
        ))
    }
}

/// The convective heating of one flow at every thermal station, at any wall temperature: the
/// boundary layer (Eckert reference temperature, turbulent, Colburn analogy: boundary_layer.rs)
/// under the edge state of the nearest aerodynamic panel on the station's surface, at the
/// station's running length.
pub struct FlowHeating<'a> {
    props: BoundaryLayerProps,
    /// Per station: the edge state and the running length (m).
    stations: Vec<(&'a FlowState, f64)>,
}

impl<'a> FlowHeating<'a> {
    /// The heating of the flow that the evaluation `scratch` computed.
    pub fn new(plant: &Plant, scratch: &'a Scratch) -> ModelResult<FlowHeating<'a>> {
        let stations = (0..plant.thermal.station_count())
            .map(|i| station_edge(plant, scratch, i))
            .collect::<ModelResult<Vec<_>>>()?;
        Ok(FlowHeating {
            props: plant.aero.boundary_layer_props(),
            stations,
        })
    }

    /// The boundary layer at station `i` over a wall at `t_wall_k` (K).
    pub fn at(&self, i: usize, t_wall_k: f64) -> ModelResult<BoundaryLayerPoint> {
        let (edge, run) = self
            .stations
            .get(i)
            .ok_or_else(|| ModelError::InvalidInput(format!("thermal: no station {i}")))?;
        turbulent_flat_plate(edge, *run, t_wall_k, &self.props)
    }
}

/// The boundary-layer edge state at thermal station `i` in the flow of the evaluation
/// `scratch` (that of the nearest aerodynamic panel on its surface) and the station's running
/// length (m).
fn station_edge<'a>(
    plant: &Plant,
    scratch: &'a Scratch,
    i: usize,
) -> ModelResult<(&'a FlowState, f64)> {
    let (upper, s) = plant.thermal.station(i).unwrap_or((true, 0.0));
    let edge = scratch
        .aero
        .edges
        .iter()
        .filter(|e| e.upper == upper)
        .min_by(|a, b| (a.s_m - s).abs().total_cmp(&(b.s_m - s).abs()))
        .ok_or_else(|| {
            ModelError::Config(format!("no aerodynamic panel near thermal station {i}"))
        })?;
    Ok((&edge.edge, (edge.run_length_m + (s - edge.s_m)).max(1e-3)))
}

impl SurfaceHeating for FlowHeating<'_> {
    /// `h(T_w) (T_aw(T_w) - T_w)`; NaN where the boundary layer cannot be evaluated.
    fn convective_flux_w_m2(&self, station: usize, t_wall_k: f64) -> f64 {
        self.at(station, t_wall_k)
            .map_or(f64::NAN, |bl| bl.h_w_m2k * (bl.t_recovery_k - t_wall_k))
    }
}

/// Structure temperature along the body from the per-station temperatures (upper and lower
/// stations at the same body station are averaged).
pub fn structure_profile(plant: &Plant, temps: &[f64]) -> ModelResult<TemperatureProfile> {
    let mut profile = TemperatureProfile::uniform(0.0);
    structure_profile_into(plant, temps, &mut Vec::new(), &mut profile)?;
    Ok(profile)
}

/// [`structure_profile`] into `out`, with `points` as scratch (no allocation within their
/// capacities).
fn structure_profile_into(
    plant: &Plant,
    temps: &[f64],
    points: &mut Vec<(f64, f64, usize)>,
    out: &mut TemperatureProfile,
) -> ModelResult<()> {
    let pts = points;
    pts.clear();
    for (i, t) in temps.iter().enumerate() {
        let (_, s) = plant.thermal.station(i).unwrap_or((true, 0.0));
        match pts.iter_mut().find(|p| (p.0 - s).abs() < 1e-9) {
            Some(p) => {
                p.1 += t;
                p.2 += 1;
            }
            None => pts.push((s, *t, 1)),
        }
    }
    // Stations are distinct (merged within 1e-9), so the unstable sort gives the one order.
    pts.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    if pts.is_empty() {
        // No thermal stations (temps is empty): a uniform room temperature.
        *out = TemperatureProfile::uniform(temps.first().copied().unwrap_or(293.15));
        return Ok(());
    }
    out.assign(
        pts.iter().map(|p| p.0),
        pts.iter().map(|p| p.1 / p.2 as f64),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::aero::WallTemperature;
    use crate::model::config::{parse, DEFAULT_VEHICLE_JSON};
    use crate::model::thermal::ConstantFlux;

    /// The wall's panel table is a cache: after the TPS has heated unevenly and the wall was
    /// refreshed in place, and when it is built anew, every panel of both fields (the
    /// interval's start and end) reads the profile's value to the bit, on both surfaces.
    #[test]
    fn analytic_panel_wall_table_matches_the_profiles() {
        let plant = Plant::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
        let cold = plant.thermal.initial_state(300.0);
        let mut models = SlowModels::new(&plant, cold, 1000.0, 0.0, 1.0).unwrap();
        let mut wall = models.wall(&plant);
        // Doman's (2007) case-1 flux (15 BTU/ft^2/s) for 30 s: the stations' surfaces heat apart
        let flux = ConstantFlux(15.0 * crate::model::constants::W_M2_PER_BTU_FT2_S);
        plant
            .thermal
            .step(&mut models.thermal, 30.0, &flux)
            .unwrap();
        models.refresh_wall(&plant, &mut wall);
        for w in [&wall, &models.wall(&plant)] {
            let stations: Vec<f64> = plant.aero.panel_stations().collect();
            for (field, heated) in [(&w.start, false), (&w.end, true)] {
                assert_eq!(field.panels.len(), stations.len());
                for (i, s) in stations.iter().enumerate() {
                    for upper in [true, false] {
                        let (a, b) = (
                            field.t_wall_panel_k(upper, i, *s),
                            field.t_wall_k(upper, *s),
                        );
                        assert_eq!(a.to_bits(), b.to_bits(), "panel {i} upper {upper}");
                        assert_eq!(a > 300.0, heated, "panel {i}: heated only at the end");
                    }
                }
            }
        }
    }

    /// The wall moves linearly over the interval: the start field at its start (to the bit),
    /// the end field at its end, halfway at its middle, held outside it.
    #[test]
    fn analytic_wall_moves_linearly_over_the_interval() {
        let plant = Plant::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
        let cold = plant.thermal.initial_state(300.0);
        let mut models = SlowModels::new(&plant, cold, 1000.0, 2.0, 1.0).unwrap();
        let flux = ConstantFlux(15.0 * crate::model::constants::W_M2_PER_BTU_FT2_S);
        plant.thermal.step(&mut models.thermal, 1.0, &flux).unwrap();
        let wall = models.wall(&plant);
        let s = plant.aero.panel_stations().nth(3).unwrap();
        let (t0, t1) = (wall.start.t_wall_k(false, s), wall.end.t_wall_k(false, s));
        assert!(t1 > t0 + 1.0, "the interval heats the wall: {t0} -> {t1}");
        let at = |t: f64| wall.at(t).t_wall_panel_k(false, 3, s);
        assert_eq!(at(2.0).to_bits(), t0.to_bits());
        assert_eq!(at(1.5).to_bits(), t0.to_bits());
        assert!((at(3.0) - t1).abs() <= 1e-12 * t1);
        assert!((at(2.5) - 0.5 * (t0 + t1)).abs() <= 1e-12 * t1);
        assert!((at(9.0) - t1).abs() <= 1e-12 * t1);
    }
}
