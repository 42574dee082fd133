//! Skin friction on one panel: the turbulent flat-plate shear of
//! [`crate::model::boundary_layer`] (Eckert reference temperature, seed 001 eqs. 19-24) averaged
//! over the panel with the x^(-1/5) law.

use crate::model::boundary_layer::{wall_shear_times_run_fifth, BoundaryLayerProps};
use crate::model::error::ModelResult;
use crate::model::flow::FlowState;

/// The panel's share of the x^(-1/5) law: the mean of x^(-1/5) from run length `run0_m` to
/// `run1_m` (m from the surface's leading edge), (x1^(4/5) - x0^(4/5)) / (0.8 (x1 - x0))
/// (m^(-1/5)). Depends on the geometry only (computed once per fuselage panel).
pub fn run_factor(run0_m: f64, run1_m: f64) -> f64 {
    (run1_m.powf(0.8) - run0_m.powf(0.8)) / (0.8 * (run1_m - run0_m))
}

/// Mean wall shear (Pa) over a panel with the [`run_factor`] `run_factor` under the edge state
/// `edge`, wall at `t_wall_k`: tau_w x^(1/5) times the mean of x^(-1/5).
pub fn panel_mean_shear_pa(
    edge: &FlowState,
    run_factor: f64,
    t_wall_k: f64,
    props: &BoundaryLayerProps,
) -> ModelResult<f64> {
    Ok(wall_shear_times_run_fifth(edge, t_wall_k, props)? * run_factor)
}
