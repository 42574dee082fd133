//! Aerodynamic forces and moments of the flexible vehicle from gas dynamics over its deformed
//! outline, at every evaluation: no coefficient tables.
//!
//! * **Steady pressures** by shock-expansion theory on each surface, panel by panel: each panel's
//!   inclination is its rigid inclination plus the beam slope at its mid-station; the leading panel
//!   turns the freestream by a weak oblique shock or a Prandtl-Meyer expansion depending on the
//!   local flow angle, and each further panel turns the flow again (weak shock or expansion).
//!   Surfaces: the upper surface (nose to tail), the lower forebody (nose to inlet), the nacelle
//!   underside (a flat plate on the beam), the aftbody ramp (plume law, see [`waves::plume`]), the
//!   elevator and the optional canard (flat plates hinged at mid-chord, [`control_surface`]).
//! * **Flow regions** (`aero.nacelle_inflow`, `aero.control_surface_inflow`). The nacelle
//!   underside starts from the lower-forebody flow turned around the cowl lip when the bow shock
//!   passes outside the lip (Mach 8, alpha 1.5 deg: shock at 13.1 deg, lip at 11.7 deg from the
//!   nose), from the freestream only when it passes inside. The elevator's lower face is reached
//!   by the flow under the nacelle (it lies in that shock layer: at Mach 8 the bow shock passes
//!   about 17 ft below the reference line at the hinge station, the plate spans 8-11 ft); its upper
//!   face by the same flow while the whole plate is below the shear layer (idealised as the
//!   nacelle underside's extension), by the plume at its leading-edge station once the leading
//!   edge rises above it ([`ElevatorRegime`]). The canard's faces are reached by the upper- and
//!   lower-surface flows at its hinge station. `"freestream"` restores the first version's
//!   plates in the freestream.
//! * **The aftbody** sees the nozzle exit state `engine_exit`. When it is `None` (no scramjet or
//!   engine off) the duct is taken as flow-through: the exit state equals the inlet state of the
//!   forebody flow (`forebody.at_inlet`), which the plume law then relaxes to p_inf at the tail.
//! * **Unsteady pressures** by piston theory ([`piston`]), dp = rho_i a_i v_n (Bolender 2009, eq. 15)
//!   or the third-order form of Rigid-elastic coupling study, eq. 1, with the local (steady, post-wave) state of each
//!   panel. v_n ([`PistonVelocity`]) is the surface's normal velocity from the pitch rate about
//!   the cg and the elastic deflection rate, and, in the papers' form, the vehicle's perturbation
//!   velocity from the reference (trim) flight condition as well. The elevator rotation rate is
//!   not included.
//! * **Viscous forces** by [`crate::model::boundary_layer`] on every wetted panel (turbulent from
//!   each surface's leading edge), averaged over the panel with the x^(-1/5) law ([`friction`]).
//! * **Not here**: the inlet turning force and all internal (duct) forces are the scramjet's,
//!   which owns the captured mass flow. Pressures are integrated as p - p_inf: exact for the closed
//!   outline, and equivalent to closing the inlet and exit planes at p_inf, so the engine's thrust
//!   must be referred to p_inf as well.
//!
//! Moments are about the cg (nose-up positive) from each panel's actual point of action (its
//! midpoint on the deformed outline; a uniform pressure on a flat panel acts there exactly).
//!
//! Over 500 lines: the evaluation in the fixed order of the flow regions (forebody, engine,
//! aftbody, plume, surfaces) reads best in one place; its parts live in the submodules.

mod accumulators;
pub mod control_surface;
mod evaluation;
mod forebody;
pub mod friction;
pub mod geometry;
mod io;
mod march;
pub mod options;
mod panel;
pub mod piston;
pub mod waves;
use crate::model::boundary_layer::{BoundaryLayerProps, WallShearLaw};
use crate::model::config::section;
use crate::model::constants::R_AIR;
use crate::model::error::{require_finite, ModelError, ModelResult};
use crate::model::flow::FlowState;
use accumulators::{Means, Sums};
use control_surface::FaceMeans;
pub use control_surface::{ElevatorRegime, Stream};
pub use geometry::{Geometry, GeometryConfig, LowerPart, Plate};
pub use options::{AeroOptions, ControlSurfaceInflow, NacelleInflow, PistonTheory, PistonVelocity};
use panel::{beam_at, Panel, RigidPanel, SlopeTurn};
pub use piston::{body_velocity, piston_pressure, RigidMotion};
use waves::plume;

