//! One flat panel on the deformed outline and the steady, unsteady and viscous force on it.

use super::accumulators::PanelForce;
use super::friction::run_factor;
use super::piston::piston_pressure;
use super::{Aero, Ctx};
use crate::model::aero::options::PistonTheory;
use crate::model::deformation::{BeamDeformation, BeamPoint};
use crate::model::error::{require_finite, ModelError, ModelResult};
use crate::model::flow::FlowState;

/// One flat panel on the deformed outline.
#[derive(Debug, Clone, Copy)]
pub(super) struct Panel {
    pub s_m: f64,
    pub z_m: f64,
    /// Surface length (m).
    pub len_m: f64,
    /// Index of the fuselage panel (None on a control surface).
    pub index: Option<usize>,
    /// Downward inclination going aft (rad), and its (sin, cos).
    pub sigma: f64,
    pub sin_cos: (f64, f64),
    pub upper: bool,
    /// Deflection rate of the point (m/s, down).
    pub w_dot: f64,
    /// Running length from the leading edge at the panel's ends (m).
    pub run0_m: f64,
    pub run1_m: f64,
    /// [`super::friction::run_factor`] of the running lengths (m^(-1/5)).
    pub run_factor: f64,
}

/// What a fuselage panel keeps from evaluation to evaluation (the rigid geometry of its
/// station interval on one surface).
#[derive(Debug, Clone, Copy)]
pub(super) struct RigidPanel {
    /// Rigid depth (m) and downward inclination (rad) at the mid-station.
    pub rigid: (f64, f64),
    /// (sin, cos) of the rigid inclination.
    pub rigid_sin_cos: (f64, f64),
    /// Surface length (m).
    pub len_m: f64,
    /// Running lengths from the surface's leading edge at the ends (m) and their run factor.
    pub run: (f64, f64),
    pub run_factor: f64,
}

impl RigidPanel {
    /// Over the station interval of length `ds` with rigid (z, sigma) `rigid` and running
    /// lengths `run`.
    pub fn new(ds: f64, rigid: (f64, f64), run: (f64, f64)) -> RigidPanel {
        RigidPanel {
            rigid,
            rigid_sin_cos: rigid.1.sin_cos(),
            len_m: ds / rigid.1.cos(),
            run,
            run_factor: run_factor(run.0, run.1),
        }
    }
}

impl Panel {
    /// Fuselage panel `index` at mid-station `sm` of the rigid panel `r`, deformed by `beam`
    /// (`turn`: the turn by its slope, [`SlopeTurn::new`]`(beam.slope)`, shared by the upper
    /// and lower panel of the station). The skin is inextensible: the panel keeps its rigid
    /// length and turns by the beam slope.
    pub fn fuselage(
        upper: bool,
        index: usize,
        sm: f64,
        r: &RigidPanel,
        beam: &BeamPoint,
        turn: &SlopeTurn,
    ) -> Panel {
        Panel {
            index: Some(index),
            s_m: sm,
            z_m: r.rigid.0 + beam.w_m,
            len_m: r.len_m,
            sigma: r.rigid.1 + beam.slope,
            sin_cos: turn.apply(r.rigid_sin_cos, r.rigid.1),
            upper,
            w_dot: beam.w_dot_m_s,
            run0_m: r.run.0,
            run1_m: r.run.1,
            run_factor: r.run_factor,
        }
    }

    /// Outward normal (s, z), from `(sin, cos)` of the inclination `sigma`.
    pub fn normal(&self, (sn, cs): (f64, f64)) -> (f64, f64) {
        if self.upper {
            (sn, -cs)
        } else {
            (-sn, cs)
        }
    }

    /// Flow turning angle of the panel to the freestream (positive = compression).
    pub fn theta(&self, alpha: f64) -> f64 {
        surface_theta(self.upper, self.sigma, alpha)
    }
}

/// Flow turning angle (rad, positive = compression) to the freestream of a surface on the
/// `upper` or lower side inclined by `sigma` (rad, down going aft) at angle of attack `alpha`.
pub(super) fn surface_theta(upper: bool, sigma: f64, alpha: f64) -> f64 {
    if upper {
        -(sigma + alpha)
    } else {
        sigma + alpha
    }
}

impl Aero {
    /// Steady, unsteady and viscous force on one panel under the local steady state `st`.
    #[inline(always)]
    pub(super) fn panel_force(
        &self,
        ctx: &Ctx,
        p: &Panel,
        st: &FlowState,
    ) -> ModelResult<PanelForce> {
        let shear_x5 = if self.options.viscous {
            self.panel_shear_x5(ctx, p.upper, p.index, p.s_m, st)?
        } else {
            0.0
        };
        self.panel_force_sheared(ctx, p, st, shear_x5)
    }

