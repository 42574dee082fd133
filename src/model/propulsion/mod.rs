//! The scramjet: the first AFRL engine model of Doman 2007 and Bolender 2009, quasi-1-D,
//! calorically perfect air, per unit span.
//!
//! Stations: inlet entrance 1 (the forebody flow behind the bow shock, turned onto the engine
//! axis: without change of state as in Doman 2007, or by the cowl shock, see
//! [`inlet::InletTurning`]), diffuser exit 2 (isentropic, area ratio `A_d = A2/A1` a
//! control), combustor exit 3 (constant area, heat and fuel-mass addition, see [`combustor`]),
//! nozzle exit e (isentropic, fixed `A_n = Ae/A3`). Areas are stream-tube areas per unit span:
//! `A1 = mdot / (rho_1 V_1)` of the captured air, so mass is conserved exactly through the
//! engine.
//!
//! Forces (Doman 2007, "Engine Thrust and Moment", "Engine Inlet Conditions"):
//! * thrust along the engine axis, momentum and pressure terms relative to the freestream
//!   pressure: `T = mdot_e V_e - mdot_a V_1 + (p_e - p_inf) A_e - (p_1 - p_inf) A_1`;
//! * the inlet turning force of the captured stream ([`inlet::turning_force`]);
//! * moments about the cg, nose-up positive, `M = z F_x - x F_z` in body axes (x forward,
//!   z down) with the points of application given in [`EngineGeometry`].
//!
//! Order of evaluation: inlet capture -> turning onto the axis -> diffuser -> (optional duct
//! volume) -> combustor -> nozzle -> forces. Nothing here allocates.
//!
//! Limitations (stated, not hidden): constant gamma = 1.4 and R of air through the engine (no
//! dissociation, no change of composition with the fuel); the capture geometry traces the lip
//! streamline back parallel to the last forebody panel to a straight bow shock from the nose
//! (exact for the rigid straight ramp, approximate on a deformed forebody); fuel flow is
//! metered on the captured air also when the duct dynamics hold a different mass flow; the
//! thrust with the duct option counts the stored-momentum rate of the volume as zero.

pub mod combustor;
pub mod config;
pub mod duct_dynamics;
pub mod inlet;
pub mod isentropic_duct;

pub use config::{EngineConfig, EngineParams};
pub use duct_dynamics::DUCT_STATES;
pub use inlet::{InletRegime, InletTurning};

use crate::model::config::section;
use crate::model::error::{require_finite, ModelError, ModelResult};
use crate::model::flow::{FlowState, ForebodyFlow};
use crate::model::gas::isentropic;

/// Where the engine forces act, in body axes relative to the cg (x forward, z down, m), and
/// how the engine axis sits on the (possibly deformed) body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineGeometry {
    /// Pitch of the engine axis relative to the body x axis (rad, nose-up positive): the beam
    /// slope dw/ds at the engine (zero for the rigid vehicle).
    pub axis_pitch_rad: f64,
    /// Point of action of the inlet turning force (the inlet entrance at the end of the lower
    /// forebody), x forward of the cg (m).
    pub inlet_x_m: f64,
    /// See `inlet_x_m`, z below the cg (m).
    pub inlet_z_m: f64,
    /// Any point of the thrust line (the engine centre line), x forward of the cg (m).
    pub thrust_line_x_m: f64,
    /// See `thrust_line_x_m`, z below the cg (m).
    pub thrust_line_z_m: f64,
}

impl EngineGeometry {
    /// The rigid vehicle of Doman 2007 ("Engine Thrust and Moment"): cg on the body reference
    /// line through the nose, `cg_from_nose_m` aft of it; the inlet at the end of the forebody
    /// (length `forebody_m`, lower angle `lower_forebody_rad`), at depth `L_f tan(tau_1L)`;
    /// the thrust line `h_i / 2` below the inlet entrance.
    pub fn rigid(
        forebody_m: f64,
        lower_forebody_rad: f64,
        cg_from_nose_m: f64,
        inlet_height_m: f64,
    ) -> Self {
        let depth = forebody_m * lower_forebody_rad.tan();
        EngineGeometry {
            axis_pitch_rad: 0.0,
            inlet_x_m: cg_from_nose_m - forebody_m,
            inlet_z_m: depth,
            thrust_line_x_m: cg_from_nose_m - forebody_m,
            thrust_line_z_m: depth + 0.5 * inlet_height_m,
        }
    }
}