use evaluation::FuselageStage;
pub use forebody::ForebodyMarch;
pub use io::{
    AeroInputs, AeroOutputs, ForceSplit, PanelLoad, RegionPressures, SurfaceEdge, UniformWall,
    WallTemperature,
};
use march::March;

/// Geometry and options of the aerodynamic model.
#[derive(Debug, Clone)]
pub struct Aero {
    geometry: Geometry,
    options: AeroOptions,
    /// The station intervals between the breaks shared by the upper and the lower surface,
    /// nose to tail, with their rigid panels.
    stations: Vec<StationInterval>,
    /// Their mid-stations (m), nose to tail.
    mid_stations: Vec<f64>,
    /// [`friction::run_factor`] of each chordwise panel of the elevator and of the canard
    /// (geometry only, computed once).
    elevator_runs: Vec<f64>,
    canard_runs: Vec<f64>,
    bl: BoundaryLayerProps,
    /// The panels' skin-friction law (from `bl`).
    shear: WallShearLaw,
}

/// One station interval of the fuselage ([`intervals`]): its ends and mid-station (m), its
/// rigid upper and lower panels and the lower part it lies in.
#[derive(Debug, Clone, Copy)]
struct StationInterval {
    s0: f64,
    s1: f64,
    sm: f64,
    upper: RigidPanel,
    lower: RigidPanel,
    part: LowerPart,
}

/// Per-evaluation constants.
struct Ctx<'a> {
    inp: &'a AeroInputs<'a>,
    cg: (f64, f64),
    motion: RigidMotion,
}

/// The streams met during the march over the fuselage that feed the control surfaces.
#[derive(Debug, Clone, Copy, Default)]
struct LocalStreams {
    /// Under the nacelle at its end, lower-face convention.
    under_nacelle: Option<Stream>,
    /// Lower and upper surface flows at the canard's hinge station.
    canard: Option<[Stream; 2]>,
}

impl Aero {
    /// Builds the model from the `"geometry"` and `"aero"` sections of a vehicle configuration.
    pub fn from_config(doc: &serde_json::Value) -> ModelResult<Aero> {
        let g: GeometryConfig = section(doc, "geometry")?;
        let a: AeroOptions = section(doc, "aero")?;
        Self::new(Geometry::from_config(&g)?, a.validated()?)
    }

