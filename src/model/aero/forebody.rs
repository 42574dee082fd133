//! The lower-forebody march (nose to inlet) and the bow shock, recorded for the evaluation
//! that follows so that it does not march the forebody a second time.

use super::panel::{beam_at, beam_at_each, surface_theta};
use super::waves::Marcher;
use super::{check_freestream, Aero};
use crate::model::constants::R_AIR;
use crate::model::deformation::{BeamDeformation, BeamPoint};
use crate::model::error::{require_finite, ModelResult};
use crate::model::flow::{FlowState, ForebodyFlow};

/// The lower-forebody march as [`Aero::forebody_recorded`] left it, panel by panel, with the
/// upper surface over the same stations: what
/// [`Aero::evaluate`] reuses while it meets the same freestream, gamma and panel angles (the
/// march is then the same to the last bit), instead of marching the forebody a second time.
#[derive(Debug, Clone, Default)]
pub struct ForebodyMarch {
    /// Freestream and gamma of the recorded march (None: nothing recorded).
    pub(super) start: Option<(FlowState, f64)>,
    /// Surface angle to the freestream (rad), the state behind each panel and its
    /// `sqrt(M^2 - 1)` as the march carried it.
    pub(super) panels: Vec<(f64, FlowState, f64)>,
    /// The same for the upper surface over the lower forebody's stations: marched beside the
    /// lower forebody, so that the two chains of turns overlap in the processor.
    pub(super) upper: Vec<(f64, FlowState, f64)>,
    /// The beam at the lower-forebody panels' mid-stations (work space of the march); at every
    /// panel's mid-station after [`Aero::forebody_recorded`], for [`Aero::evaluate_recorded`].
    pub(super) beam: Vec<BeamPoint>,
    /// The key of the deformation the beam was read from ([`BeamDeformation::key`]), and
    /// whether it had one.
    pub(super) deformation_key: Vec<u64>,
    pub(super) keyed: bool,
}

impl Aero {
    /// Lower-forebody flow and bow-shock position for the inlet (see [`ForebodyFlow`]); it
    /// allocates its work space ([`Aero::forebody_recorded`] reuses one).
    ///
    /// The bow shock is the wave of the leading lower-forebody panel: its weak oblique-shock angle
    /// to the freestream, or the Mach angle when that panel expands the flow (alpha < -tau_1L).
    /// `at_inlet` is the state after the last lower-forebody panel, `ramp_angle_rad` that panel's
    /// angle to the freestream; the cowl lip is h_i below the deformed end of the forebody.
    pub fn forebody(
        &self,
        freestream: &FlowState,
        alpha_rad: f64,
        deformation: &dyn BeamDeformation,
    ) -> ModelResult<ForebodyFlow> {
        self.forebody_march(
            freestream,
            alpha_rad,
            deformation,
            &mut ForebodyMarch::default(),
            false,
        )
    }

    /// [`Aero::forebody`], recording the march, and the upper surface's over the same stations,
    /// in `record` for a following [`Aero::evaluate`] with the same inputs (no allocation once
    /// `record` has grown).
    pub fn forebody_recorded(
        &self,
        freestream: &FlowState,
        alpha_rad: f64,
        deformation: &dyn BeamDeformation,
        record: &mut ForebodyMarch,
    ) -> ModelResult<ForebodyFlow> {
        self.forebody_march(freestream, alpha_rad, deformation, record, true)
    }

    /// The march of [`Aero::forebody`] into `record`; `with_upper`: the upper surface over the
    /// same stations as well, interleaved with the lower forebody (its turns do not wait for
    /// the lower ones), for [`Aero::evaluate`] to resume.
    pub(super) fn forebody_march(
        &self,
        freestream: &FlowState,
        alpha_rad: f64,
        deformation: &dyn BeamDeformation,
        record: &mut ForebodyMarch,
        with_upper: bool,
    ) -> ModelResult<ForebodyFlow> {
        record.start = None;
        record.panels.clear();
        record.upper.clear();
        check_freestream(freestream)?;
        require_finite(alpha_rad, "angle of attack")?;
        let g = &self.geometry;
        let mut m = Marcher::new(*freestream, self.options.gamma, R_AIR);
        let mut upper = m;
        let mut shock = (1.0 / freestream.mach).asin();
        let mut sigma_last = g.tau_lower_rad;
        let stations = &self.mid_stations[..self.options.panels_forebody];
        // recorded: the beam at every panel's mid-station, for the evaluation that follows
        let read = if with_upper {
            &self.mid_stations[..]
        } else {
            stations
        };
        record.keyed = false;
        beam_at_each(deformation, read, &mut record.beam)?;
        record.keyed = deformation.key(&mut record.deformation_key);
        for i in 0..stations.len() {
            let beam = record.beam[i];
            let sigma = g.tau_lower_rad + beam.slope;
            let theta = surface_theta(false, sigma, alpha_rad);
            m.turn_to(theta)?;
            if i == 0 && theta > 0.0 {
                let p2_p1 = m.state.p_pa / freestream.p_pa;
                shock = shock_angle_of_jump(freestream.mach, p2_p1, self.options.gamma);
            }
            record.panels.push((theta, m.state, m.beta()));
            sigma_last = sigma;
            if with_upper {
                let rigid = self.stations[i].upper.rigid.1;
                let theta_upper = surface_theta(true, rigid + beam.slope, alpha_rad);
                upper.turn_to(theta_upper)?;
                record.upper.push((theta_upper, upper.state, upper.beta()));
            }
        }
        record.start = Some((*freestream, self.options.gamma));
        let lip = beam_at(deformation, g.forebody_m)?;
        let lip_s = g.forebody_m;
        let lip_z = g.z_inlet_m() + g.inlet_height_m + lip.w_m;
        let (sa, ca) = alpha_rad.sin_cos();
        Ok(ForebodyFlow {
            freestream: *freestream,
            at_inlet: m.state,
            shock_angle_rad: shock,
            ramp_angle_rad: m.theta_rad,
            lip_x_m: lip_s * ca - lip_z * sa,
            lip_z_m: lip_s * sa + lip_z * ca,
            inlet_height_m: g.inlet_height_m * sigma_last.cos(),
        })
    }
}

/// The angle (rad) to the upstream flow of the oblique shock that raises the pressure of a
/// stream at Mach `m1` by `p2_p1` (>= 1), the jump the march has just computed, instead of
/// solving the shock a second time: from `p2/p1 = 1 + 2 gamma (M1^2 sin^2 beta - 1) /
/// (gamma + 1)` (NACA 1135 eq. 128).
pub(super) fn shock_angle_of_jump(m1: f64, p2_p1: f64, gamma: f64) -> f64 {
    let mn2 = 1.0 + (p2_p1 - 1.0) * (gamma + 1.0) / (2.0 * gamma);
    (mn2.sqrt() / m1).min(1.0).asin()
}