/// Everything one engine evaluation needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineInputs {
    /// Forebody flow from the aerodynamics (wind axes).
    pub forebody: ForebodyFlow,
    /// Angle of attack (rad): rotates wind-axis directions into body axes.
    pub alpha_rad: f64,
    /// Fuel equivalence ratio (-), >= 0.
    pub equivalence_ratio: f64,
    /// Diffuser area ratio A2/A1 (-); saturated at the configured limits (flagged).
    pub diffuser_area_ratio: f64,
    /// Points of action and engine-axis attitude.
    pub geometry: EngineGeometry,
    /// Duct-volume state (see [`duct_dynamics`]) when the dynamic option is used; `None` for
    /// the quasi-steady engine.
    pub duct_state: Option<[f64; 3]>,
}

/// Engine results, per unit span (forces N/m, moments N m/m, mass flows kg/s/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineOutputs {
    /// Thrust along the engine axis (N/m), forward positive.
    pub thrust_n_per_m: f64,
    /// Total engine force (thrust + inlet turning) along body x, forward (N/m).
    pub fx_n_per_m: f64,
    /// Total engine force along body z, down (N/m). Lift-like normal force is `-fz_n_per_m`.
    pub fz_n_per_m: f64,
    /// Total engine pitching moment about the cg, nose-up positive (N m/m).
    pub moment_nm_per_m: f64,
    /// Moment of the thrust alone (N m/m).
    pub thrust_moment_nm: f64,
    /// Inlet turning force along body x, forward (N/m).
    pub inlet_fx_n: f64,
    /// Inlet turning force along body z, down (N/m).
    pub inlet_fz_n: f64,
    /// Moment of the inlet turning force (N m/m).
    pub inlet_moment_nm: f64,
    /// Captured air mass flow (kg/s/m).
    pub captured_mass_flow_kg_s: f64,
    /// Captured over nose-to-lip freestream mass flow (-): < 1 with spillage.
    pub capture_ratio: f64,
    /// Fuel mass flow phi f_st mdot_air (kg/s/m).
    pub fuel_mass_flow_kg_s: f64,
    /// Mass flow through the nozzle exit (kg/s/m).
    pub exit_mass_flow_kg_s: f64,
    /// Inlet regime (FMU Integer via [`InletRegime::code`]).
    pub regime: InletRegime,
    /// The combustor is thermally choked; the heat release was limited at the choking point.
    pub choked: bool,
    /// The commanded diffuser area ratio was outside the configured limits and saturated.
    pub diffuser_saturated: bool,
    /// Diffuser area ratio actually used (-).
    pub diffuser_area_ratio: f64,
    /// Stream-tube area at the inlet entrance per unit span (m).
    pub inlet_area_m: f64,
    /// Combustor entry state.
    pub combustor_entry: FlowState,
    /// Combustor exit state.
    pub combustor_exit: FlowState,
    /// Combustor entry total temperature (K).
    pub combustor_entry_t0_k: f64,
    /// Combustor exit total temperature reached (K).
    pub combustor_exit_t0_k: f64,
    /// Combustor exit total temperature the fuel would give without choking (K).
    pub combustor_exit_t0_requested_k: f64,
    /// Heat released into the stream (W/m).
    pub heat_release_w: f64,
    /// Nozzle exit state (feeds the aftbody plume model).
    pub exit: FlowState,
    /// Nozzle exit stream-tube area per unit span (m).
    pub exit_area_m: f64,
}

impl EngineOutputs {
    /// The warning to log, if any.
    pub fn warning(&self) -> Option<&'static str> {
        match (self.choked, self.diffuser_saturated) {
            (false, false) => None,
            (true, false) => Some(
                "scramjet combustor thermally choked: heat release limited at the choking point \
                 (combustor exit Mach 1)",
            ),
            (false, true) => {
                Some("diffuser area ratio outside its configured limits: saturated at the limit")
            }
            (true, true) => Some(
                "scramjet combustor thermally choked (heat release limited at the choking point) \
                 and diffuser area ratio saturated at its configured limit",
            ),
        }
    }
}

/// The quasi-steady inlet and diffuser (shared by [`Engine::evaluate`] and the duct dynamics).
#[derive(Debug, Clone, Copy)]
struct FrontEnd {
    capture: inlet::Capture,
    turned: inlet::Turned,
    entry: FlowState,
    entry_area_m: f64,
    t0_k: f64,
    diffuser_exit: FlowState,
    diffuser_area_ratio: f64,
    diffuser_saturated: bool,
}

