//! The march over the fuselage stations: the steady states on each panel, resumed from a
//! recorded forebody march where it is the same to the bit.

use super::accumulators::{Means, Sums};
use super::panel::surface_theta;
use super::waves::{plume, Marcher};
use super::{Aero, AeroOutputs, Ctx, LocalStreams, LowerPart, NacelleInflow, Stream};
use crate::model::constants::R_AIR;
use crate::model::error::ModelResult;
use crate::model::flow::FlowState;

/// The march over the fuselage stations as it stands before station `next`: the two surfaces'
/// flows, the sums so far, and how many panel loads and edges it has written.
#[derive(Debug, Clone, Copy)]
pub(super) struct March {
    pub(super) next: usize,
    pub(super) upper: Marcher,
    pub(super) lower: Marcher,
    pub(super) prev_part: LowerPart,
    /// The lower forebody is still the one `forebody_recorded` marched.
    pub(super) reuse: bool,
    /// The upper surface is still the one `forebody_recorded` marched over those stations.
    pub(super) reuse_upper: bool,
    pub(super) local: LocalStreams,
    pub(super) sums: Sums,
    pub(super) means: Means,
    pub(super) panels: usize,
    pub(super) edges: usize,
}

impl Aero {
    /// The march of [`Aero::fuselage`] from `m` to the tail: the steady states on the upper and
    /// lower panel of each station into `out.marched`, the streams that reach the control
    /// surfaces into `m`, and the march at the first aftbody station into `out.aftbody_march`
    /// (the force pass fills in its sums and counts).
    pub(super) fn march_states(
        &self,
        ctx: &Ctx,
        exit: &FlowState,
        m: &mut March,
        out: &mut AeroOutputs,
    ) -> ModelResult<()> {
        let inp = ctx.inp;
        let g = &self.geometry;
        let gamma = self.options.gamma;
        let fs = inp.freestream;
        let alpha = inp.alpha_rad;
        let exit_s = g.exit_station_m();
        let shock_outside_lip = self.options.nacelle_inflow == NacelleInflow::ShockLayer
            && inp.forebody.shock_angle_rad > inp.forebody.lip_z_m.atan2(inp.forebody.lip_x_m);
        let canard_s = g.canard.map(|c| c.hinge_s_m);
        out.marched.truncate(m.next);
        for (i, st) in self.stations.iter().enumerate().skip(m.next) {
            if st.part == LowerPart::Aftbody && out.aftbody_march.is_none() {
                m.next = i;
                out.aftbody_march = Some(*m);
            }
            let March {
                upper,
                lower,
                prev_part,
                reuse,
                reuse_upper,
                local,
                ..
            } = m;
            let slope = out.beam[i].slope;
            // the panels' directions to the freestream (as Panel::theta of their panels)
            let theta_upper = surface_theta(true, st.upper.rigid.1 + slope, alpha);
            let theta_lower = surface_theta(false, st.lower.rigid.1 + slope, alpha);
            // upper surface, from the nose (over the forebody as `forebody_recorded` marched it)
            let recorded = out.forebody_march.upper.get(i);
            resume_or_turn(upper, recorded, theta_upper, reuse_upper)?;
            // lower surface
            let part = st.part;
            let state = match part {
                LowerPart::Forebody | LowerPart::Nacelle => {
                    if part == LowerPart::Nacelle
                        && *prev_part == LowerPart::Forebody
                        && !shock_outside_lip
                    {
                        // the nacelle underside starts afresh in the freestream at the cowl lip
                        *lower = Marcher::new(fs, gamma, R_AIR);
                    }
                    // the lower forebody as `forebody_recorded` marched it
                    let recorded = out.forebody_march.panels.get(i);
                    let recorded = recorded.filter(|_| part == LowerPart::Forebody);
                    resume_or_turn(lower, recorded, theta_lower, reuse)?;
                    if part == LowerPart::Nacelle {
                        local.under_nacelle = Some(Stream {
                            state: lower.state,
                            theta_rad: lower.theta_rad,
                        });
                    }
                    lower.state
                }
                LowerPart::Aftbody => {
                    plume(exit, fs.p_pa, st.sm - exit_s, g.aftbody_m, gamma, R_AIR)
                }
            };
            *prev_part = part;
            if canard_s.is_some_and(|c| c >= st.s0 && c <= st.s1) {
                local.canard = Some([
                    Stream {
                        state,
                        theta_rad: theta_lower,
                    },
                    Stream {
                        state: upper.state,
                        theta_rad: theta_upper,
                    },
                ]);
            }
            out.marched.push([upper.state, state]);
        }
        m.next = self.stations.len();
        Ok(())
    }
}

/// Turns `m` to `theta_rad`, or, while `reuse` holds, takes the `recorded` point of a march
/// (surface angle, state, beta) when its angle is `theta_rad`: the march is then the same to
/// the last bit. The first point not taken clears `reuse` (the record's later points follow
/// another chain).
pub(super) fn resume_or_turn(
    m: &mut Marcher,
    recorded: Option<&(f64, FlowState, f64)>,
    theta_rad: f64,
    reuse: &mut bool,
) -> ModelResult<()> {
    match recorded.filter(|_| *reuse) {
        Some(&(t, state, beta)) if t == theta_rad => {
            m.resume(state, theta_rad, beta);
            Ok(())
        }
        _ => {
            *reuse = false;
            m.turn_to(theta_rad)
        }
    }
}