    /// The wall shear times the running length to the 1/5 (Pa m^(1/5),
    /// [`crate::model::boundary_layer::WallShearLaw`]) on the panel of surface `upper` at
    /// station `s_m` (fuselage panel `index`, or a control surface) under `st`, at the panel's
    /// wall temperature.
    #[inline(always)]
    pub(super) fn panel_shear_x5(
        &self,
        ctx: &Ctx,
        upper: bool,
        index: Option<usize>,
        s_m: f64,
        st: &FlowState,
    ) -> ModelResult<f64> {
        let wall = ctx.inp.wall;
        let t_w = match index {
            Some(i) => wall.t_wall_panel_k(upper, i, s_m),
            None => wall.t_wall_k(upper, s_m),
        };
        self.shear.times_run_fifth(st, t_w)
    }

    /// [`Aero::panel_force`] with the panel's [`Aero::panel_shear_x5`] given (ignored when the
    /// model is inviscid).
    #[inline(always)]
    pub(super) fn panel_force_sheared(
        &self,
        ctx: &Ctx,
        p: &Panel,
        st: &FlowState,
        shear_x5: f64,
    ) -> ModelResult<PanelForce> {
        let inp = ctx.inp;
        let sin_cos = p.sin_cos;
        let (ns, nz) = p.normal(sin_cos);
        // steady: gauge pressure on the outward normal
        let dp_s = st.p_pa - inp.freestream.p_pa;
        let steady = (-dp_s * p.len_m * ns, -dp_s * p.len_m * nz);
        // unsteady: piston theory with the normal velocity of the moving surface
        let dp_u = match inp.piston {
            PistonTheory::Off => 0.0,
            order => {
                if st.mach < self.options.piston_min_local_mach {
                    return Err(ModelError::MachOutOfRange {
                        mach: st.mach,
                        min: self.options.piston_min_local_mach,
                        what: "piston theory (local Mach on a surface panel)",
                    });
                }
                let (v_s, v_z) = ctx.motion.point_velocity(p.s_m, p.z_m, p.w_dot);
                piston_pressure(order, st, v_s * ns + v_z * nz, self.options.gamma)
            }
        };
        let unsteady = (-dp_u * p.len_m * ns, -dp_u * p.len_m * nz);
        // viscous: mean wall shear over the panel (tau x^(1/5) times the panel's mean of
        // x^(-1/5)), along the surface in the flow direction (aft)
        let viscous = if self.options.viscous {
            let tau = shear_x5 * p.run_factor;
            let (sn, cs) = sin_cos;
            (tau * p.len_m * cs, tau * p.len_m * sn)
        } else {
            (0.0, 0.0)
        };
        Ok(PanelForce {
            steady,
            unsteady,
            viscous,
            p_total: st.p_pa + dp_u,
        })
    }
}

/// Largest turn `delta` (rad) for which [`SlopeTurn`] uses the series (beam slopes reach
/// a few hundredths of a radian): the first neglected terms, delta^11/11! against delta and
/// delta^12/12! against 1, are then below 2.6e-18 and 2.1e-21 relative (below round-off).
const SMALL_TURN_SERIES_MAX: f64 = 0.1;

/// A turn by the angle `delta` (rad), for (sin, cos) of `base + delta` from (sin, cos) of
/// `base` by the angle-sum formulas: sin and cos of `delta` by their Taylor series when
/// `|delta|` is at most [`SMALL_TURN_SERIES_MAX`] (a panel turned by the beam slope), computed
/// once for every panel that turns by it; the library's sin and cos of the sum otherwise.
#[derive(Debug, Clone, Copy)]
pub(super) struct SlopeTurn {
    delta: f64,
    /// (sin, cos) of `delta` by the series, None beyond the series limit (or NaN).
    series: Option<(f64, f64)>,
}

impl SlopeTurn {
    pub fn new(delta: f64) -> SlopeTurn {
        // NaN takes the direct form (and stays NaN).
        let series = (delta.abs() <= SMALL_TURN_SERIES_MAX).then(|| {
            let d2 = delta * delta;
            // sin d = d (1 - d^2/(2 3) (1 - d^2/(4 5) (1 - d^2/(6 7) (1 - d^2/(8 9))))), the
            // divisions by constants as multiplications by their reciprocals (no divisions)
            let sd = delta
                * (1.0
                    - d2 * (1.0 / 6.0)
                        * (1.0
                            - d2 * (1.0 / 20.0)
                                * (1.0 - d2 * (1.0 / 42.0) * (1.0 - d2 * (1.0 / 72.0)))));
            // cos d = 1 - d^2/2 (1 - d^2/(3 4) (1 - d^2/(5 6) (1 - d^2/(7 8) (1 - d^2/(9 10)))))
            let cd = 1.0
                - 0.5
                    * d2
                    * (1.0
                        - d2 * (1.0 / 12.0)
                            * (1.0
                                - d2 * (1.0 / 30.0)
                                    * (1.0 - d2 * (1.0 / 56.0) * (1.0 - d2 * (1.0 / 90.0)))));
            (sd, cd)
        });
        SlopeTurn { delta, series }
    }

