//! What an aerodynamic evaluation reads and writes: the wall temperatures, the inputs, and the
//! outputs with the work space that later evaluations reuse.

use super::evaluation::FuselageStage;
use super::forebody::ForebodyMarch;
use super::march::March;
use super::{ElevatorRegime, PistonTheory};
use crate::model::deformation::{BeamDeformation, BeamPoint};
use crate::model::flow::{FlowState, ForebodyFlow};

/// Wall temperature of the surfaces, for the skin friction (and the thermal model's heat flux).
pub trait WallTemperature {
    /// Wall temperature (K) of the upper (`upper` = true) or lower surface at station `s_m`.
    /// For the control surfaces `upper` is the face and `s_m` the station of the point.
    fn t_wall_k(&self, upper: bool, s_m: f64) -> f64;

    /// [`WallTemperature::t_wall_k`] at the mid-station `s_m` of fuselage panel `panel` (in the
    /// order of [`Aero::panel_stations`]), for a wall that keeps those values at hand.
    fn t_wall_panel_k(&self, upper: bool, _panel: usize, s_m: f64) -> f64 {
        self.t_wall_k(upper, s_m)
    }

    /// Writes into `key` (cleared first) what identifies these temperatures everywhere, so
    /// that a result computed from them is reused only where the key is equal; returns false,
    /// the default, when there is no such key: then nothing computed from them is reused.
    fn key(&self, key: &mut Vec<u64>) -> bool {
        key.clear();
        false
    }
}

/// The same wall temperature everywhere (K).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UniformWall(pub f64);

impl WallTemperature for UniformWall {
    fn t_wall_k(&self, _upper: bool, _s_m: f64) -> f64 {
        self.0
    }

    /// The temperature's bits.
    fn key(&self, key: &mut Vec<u64>) -> bool {
        key.clear();
        key.push(self.0.to_bits());
        true
    }
}

/// Everything one aerodynamic evaluation needs.
pub struct AeroInputs<'a> {
    /// Freestream (supersonic).
    pub freestream: FlowState,
    /// Angle of attack of the body reference line (rad, nose up).
    pub alpha_rad: f64,
    /// Pitch rate (rad/s, nose up).
    pub q_rad_s: f64,
    /// Elevator deflection (rad, trailing edge down).
    pub elevator_rad: f64,
    /// Canard deflection (rad, trailing edge down); ignored without a canard.
    pub canard_rad: f64,
    /// Current cg station (m aft of the nose).
    pub cg_station_m: f64,
    /// Elastic deflection of the beam.
    pub deformation: &'a dyn BeamDeformation,
    /// Forebody flow from [`Aero::forebody`] (its inlet state feeds the flow-through aftbody).
    pub forebody: &'a ForebodyFlow,
    /// Nozzle exit state for the aftbody plume; `None`: flow-through duct (see module doc).
    pub engine_exit: Option<FlowState>,
    /// Wall temperatures (use `UniformWall(aero.options().default_wall_k)` without a thermal model).
    pub wall: &'a dyn WallTemperature,
    /// Piston theory for this evaluation.
    pub piston: PistonTheory,
    /// Body-axis velocity relative to the air (u forward, w down, m/s) of the reference flight
    /// condition from which [`PistonVelocity::VehiclePerturbation`] measures the perturbation
    /// (the trim); `None`: the current one (no perturbation, as during the trim itself).
    pub piston_reference_m_s: Option<(f64, f64)>,
}

/// Lift, drag and moment of one contribution (wind axes, per unit span).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForceSplit {
    /// Lift (N/m), perpendicular to the freestream, up positive.
    pub lift_n_per_m: f64,
    /// Drag (N/m), along the freestream, aft positive.
    pub drag_n_per_m: f64,
    /// Pitching moment about the cg (N m/m), nose up positive.
    pub moment_nm_per_m: f64,
}

/// Length-weighted mean surface pressure of each region (Pa, steady + unsteady). 0 for a
/// region that does not exist (the canard when disabled).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RegionPressures {
    /// Upper surface ahead of the inlet station (s < L_f).
    pub upper_forebody_pa: f64,
    /// Upper surface aft of the inlet station.
    pub upper_aft_pa: f64,
    pub lower_forebody_pa: f64,
    pub nacelle_pa: f64,
    pub aftbody_pa: f64,
    pub elevator_lower_pa: f64,
    pub elevator_upper_pa: f64,
    pub canard_lower_pa: f64,
    pub canard_upper_pa: f64,
}

