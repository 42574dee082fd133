//! The mapping from one evaluation of the vehicle to the FMU's outputs (the `Outputs` record is
//! generated from modelDescription.xml; this file says where each value comes from).

use super::coupling::SlowModels;
use super::layout::{Controls, Layout};
use super::plant::{accelerometer_nz, Detail, Scratch, Vehicle};
use super::records::Outputs;
use super::slow_state::SlowState;
use crate::model::deformation::BeamDeformation;
use crate::model::dynamics::{gravity_m_s2, RigidState};
use crate::model::error::ModelResult;
use crate::model::structure::ModalDeformation;
use crate::model::thermal::SurfaceHeating;
use autopilot_law::Reference;

/// Largest number of thermal stations the interface reports.
pub const MAX_REPORTED_STATIONS: usize = 10;

/// Everything the outputs are read from: the state, its derivative and the evaluation at it.
pub struct OutputSources<'a> {
    pub vehicle: &'a Vehicle,
    pub slow: &'a SlowState,
    pub models: &'a SlowModels,
    /// Time of the state (s).
    pub t_s: f64,
    pub x: &'a [f64],
    pub dx: &'a [f64],
    pub detail: &'a Detail,
    pub controls: &'a Controls,
    pub scratch: &'a Scratch,
    pub reference: &'a Reference,
    pub accelerometer_station_m: f64,
}

