//! The entry points of an evaluation: in full, after a recorded forebody march, and after an
//! evaluation that differs only in the control surfaces or the engine's exit state (what it
//! reuses, and the inputs that must match for it).

use super::accumulators::{Means, Sums};
use super::march::March;
use super::panel::beam_at_each;
use super::waves::Marcher;
use super::{Aero, AeroInputs, AeroOutputs, Ctx, LocalStreams, LowerPart, PistonTheory};
use crate::model::constants::R_AIR;
use crate::model::error::ModelResult;
use crate::model::flow::{FlowState, ForebodyFlow};

/// The fuselage part of an evaluation (everything before the control surfaces: their sums
/// continue from it) and the inputs it was computed for.
#[derive(Debug, Clone, Copy)]
pub(super) struct FuselageStage {
    pub(super) inputs: StageInputs,
    pub(super) sums: Sums,
    pub(super) means: Means,
    pub(super) local: LocalStreams,
}

/// The plain-data inputs of an evaluation other than the control-surface deflections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct StageInputs {
    pub(super) freestream: FlowState,
    pub(super) alpha_rad: f64,
    pub(super) q_rad_s: f64,
    pub(super) cg_station_m: f64,
    pub(super) forebody: ForebodyFlow,
    pub(super) engine_exit: Option<FlowState>,
    pub(super) piston: PistonTheory,
    pub(super) piston_reference_m_s: Option<(f64, f64)>,
}

impl StageInputs {
    pub(super) fn of(inp: &AeroInputs) -> StageInputs {
        StageInputs {
            freestream: inp.freestream,
            alpha_rad: inp.alpha_rad,
            q_rad_s: inp.q_rad_s,
            cg_station_m: inp.cg_station_m,
            forebody: *inp.forebody,
            engine_exit: inp.engine_exit,
            piston: inp.piston,
            piston_reference_m_s: inp.piston_reference_m_s,
        }
    }
}

impl Aero {
    /// Full evaluation; fills `out` (reuse it between calls: no allocation once the vectors have
    /// grown to size).
    pub fn evaluate(&self, inp: &AeroInputs, out: &mut AeroOutputs) -> ModelResult<()> {
        self.evaluate_reading(inp, out, false)
    }

    /// [`Aero::evaluate`] after [`Aero::forebody_recorded`] into `out.forebody_march`: the beam
    /// is read from that record instead of again when the record's deformation has the key of
    /// `inp.deformation` ([`BeamDeformation::key`](crate::model::deformation::BeamDeformation::key)).
    /// The same results to the bit; a record of another freestream, of another deformation or
    /// of one without a key, or without the beam at every station, is not used.
    pub fn evaluate_recorded(&self, inp: &AeroInputs, out: &mut AeroOutputs) -> ModelResult<()> {
        self.evaluate_reading(inp, out, true)
    }

    /// [`Aero::evaluate`], with the beam from the forebody record when `recorded` allows it.
    pub(super) fn evaluate_reading(
        &self,
        inp: &AeroInputs,
        out: &mut AeroOutputs,
        recorded: bool,
    ) -> ModelResult<()> {
        out.fuselage_stage = None;
        out.aftbody_march = None;
        let (ctx, exit) = self.context(inp)?;
        out.panels.clear();
        out.edges.clear();
        let (fs, gamma) = (inp.freestream, self.options.gamma);
        let record = &out.forebody_march;
        // the record was marched in this freestream
        let recorded_here = record.start == Some((fs, gamma));
        let same_deformation = recorded
            && record.keyed
            && inp.deformation.key(&mut out.keys_now.deformation)
            && out.keys_now.deformation == record.deformation_key;
        if same_deformation && recorded_here && record.beam.len() == self.mid_stations.len() {
            out.beam.clone_from(&record.beam);
        } else {
            beam_at_each(inp.deformation, &self.mid_stations, &mut out.beam)?;
        }
        let march = March {
            next: 0,
            upper: Marcher::new(fs, gamma, R_AIR),
            lower: Marcher::new(fs, gamma, R_AIR),
            prev_part: LowerPart::Forebody,
            reuse: recorded_here,
            reuse_upper: recorded_here,
            local: LocalStreams::default(),
            sums: Sums::default(),
            means: Means::default(),
            panels: 0,
            edges: 0,
        };
        self.march_and_finish(&ctx, &exit, march, out)
    }

    /// [`Aero::evaluate`] after the last evaluation into `out`, reusing what its inputs
    /// share with that one: with only the control-surface deflections changed, the whole
    /// fuselage part (the control surfaces are evaluated again); with the engine's exit state
    /// changed as well, the march up to the first aftbody station. The results have the bits of
    /// a full evaluation. Every input is compared: the plain ones by value, the deformation and
    /// the wall by their keys (a deformation or wall without a key is never reused), and a
    /// full evaluation is made when more differs.
    pub fn evaluate_after(&self, inp: &AeroInputs, out: &mut AeroOutputs) -> ModelResult<()> {
        let now = StageInputs::of(inp);
        out.keys_now.read(inp);
        let same_keys = out.stage_keys.admit(&out.keys_now);
        let (stage, march) = (out.fuselage_stage.take(), out.aftbody_march);
        match (stage.filter(|_| same_keys), march) {
            (Some(stage), _) if stage.inputs == now => {
                let (ctx, exit) = self.context(inp)?;
                self.finish(&ctx, &exit, &stage, out)?;
                out.fuselage_stage = Some(stage);
                Ok(())
            }
            (Some(stage), Some(march))
                if StageInputs {
                    engine_exit: now.engine_exit,
                    ..stage.inputs
                } == now =>
            {
                let (ctx, exit) = self.context(inp)?;
                out.panels.truncate(march.panels);
                out.edges.truncate(march.edges);
                self.march_and_finish(&ctx, &exit, march, out)
            }
            _ => self.evaluate(inp, out),
        }
    }

    /// Marches the fuselage from `march` to the tail, then the control surfaces and the totals;
    /// keeps the fuselage part in `out`.
    pub(super) fn march_and_finish(
        &self,
        ctx: &Ctx,
        exit: &FlowState,
        mut march: March,
        out: &mut AeroOutputs,
    ) -> ModelResult<()> {
        self.fuselage(ctx, exit, &mut march, out)?;
        let stage = FuselageStage {
            inputs: StageInputs::of(ctx.inp),
            sums: march.sums,
            means: march.means,
            local: march.local,
        };
        self.finish(ctx, exit, &stage, out)?;
        out.fuselage_stage = Some(stage);
        out.stage_keys.read(ctx.inp);
        Ok(())
    }
}