    /// Builds the model from converted geometry and options.
    pub fn new(geometry: Geometry, options: AeroOptions) -> ModelResult<Aero> {
        let mut breaks = Vec::new();
        let sections = [
            (0.0, geometry.forebody_m, options.panels_forebody),
            (
                geometry.forebody_m,
                geometry.exit_station_m(),
                options.panels_engine,
            ),
            (
                geometry.exit_station_m(),
                geometry.length_m,
                options.panels_aftbody,
            ),
        ];
        breaks.push(0.0);
        for (a, b, n) in sections {
            for k in 1..=n {
                breaks.push(a + (b - a) * k as f64 / n as f64);
            }
        }
        let bl = BoundaryLayerProps {
            prandtl: options.prandtl,
            gamma: options.gamma,
            r_gas: R_AIR,
        };
        let g = &geometry;
        let exit_s = g.exit_station_m();
        let stations: Vec<StationInterval> = intervals(&breaks)
            .map(|(s0, s1, sm)| {
                let ds = s1 - s0;
                let part = g.lower_part(sm);
                let run = match part {
                    LowerPart::Forebody => (s0, s1),
                    LowerPart::Nacelle => (s0 - g.forebody_m, s1 - g.forebody_m),
                    LowerPart::Aftbody => (s0 - exit_s, s1 - exit_s),
                };
                StationInterval {
                    s0,
                    s1,
                    sm,
                    upper: RigidPanel::new(ds, g.upper(sm), (s0, s1)),
                    lower: RigidPanel::new(ds, g.lower(sm), run),
                    part,
                }
            })
            .collect();
        let n = options.panels_control_surface;
        let elevator_runs = control_surface::run_factors(&geometry.elevator, n);
        let canard_runs = geometry
            .canard
            .map_or_else(Vec::new, |c| control_surface::run_factors(&c, n));
        let mid_stations = stations.iter().map(|st| st.sm).collect();
        Ok(Aero {
            geometry,
            options,
            stations,
            mid_stations,
            elevator_runs,
            canard_runs,
            bl,
            shear: WallShearLaw::new(&bl),
        })
    }

    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// The mid-stations (m) of the fuselage panels, nose to tail (one upper and one lower panel
    /// at each).
    pub fn panel_stations(&self) -> impl Iterator<Item = f64> + '_ {
        self.mid_stations.iter().copied()
    }

    /// The fixed stations (m) at which every evaluation reads the beam: the panels'
    /// mid-stations, the cowl lip and the control-surface hinges (for
    /// [`crate::model::structure::Structure::tabulate_stations`]; the panels' loads reach the
    /// modes through [`Aero::panel_load_layout`]).
    pub fn beam_stations(&self) -> Vec<f64> {
        let g = &self.geometry;
        let mut s = vec![g.forebody_m, g.elevator.hinge_s_m];
        s.extend(g.canard.map(|c| c.hinge_s_m));
        s.extend_from_slice(&self.mid_stations);
        s
    }

    /// The (mid-station, length) (m) of each panel load of [`AeroOutputs::panels`], in its
    /// order (for [`crate::model::structure::Structure::tabulate_panels`]).
    pub fn panel_load_layout(&self) -> Vec<(f64, f64)> {
        self.stations
            .iter()
            .map(|st| (st.sm, st.s1 - st.s0))
            .collect()
    }

    pub fn options(&self) -> &AeroOptions {
        &self.options
    }

    /// Gas properties of the boundary layer (for the thermal model's heat flux, so that both use
    /// the same Prandtl number and gas).
    pub fn boundary_layer_props(&self) -> BoundaryLayerProps {
        self.bl
    }

    /// The default wall (the configured temperature, 2500 degR as Bolender 2009 assumes).
    pub fn default_wall(&self) -> UniformWall {
        UniformWall(self.options.default_wall_k)
    }

    /// The inputs checked, the per-evaluation constants and the aftbody's exit state.
    fn context<'a>(&self, inp: &'a AeroInputs<'a>) -> ModelResult<(Ctx<'a>, FlowState)> {
        check_freestream(&inp.freestream)?;
        for (v, what) in [
            (inp.alpha_rad, "angle of attack"),
            (inp.q_rad_s, "pitch rate"),
            (inp.elevator_rad, "elevator deflection"),
            (inp.canard_rad, "canard deflection"),
            (inp.cg_station_m, "cg station"),
        ] {
            require_finite(v, what)?;
        }
        let g = &self.geometry;
        if !(inp.cg_station_m > 0.0 && inp.cg_station_m < g.length_m) {
            return Err(ModelError::InvalidInput(format!(
                "cg station {} m is off the body (0, {}) m",
                inp.cg_station_m, g.length_m
            )));
        }
        let exit = match inp.engine_exit {
            Some(e) => {
                check_state(&e, "engine exit")?;
                e
            }
            None => inp.forebody.at_inlet,
        };
        let current = body_velocity(inp.freestream.v_m_s, inp.alpha_rad);
        let reference = match inp.piston_reference_m_s {
            Some(r) => {
                require_finite(r.0, "piston-theory reference velocity")?;
                require_finite(r.1, "piston-theory reference velocity")?;
                r
            }
            None => current,
        };
        let cg = (inp.cg_station_m, g.cg_z_m);
        let ctx = Ctx {
            inp,
            cg,
            motion: RigidMotion {
                velocity: self.options.piston_velocity,
                q_rad_s: inp.q_rad_s,
                cg_m: cg,
                perturbation_m_s: (current.0 - reference.0, current.1 - reference.1),
            },
        };
        Ok((ctx, exit))
    }

    /// The control surfaces on top of the fuselage part `stage`, and the totals.
    fn finish(
        &self,
        ctx: &Ctx,
        exit: &FlowState,
        stage: &FuselageStage,
        out: &mut AeroOutputs,
    ) -> ModelResult<()> {
        let FuselageStage {
            mut sums,
            mut means,
            local,
            ..
        } = *stage;
        self.control_surfaces(ctx, exit, &local, &mut sums, &mut means, out)?;
        let alpha = ctx.inp.alpha_rad;
        out.steady = sums.steady.wind(alpha);
        out.unsteady = sums.unsteady.wind(alpha);
        out.viscous = sums.viscous.wind(alpha);
        let total = sums.total();
        out.x_body_n_per_m = total.fx;
        out.z_body_n_per_m = total.fz;
        out.lift_n_per_m =
            out.steady.lift_n_per_m + out.unsteady.lift_n_per_m + out.viscous.lift_n_per_m;
        out.drag_n_per_m =
            out.steady.drag_n_per_m + out.unsteady.drag_n_per_m + out.viscous.drag_n_per_m;
        out.moment_nm_per_m =
            out.steady.moment_nm_per_m + out.unsteady.moment_nm_per_m + out.viscous.moment_nm_per_m;
        out.regions = means.get();
        Ok(())
    }

    /// Marches the upper and lower fuselage surfaces from `m` to the tail, adding their forces,
    /// pressures, beam loads and boundary-layer edges, and the streams that reach the control
    /// surfaces; keeps the march at the first aftbody station in `out` (the beam in `out.beam`).
    ///
    /// Two passes: the march (two chains of turns, each waiting for the one before it) records
    /// the steady states of each station, then the panel forces, which depend on nothing but
    /// their own station, are added in the order of the stations. Apart, the forces' long
    /// chains (the friction law's fifth root) of neighbouring panels overlap in the processor.
    fn fuselage(
        &self,
        ctx: &Ctx,
        exit: &FlowState,
        m: &mut March,
        out: &mut AeroOutputs,
    ) -> ModelResult<()> {
        let first = m.next;
        self.march_states(ctx, exit, m, out)?;
        self.fuselage_shear(ctx, first, out)?;
        let g = &self.geometry;
        for (i, st) in self.stations.iter().enumerate().skip(first) {
            if let Some(cp) = out.aftbody_march.as_mut().filter(|cp| cp.next == i) {
                cp.sums = m.sums;
                cp.means = m.means;
                cp.panels = out.panels.len();
                cp.edges = out.edges.len();
            }
            let (sums, means) = (&mut m.sums, &mut m.means);
            let [upper_state, lower_state] = out.marched[i];
            let ds = st.s1 - st.s0;
            let beam = out.beam[i];
            let turn = SlopeTurn::new(beam.slope);
            // upper surface, from the nose
            let pu = Panel::fuselage(true, i, st.sm, &st.upper, &beam, &turn);
            let fu = self.panel_force_sheared(ctx, &pu, &upper_state, out.shear_x5[2 * i])?;
            sums.add(&fu, (pu.s_m, pu.z_m), ctx.cg);
            if st.sm < g.forebody_m {
                means.upper_fore.add(fu.p_total, pu.len_m);
            } else {
                means.upper_aft.add(fu.p_total, pu.len_m);
            }
            push_edge(&mut out.edges, &pu, &upper_state, fu.p_total);
            // lower surface
            let mean = match st.part {
                LowerPart::Forebody => &mut means.lower_fore,
                LowerPart::Nacelle => &mut means.nacelle,
                LowerPart::Aftbody => &mut means.aftbody,
            };
            let pl = Panel::fuselage(false, i, st.sm, &st.lower, &beam, &turn);
            let fl = self.panel_force_sheared(ctx, &pl, &lower_state, out.shear_x5[2 * i + 1])?;
            sums.add(&fl, (pl.s_m, pl.z_m), ctx.cg);
            mean.add(fl.p_total, pl.len_m);
            push_edge(&mut out.edges, &pl, &lower_state, fl.p_total);
            out.panels.push(PanelLoad {
                s_m: st.sm,
                ds_m: ds,
                fz_n_per_m: (fu.fz() + fl.fz()) / ds,
            });
        }
        Ok(())
    }

    /// The friction law of each fuselage panel from station `first` on (upper, lower) into
    /// `out.shear_x5`, from the recorded states: in a loop of its own the panels' fifth roots,
    /// each a chain of dependent multiplications, run side by side.
    fn fuselage_shear(&self, ctx: &Ctx, first: usize, out: &mut AeroOutputs) -> ModelResult<()> {
        out.shear_x5.truncate(2 * first);
        if !self.options.viscous {
            out.shear_x5.resize(2 * out.marched.len(), 0.0);
            return Ok(());
        }
        let mids = self.mid_stations.iter().zip(&out.marched).enumerate();
        for (i, (&sm, [upper_state, lower_state])) in mids.skip(first) {
            let upper = self.panel_shear_x5(ctx, true, Some(i), sm, upper_state)?;
            let lower = self.panel_shear_x5(ctx, false, Some(i), sm, lower_state)?;
            out.shear_x5.extend([upper, lower]);
        }
        Ok(())
    }

    /// Elevator and canard, each face reached by its stream (see the module doc).
    fn control_surfaces(
        &self,
        ctx: &Ctx,
        exit: &FlowState,
        local: &LocalStreams,
        sums: &mut Sums,
        means: &mut Means,
        out: &mut AeroOutputs,
    ) -> ModelResult<()> {
        let inp = ctx.inp;
        let g = &self.geometry;
        let freestream = Stream {
            state: inp.freestream,
            theta_rad: 0.0,
        };
        let elevator = g.elevator;
        let elevator_beam = beam_at(inp.deformation, elevator.hinge_s_m)?;
        let (le_s, le_z) = Aero::leading_edge(&elevator, &elevator_beam, inp.elevator_rad);
        let shear_z = g.z_inlet_m()
            + g.inlet_height_m
            + beam_at(inp.deformation, le_s.clamp(0.0, g.length_m))?.w_m;
        let (regime, faces) = match (self.options.control_surface_inflow, local.under_nacelle) {
            (ControlSurfaceInflow::Local, Some(under)) => {
                if le_z < shear_z {
                    let x = (le_s - g.exit_station_m()).clamp(0.0, g.aftbody_m);
                    let jet = plume(
                        exit,
                        inp.freestream.p_pa,
                        x,
                        g.aftbody_m,
                        self.options.gamma,
                        R_AIR,
                    );
                    let plume_stream = Stream {
                        state: jet,
                        theta_rad: under.theta_rad,
                    };
                    (
                        ElevatorRegime::UpperFaceInPlume,
                        [under, plume_stream.flipped()],
                    )
                } else {
                    (ElevatorRegime::UnderNacelle, [under, under.flipped()])
                }
            }
            _ => (ElevatorRegime::Freestream, [freestream, freestream]),
        };
        out.elevator_regime = regime;
        out.elevator_leading_edge_z_m = le_z;
        out.shear_layer_z_m = shear_z;
        out.elevator_fz_n = self.plate(
            ctx,
            &elevator,
            &self.elevator_runs,
            &elevator_beam,
            inp.elevator_rad,
            faces,
            sums,
            FaceMeans {
                lower: &mut means.elev_lower,
                upper: &mut means.elev_upper,
            },
        )?;
        out.elevator_station_m = elevator.hinge_s_m;
        match &g.canard {
            Some(c) => {
                let faces = match (self.options.control_surface_inflow, local.canard) {
                    (ControlSurfaceInflow::Local, Some(f)) => f,
                    _ => [freestream, freestream],
                };
                out.canard_fz_n = self.plate(
                    ctx,
                    c,
                    &self.canard_runs,
                    &beam_at(inp.deformation, c.hinge_s_m)?,
                    inp.canard_rad,
                    faces,
                    sums,
                    FaceMeans {
                        lower: &mut means.can_lower,
                        upper: &mut means.can_upper,
                    },
                )?;
                out.canard_station_m = c.hinge_s_m;
            }
            None => {
                out.canard_fz_n = 0.0;
                out.canard_station_m = 0.0;
            }
        }
        Ok(())
    }
}