/// Net transverse load on the beam over one station interval.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PanelLoad {
    /// Mid-station (m).
    pub s_m: f64,
    /// Station interval (m).
    pub ds_m: f64,
    /// Force per unit length (N/m per m of span), +z down, upper and lower surfaces, steady +
    /// unsteady + viscous summed.
    pub fz_n_per_m: f64,
}

/// Boundary-layer edge conditions on one fuselage panel, for the heating.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceEdge {
    /// Upper (true) or lower surface.
    pub upper: bool,
    /// Mid-station (m).
    pub s_m: f64,
    /// Running length from the surface's leading edge (nose, cowl lip or engine exit) (m).
    pub run_length_m: f64,
    /// Steady inviscid edge state.
    pub edge: FlowState,
    /// Surface pressure, steady + unsteady (Pa).
    pub p_pa: f64,
}

/// Results of [`Aero::evaluate`]; reuse one between calls (the vectors keep their capacity).
#[derive(Debug, Clone, Default)]
pub struct AeroOutputs {
    pub lift_n_per_m: f64,
    pub drag_n_per_m: f64,
    /// Body-axis force (N/m), x forward.
    pub x_body_n_per_m: f64,
    /// Body-axis force (N/m), z down.
    pub z_body_n_per_m: f64,
    /// Pitching moment about the cg (N m/m), nose up.
    pub moment_nm_per_m: f64,
    pub steady: ForceSplit,
    pub unsteady: ForceSplit,
    pub viscous: ForceSplit,
    pub regions: RegionPressures,
    pub panels: Vec<PanelLoad>,
    /// z-force on the elevator (N/m, down), acting on the beam at `elevator_station_m`.
    pub elevator_fz_n: f64,
    pub elevator_station_m: f64,
    /// z-force on the canard (N/m, down); 0 without a canard.
    pub canard_fz_n: f64,
    pub canard_station_m: f64,
    /// Which flow reaches the elevator's faces.
    pub elevator_regime: ElevatorRegime,
    /// Depth of the elevator's leading edge and of the shear layer at its station below the
    /// reference line (m): the leading edge is above the shear layer when the first is smaller.
    pub elevator_leading_edge_z_m: f64,
    pub shear_layer_z_m: f64,
    pub edges: Vec<SurfaceEdge>,
    /// The lower-forebody march of the last [`Aero::forebody_recorded`] into these outputs.
    pub forebody_march: ForebodyMarch,
    /// The beam at the fuselage panels' mid-stations in the last evaluation (work space).
    pub(super) beam: Vec<BeamPoint>,
    /// The fuselage part of the last evaluation, and its march as it stood at the first
    /// aftbody station (what the engine's exit state does not reach), for
    /// [`Aero::evaluate_after`].
    pub(super) fuselage_stage: Option<FuselageStage>,
    pub(super) aftbody_march: Option<March>,
    /// The keys of the deformation and of the wall the fuselage stage was computed with
    /// ([`BeamDeformation::key`], [`WallTemperature::key`]; empty when either had none), and
    /// the keys of the present evaluation's (work space).
    pub(super) stage_keys: StageKeys,
    pub(super) keys_now: StageKeys,
    /// The steady states on the upper and lower panel of each station from the last march
    /// (work space).
    pub(super) marched: Vec<[FlowState; 2]>,
    /// The friction law of each of their panels, upper and lower (work space,
    /// [`Aero::panel_shear_x5`]).
    pub(super) shear_x5: Vec<f64>,
}

/// The keys of a deformation and of a wall, as [`BeamDeformation::key`] and
/// [`WallTemperature::key`] write them.
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct StageKeys {
    pub(super) deformation: Vec<u64>,
    pub(super) wall: Vec<u64>,
    /// Whether both had keys.
    pub(super) keyed: bool,
}

impl StageKeys {
    /// The keys of `inp`'s deformation and wall.
    pub(super) fn read(&mut self, inp: &AeroInputs) {
        let d = inp.deformation.key(&mut self.deformation);
        let w = inp.wall.key(&mut self.wall);
        self.keyed = d && w;
    }

    /// Whether a stage computed with the keys `self` may be reused by an evaluation with
    /// `now`.
    pub(super) fn admit(&self, now: &StageKeys) -> bool {
        self.keyed && now.keyed && self == now
    }
}
