//! The all-moving control surfaces (elevator, canard): flat plates hinged at mid-chord, each
//! face marched by shock-expansion theory from the stream that reaches it.

use super::accumulators::{Mean, Sums};
use super::friction::run_factor;
use super::geometry::Plate;
use super::panel::Panel;
use super::waves::Marcher;
use super::{Aero, Ctx};
use crate::model::constants::R_AIR;
use crate::model::deformation::BeamPoint;
use crate::model::error::ModelResult;
use crate::model::flow::FlowState;

/// A stream approaching a surface: its state and its direction to the freestream (rad), in the
/// convention of the face it reaches (positive = turned into that face).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stream {
    pub state: FlowState,
    pub theta_rad: f64,
}

impl Stream {
    /// The same stream seen from the opposite face (its direction changes sign).
    pub fn flipped(self) -> Stream {
        Stream {
            theta_rad: -self.theta_rad,
            ..self
        }
    }
}

/// Which flow reaches the elevator's faces (an output of every evaluation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ElevatorRegime {
    /// Both faces in the freestream (`control_surface_inflow = "freestream"`).
    #[default]
    Freestream,
    /// The whole plate below the shear layer: both faces in the flow under the nacelle.
    UnderNacelle,
    /// The leading edge above the shear layer: the lower face in the flow under the nacelle, the
    /// upper face in the plume (nozzle flow expanding along the aftbody).
    UpperFaceInPlume,
}

impl ElevatorRegime {
    /// Numeric code for the interface: 0 freestream, 1 under the nacelle, 2 upper face in the plume.
    pub fn code(self) -> i32 {
        match self {
            ElevatorRegime::Freestream => 0,
            ElevatorRegime::UnderNacelle => 1,
            ElevatorRegime::UpperFaceInPlume => 2,
        }
    }
}

/// Mean pressures of the two faces.
pub(super) struct FaceMeans<'a> {
    pub lower: &'a mut Mean,
    pub upper: &'a mut Mean,
}

/// The [`run_factor`] of each of the `n` chordwise panels of `plate` (from its leading edge).
pub(super) fn run_factors(plate: &Plate, n: usize) -> Vec<f64> {
    let dl = plate.chord_m / n as f64;
    (0..n)
        .map(|k| run_factor(k as f64 * dl, (k as f64 + 1.0) * dl))
        .collect()
}

impl Aero {
    /// Leading-edge position (station, depth) of `plate` at deflection `delta` (rad, trailing
    /// edge down), on the beam deformed as `beam` at its hinge (m).
    pub(super) fn leading_edge(plate: &Plate, beam: &BeamPoint, delta: f64) -> (f64, f64) {
        let (sn, cs) = (delta + beam.slope).sin_cos();
        (
            plate.hinge_s_m - 0.5 * plate.chord_m * cs,
            plate.hinge_z_m + beam.w_m - 0.5 * plate.chord_m * sn,
        )
    }

    /// The plate deflected by `delta` (trailing edge down) plus the beam slope at the hinge
    /// (`beam`: the beam there), its lower face reached by `lower` and its upper face by
    /// `upper` (each in its face's convention); `runs` are its panels' [`run_factors`].
    /// Returns the z-force on the plate (N/m, down).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn plate(
        &self,
        ctx: &Ctx,
        plate: &Plate,
        runs: &[f64],
        beam: &BeamPoint,
        delta: f64,
        faces: [Stream; 2],
        sums: &mut Sums,
        means: FaceMeans,
    ) -> ModelResult<f64> {
        let inp = ctx.inp;
        let sigma = delta + beam.slope;
        let n = self.options.panels_control_surface;
        let dl = plate.chord_m / n as f64;
        let (sn, cs) = sigma.sin_cos();
        let mut fz = 0.0;
        for (upper, stream) in [(false, faces[0]), (true, faces[1])] {
            let mut m = Marcher::at(stream.state, stream.theta_rad, self.options.gamma, R_AIR);
            for (k, &run_factor) in runs.iter().enumerate().take(n) {
                let xi = -0.5 * plate.chord_m + (k as f64 + 0.5) * dl;
                let panel = Panel {
                    index: None,
                    s_m: plate.hinge_s_m + xi * cs,
                    z_m: plate.hinge_z_m + beam.w_m + xi * sn,
                    len_m: dl,
                    sigma,
                    sin_cos: (sn, cs),
                    upper,
                    w_dot: beam.w_dot_m_s + beam.slope_dot * xi * cs,
                    run0_m: k as f64 * dl,
                    run1_m: (k as f64 + 1.0) * dl,
                    run_factor,
                };
                if k == 0 {
                    m.turn_to(panel.theta(inp.alpha_rad))?;
                }
                let f = self.panel_force(ctx, &panel, &m.state)?;
                sums.add(&f, (panel.s_m, panel.z_m), ctx.cg);
                fz += f.fz();
                if upper {
                    means.upper.add(f.p_total, dl);
                } else {
                    means.lower.add(f.p_total, dl);
                }
            }
        }
        Ok(fz)
    }
}