/// The scramjet, built from the `"engine"` configuration section.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Engine {
    /// Parameters in SI.
    pub params: EngineParams,
}

fn require_state(s: &FlowState, what: &str) -> ModelResult<()> {
    for (v, name) in [
        (s.p_pa, "p"),
        (s.t_k, "T"),
        (s.rho_kg_m3, "rho"),
        (s.mach, "Mach"),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(ModelError::InvalidInput(format!(
                "{what}: {name} must be > 0 ({v})"
            )));
        }
    }
    require_finite(s.v_m_s, what).map(|_| ())
}

impl Engine {
    /// Reads and validates the `"engine"` section of a parsed vehicle configuration.
    pub fn from_config(doc: &serde_json::Value) -> ModelResult<Engine> {
        let cfg: EngineConfig = section(doc, "engine")?;
        Ok(Engine {
            params: cfg.to_params()?,
        })
    }

    fn validate(&self, inp: &EngineInputs) -> ModelResult<()> {
        let phi = require_finite(inp.equivalence_ratio, "equivalence ratio")?;
        if phi < 0.0 {
            return Err(ModelError::InvalidInput(format!(
                "equivalence ratio must be >= 0 ({phi})"
            )));
        }
        require_finite(inp.diffuser_area_ratio, "diffuser area ratio")?;
        require_finite(inp.alpha_rad, "angle of attack")?;
        let g = &inp.geometry;
        for (v, what) in [
            (g.axis_pitch_rad, "engine axis pitch"),
            (g.inlet_x_m, "inlet x"),
            (g.inlet_z_m, "inlet z"),
            (g.thrust_line_x_m, "thrust line x"),
            (g.thrust_line_z_m, "thrust line z"),
            (inp.forebody.shock_angle_rad, "bow-shock angle"),
            (inp.forebody.ramp_angle_rad, "ramp angle"),
        ] {
            require_finite(v, what)?;
        }
        require_state(&inp.forebody.freestream, "freestream")?;
        require_state(&inp.forebody.at_inlet, "inlet flow")
    }

    fn front_end(&self, inp: &EngineInputs) -> ModelResult<FrontEnd> {
        self.validate(inp)?;
        let p = &self.params;
        let capture = inlet::capture(&inp.forebody)?;
        let turn = inp.forebody.ramp_angle_rad - inp.alpha_rad - inp.geometry.axis_pitch_rad;
        let turned = inlet::turn_onto_axis(
            p.inlet_turning,
            &inp.forebody.at_inlet,
            capture.mass_flow_kg_s_per_m,
            turn,
            inp.forebody.freestream.p_pa,
            p.gamma,
            p.r_j_kg_k,
        )?;
        let entry = turned.state;
        let entry_area_m = turned.area_m;
        let t0_k = entry.t_k * isentropic::total_temperature_ratio(entry.mach, p.gamma);
        let requested = inp.diffuser_area_ratio;
        let ad = requested.clamp(p.diffuser_area_ratio_min, p.diffuser_area_ratio_max);
        let diffuser_exit =
            isentropic_duct::area_change(&entry, ad, p.gamma, p.r_j_kg_k, "diffuser")?;
        Ok(FrontEnd {
            capture,
            turned,
            entry,
            entry_area_m,
            t0_k,
            diffuser_exit,
            diffuser_area_ratio: ad,
            diffuser_saturated: ad != requested,
        })
    }

    fn duct_boundary(&self, fe: &FrontEnd) -> duct_dynamics::DuctBoundary {
        duct_dynamics::DuctBoundary {
            mdot_in_kg_s: fe.capture.mass_flow_kg_s_per_m,
            t0_in_k: fe.t0_k,
            p_down_pa: fe.diffuser_exit.p_pa,
            area_m: fe.entry_area_m * fe.diffuser_area_ratio,
            length_m: self.params.duct_length_m,
        }
    }

    /// The duct state in equilibrium with the quasi-steady engine at `inp` (initial condition
    /// of the dynamic option).
    pub fn duct_equilibrium(&self, inp: &EngineInputs) -> ModelResult<[f64; 3]> {
        let fe = self.front_end(inp)?;
        Ok(duct_dynamics::equilibrium(
            &fe.diffuser_exit,
            fe.capture.mass_flow_kg_s_per_m,
            fe.t0_k,
        ))
    }