/// Each station interval between `breaks` (m): its ends and its mid-station. The one place the
/// mid-stations are computed: the tables of the beam and of the wall temperatures are looked
/// up by them to the bit.
fn intervals(breaks: &[f64]) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
    breaks.windows(2).map(|w| (w[0], w[1], 0.5 * (w[0] + w[1])))
}

fn push_edge(edges: &mut Vec<SurfaceEdge>, p: &Panel, st: &FlowState, p_total: f64) {
    edges.push(SurfaceEdge {
        upper: p.upper,
        s_m: p.s_m,
        run_length_m: 0.5 * (p.run0_m + p.run1_m),
        edge: *st,
        p_pa: p_total,
    });
}

fn check_state(s: &FlowState, what: &str) -> ModelResult<()> {
    for v in [s.p_pa, s.t_k, s.rho_kg_m3, s.mach, s.a_m_s, s.v_m_s] {
        require_finite(v, what)?;
    }
    if !(s.p_pa > 0.0 && s.t_k > 0.0 && s.rho_kg_m3 > 0.0 && s.a_m_s > 0.0 && s.mach >= 0.0) {
        return Err(ModelError::InvalidInput(format!(
            "{what} state is not physical: {s:?}"
        )));
    }
    Ok(())
}

fn check_freestream(s: &FlowState) -> ModelResult<()> {
    check_state(s, "freestream")?;
    if s.mach <= 1.0 {
        return Err(ModelError::MachOutOfRange {
            mach: s.mach,
            min: 1.0,
            what: "shock-expansion aerodynamics",
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests;