    /// (sin, cos) of `base + delta` from `base_sin_cos` = (sin, cos) of `base`.
    pub fn apply(&self, base_sin_cos: (f64, f64), base: f64) -> (f64, f64) {
        match self.series {
            Some((sd, cd)) => {
                let (sb, cb) = base_sin_cos;
                (sb * cd + cb * sd, cb * cd - sb * sd)
            }
            None => (base + self.delta).sin_cos(),
        }
    }
}

/// The beam at station `s_m`, checked finite.
pub(super) fn beam_at(d: &dyn BeamDeformation, s_m: f64) -> ModelResult<BeamPoint> {
    let b = d.at(s_m);
    check_beam(&b)?;
    Ok(b)
}

/// The beam at each of `stations_m` into `out` ([`BeamDeformation::at_each`]), checked finite.
pub(super) fn beam_at_each(
    d: &dyn BeamDeformation,
    stations_m: &[f64],
    out: &mut Vec<BeamPoint>,
) -> ModelResult<()> {
    d.at_each(stations_m, out);
    // one test over all points in the usual case: a sum of finite values is finite unless it
    // overflows (then each point is checked, as for a value that is not finite)
    let sum = out.iter().fold(0.0, |acc, b| {
        acc + b.w_m + b.slope + b.w_dot_m_s + b.slope_dot
    });
    if sum.is_finite() {
        return Ok(());
    }
    out.iter().try_for_each(check_beam)
}

/// 0 when every value of `b` is finite, NaN otherwise (v * 0 is 0 for finite v, NaN for the
/// rest): one test for the usual case.
fn finite_probe(b: &BeamPoint) -> f64 {
    b.w_m * 0.0 + b.slope * 0.0 + b.w_dot_m_s * 0.0 + b.slope_dot * 0.0
}

fn check_beam(b: &BeamPoint) -> ModelResult<()> {
    if finite_probe(b) == 0.0 {
        return Ok(());
    }
    for (v, what) in [
        (b.w_m, "beam deflection"),
        (b.slope, "beam slope"),
        (b.w_dot_m_s, "beam deflection rate"),
        (b.slope_dot, "beam slope rate"),
    ] {
        require_finite(v, what)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series form agrees with the library's sin and cos of the sum to round-off
    /// (analytic: the neglected Taylor terms are below 3e-18 relative at the series limit), and
    /// beyond the limit it is the library's value.
    #[test]
    fn analytic_slope_turn_matches_the_sum() {
        let sin_cos_turned = |bsc, base, delta| SlopeTurn::new(delta).apply(bsc, base);
        // A few units in the last place of values of order one.
        const ROUND_OFF: f64 = 1e-15;
        for base in [-0.3, -0.05, 0.0, 0.0812, 0.4] {
            let bsc = f64::sin_cos(base);
            for delta in [
                -0.1, -0.03, -3e-3, -1e-6, 0.0, 2e-5, 7e-4, 0.0099, 0.06, 0.1,
            ] {
                let (s, c) = sin_cos_turned(bsc, base, delta);
                let (se, ce) = (base + delta).sin_cos();
                assert!((s - se).abs() < ROUND_OFF, "sin {base} {delta}");
                assert!((c - ce).abs() < ROUND_OFF, "cos {base} {delta}");
            }
            assert_eq!(sin_cos_turned(bsc, base, 0.2), (base + 0.2).sin_cos());
            let nan = sin_cos_turned(bsc, base, f64::NAN);
            assert!(nan.0.is_nan() && nan.1.is_nan());
        }
    }

    /// The beam read over many stations fails, naming the quantity, when any value is not
    /// finite (NaN or infinite, at the first station, in the middle or at the last), and not
    /// when the values are finite but their sum overflows.
    #[test]
    fn regress_beam_reads_reject_values_that_are_not_finite() {
        struct Table(Vec<BeamPoint>);
        impl BeamDeformation for Table {
            fn at(&self, s_m: f64) -> BeamPoint {
                self.0[s_m as usize]
            }
        }
        let stations: Vec<f64> = (0..8).map(f64::from).collect();
        let point = |v: f64| BeamPoint {
            w_m: v,
            slope: v,
            w_dot_m_s: v,
            slope_dot: v,
        };
        let mut out = Vec::new();
        let huge = Table(vec![point(1e308); 8]);
        beam_at_each(&huge, &stations, &mut out).expect("finite values pass");
        assert_eq!(out.len(), 8);
        for (k, bad, what) in [
            (0, f64::NAN, "beam deflection"),
            (4, f64::INFINITY, "beam deflection"),
            (7, f64::NEG_INFINITY, "beam deflection"),
        ] {
            let mut t = Table(vec![point(1e-3); 8]);
            t.0[k].w_m = bad;
            let e = beam_at_each(&t, &stations, &mut out).expect_err("not finite");
            assert!(e.to_string().contains(what), "{e}");
        }
        let mut t = Table(vec![point(1e-3); 8]);
        t.0[5].slope_dot = f64::NAN;
        let e = beam_at_each(&t, &stations, &mut out).expect_err("not finite");
        assert!(e.to_string().contains("beam slope rate"), "{e}");
    }
}