impl OutputSources<'_> {
    /// Writes every output but `trim_residual` (the trim sets it).
    pub fn write(&self, o: &mut Outputs) -> ModelResult<()> {
        let (x, dx, d) = (self.x, self.dx, self.detail);
        let layout = self.vehicle.layout;
        let plant = &self.vehicle.plant;
        let s = RigidState::read(x);
        let a = &self.scratch.aero;
        let e = &d.engine;
        let modes = self.slow.modes();
        o.velocity = s.v_m_s;
        o.flight_path_angle = s.gamma_rad;
        o.altitude = s.h_m;
        o.alpha = s.alpha_rad;
        o.pitch_rate = s.q_rad_s;
        o.pitch_attitude = s.alpha_rad + s.gamma_rad;
        o.downrange = s.range_m;
        let (eta, eta_dot) = (&x[layout.eta()], &x[layout.eta_dot()]);
        o.eta = [0.0; 3];
        o.eta_dot = [0.0; 3];
        o.omega = [0.0; 3];
        for i in 0..layout.modes {
            o.eta[i] = eta[i];
            o.eta_dot[i] = eta_dot[i];
            o.omega[i] = modes.omega_rad_s(i);
        }
        o.der_velocity = dx[Layout::V];
        o.der_flight_path_angle = dx[Layout::GAMMA];
        o.der_altitude = dx[Layout::H];
        o.der_alpha = dx[Layout::ALPHA];
        o.der_pitch_rate = dx[Layout::Q];
        o.mach = d.freestream.mach;
        o.dynamic_pressure = d.freestream.dynamic_pressure_pa();
        o.ambient_pressure = d.atmosphere.p_pa;
        o.ambient_temperature = d.atmosphere.t_k;
        o.ambient_density = d.atmosphere.rho_kg_m3;
        o.gravity = gravity_m_s2(s.h_m);
        o.load_factor = d.loads.wind_lift(s.alpha_rad) / (d.loads.mass_kg_per_m * o.gravity);
        o.lift = a.lift_n_per_m;
        o.drag = a.drag_n_per_m;
        o.lift_steady = a.steady.lift_n_per_m;
        o.lift_unsteady = a.unsteady.lift_n_per_m;
        o.lift_viscous = a.viscous.lift_n_per_m;
        o.drag_steady = a.steady.drag_n_per_m;
        o.drag_unsteady = a.unsteady.drag_n_per_m;
        o.drag_viscous = a.viscous.drag_n_per_m;
        o.pitching_moment = a.moment_nm_per_m;
        o.moment_steady = a.steady.moment_nm_per_m;
        o.moment_unsteady = a.unsteady.moment_nm_per_m;
        o.moment_viscous = a.viscous.moment_nm_per_m;
        let r = &a.regions;
        o.p_upper_forebody = r.upper_forebody_pa;
        o.p_upper_aftbody = r.upper_aft_pa;
        o.p_lower_forebody = r.lower_forebody_pa;
        o.p_nacelle = r.nacelle_pa;
        o.p_aftbody = r.aftbody_pa;
        o.p_elevator_lower = r.elevator_lower_pa;
        o.p_elevator_upper = r.elevator_upper_pa;
        o.thrust = e.thrust_n_per_m;
        o.engine_moment = e.moment_nm_per_m;
        o.captured_mass_flow = e.captured_mass_flow_kg_s;
        o.fuel_mass_flow = e.fuel_mass_flow_kg_s;
        o.combustor_inlet_mach = e.combustor_entry.mach;
        o.combustor_exit_mach = e.combustor_exit.mach;
        o.combustor_inlet_total_temperature = e.combustor_entry_t0_k;
        o.combustor_exit_total_temperature = e.combustor_exit_t0_k;
        o.nozzle_exit_pressure = e.exit.p_pa;
        o.inlet_regime = e.regime.code();
        o.inlet_force_x = e.inlet_fx_n;
        o.inlet_force_z = e.inlet_fz_n;
        o.net_force_x = d.loads.x_n_per_m;
        o.net_force_z = d.loads.z_n_per_m;
        o.elevator_regime = a.elevator_regime.code();
        o.combustor_choked = e.choked;
        o.mass = d.mass.mass_kg_per_m;
        o.fuel_remaining = x[Layout::FUEL].max(0.0);
        o.cg_station = d.mass.cg_station_m;
        o.pitch_inertia = d.mass.iyy_kg_m2_per_m;
        let def = ModalDeformation::new(modes, eta, eta_dot);
        let g = plant.aero.geometry();
        let nose = def.at(0.0);
        o.nose_deflection = nose.w_m;
        o.tail_deflection = def.at(g.length_m).w_m;
        o.nose_slope = nose.slope;
        o.elevator_slope = def.at(g.elevator.hinge_s_m.min(g.length_m)).slope;
        o.accelerometer_nz = accelerometer_nz(
            d,
            modes,
            &dx[layout.eta_dot()],
            self.accelerometer_station_m,
        );
        o.elevator = self.controls.elevator_rad;
        o.canard = self.controls.canard_rad;
        o.equivalence_ratio = self.controls.equivalence_ratio;
        o.diffuser_area_ratio = e.diffuser_area_ratio;
        self.write_thermal(o)?;
        o.trim_velocity = self.reference.velocity_m_s;
        o.trim_alpha = self.reference.alpha_rad;
        o.trim_elevator = self.reference.elevator_rad;
        o.trim_equivalence_ratio = self.reference.equivalence_ratio;
        Ok(())
    }

    /// Surface and structure temperatures at the state's time (moving linearly over the
    /// thermal interval, as the wall the aerodynamics sees), the net heat flux at that surface
    /// temperature, and the station positions.
    fn write_thermal(&self, o: &mut Outputs) -> ModelResult<()> {
        let plant = &self.vehicle.plant;
        let th = &plant.thermal;
        o.surface_temperature = [0.0; MAX_REPORTED_STATIONS];
        o.structure_temperature = [0.0; MAX_REPORTED_STATIONS];
        o.net_heat_flux = [0.0; MAX_REPORTED_STATIONS];
        o.thermal_station = [0.0; MAX_REPORTED_STATIONS];
        o.thermal_station_upper_mask = 0;
        let heating = self.models.heating();
        for i in 0..th.station_count().min(MAX_REPORTED_STATIONS) {
            let (surface, structure) = self.models.temperatures_at(plant, i, self.t_s)?;
            o.surface_temperature[i] = surface;
            o.structure_temperature[i] = structure;
            o.net_heat_flux[i] =
                heating.convective_flux_w_m2(i, surface) - th.radiated_flux_w_m2(surface);
            if let Some((upper, st)) = th.station(i) {
                o.thermal_station[i] = st;
                o.thermal_station_upper_mask |= (upper as i32) << i;
            }
        }
        Ok(())
    }
}