    /// Time derivative of the duct state `x` at the flight condition of `inp` (NASA APSE study, eqs.
    /// 1-3, see [`duct_dynamics`]); `inp.duct_state` is ignored.
    pub fn duct_derivative(&self, inp: &EngineInputs, x: &[f64; 3]) -> ModelResult<[f64; 3]> {
        let fe = self.front_end(inp)?;
        let p = &self.params;
        duct_dynamics::derivative(x, &self.duct_boundary(&fe), p.gamma, p.r_j_kg_k)
    }

    /// One evaluation of the engine (see the module doc).
    ///
    /// Errors: `InvalidInput` for NaN/infinite inputs, a negative equivalence ratio, a
    /// non-physical forebody flow or duct state; `Envelope` when the diffuser would choke
    /// (inlet unstart). Thermal choking is not an error: it is limited and flagged.
    pub fn evaluate(&self, inp: &EngineInputs) -> ModelResult<EngineOutputs> {
        let p = &self.params;
        let (g, r) = (p.gamma, p.r_j_kg_k);
        let fe = self.front_end(inp)?;
        let mdot_air = fe.capture.mass_flow_kg_s_per_m;
        let burner_area = fe.entry_area_m * fe.diffuser_area_ratio;

        let (burner_entry, burner_mdot) = match &inp.duct_state {
            None => (fe.diffuser_exit, mdot_air),
            Some(x) => {
                let (gas, mdot, _) = duct_dynamics::state_of(x, burner_area, g, r)?;
                (gas, mdot)
            }
        };
        let fuel = inp.equivalence_ratio * p.stoich_fuel_air * mdot_air;
        let f = fuel / burner_mdot;
        let burn = combustor::burn(
            &burner_entry,
            f,
            p.combustion_efficiency,
            p.fuel_lhv_j_kg,
            g,
            r,
        )?;
        let exit = isentropic_duct::area_change(&burn.exit, p.nozzle_area_ratio, g, r, "nozzle")?;
        let exit_area_m = burner_area * p.nozzle_area_ratio;
        let mdot_exit = burner_mdot + fuel;

        let p_inf = inp.forebody.freestream.p_pa;
        let entry = &fe.entry;
        let thrust = mdot_exit * exit.v_m_s - mdot_air * entry.v_m_s
            + (exit.p_pa - p_inf) * exit_area_m
            - (entry.p_pa - p_inf) * fe.entry_area_m;

        let geo = &inp.geometry;
        let eps = geo.axis_pitch_rad;
        let (se, ce) = eps.sin_cos();
        // forward unit vector of the engine axis and its downward normal, body axes (x, z)
        let axis = (ce, -se);
        let normal = (se, ce);
        let (fa, fn_) = (fe.turned.axial_n, fe.turned.normal_n);
        let inlet_fx = fa * axis.0 + fn_ * normal.0;
        let inlet_fz = fa * axis.1 + fn_ * normal.1;
        let (tx, tz) = (thrust * axis.0, thrust * axis.1);
        let moment = |x: f64, z: f64, fx: f64, fz: f64| z * fx - x * fz;
        let inlet_moment = moment(geo.inlet_x_m, geo.inlet_z_m, inlet_fx, inlet_fz);
        let thrust_moment = moment(geo.thrust_line_x_m, geo.thrust_line_z_m, tx, tz);
        let cp = p.cp();

        Ok(EngineOutputs {
            thrust_n_per_m: thrust,
            fx_n_per_m: tx + inlet_fx,
            fz_n_per_m: tz + inlet_fz,
            moment_nm_per_m: thrust_moment + inlet_moment,
            thrust_moment_nm: thrust_moment,
            inlet_fx_n: inlet_fx,
            inlet_fz_n: inlet_fz,
            inlet_moment_nm: inlet_moment,
            captured_mass_flow_kg_s: mdot_air,
            capture_ratio: fe.capture.capture_ratio,
            fuel_mass_flow_kg_s: fuel,
            exit_mass_flow_kg_s: mdot_exit,
            regime: fe.capture.regime,
            choked: burn.choked,
            diffuser_saturated: fe.diffuser_saturated,
            diffuser_area_ratio: fe.diffuser_area_ratio,
            inlet_area_m: fe.entry_area_m,
            combustor_entry: burner_entry,
            combustor_exit: burn.exit,
            combustor_entry_t0_k: burn.t0_entry_k,
            combustor_exit_t0_k: burn.t0_exit_k,
            combustor_exit_t0_requested_k: burn.t0_exit_requested_k,
            heat_release_w: cp * (mdot_exit * burn.t0_exit_k - burner_mdot * burn.t0_entry_k),
            exit,
            exit_area_m,
        })
    }
}
