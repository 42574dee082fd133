//! Unit tests of the aerodynamic evaluation: the shock angle from the pressure jump, and the
//! reusing evaluations against full ones to the bit.

use super::forebody::shock_angle_of_jump;
use super::*;
use crate::model::atmosphere::us76;
use crate::model::config::{parse, DEFAULT_VEHICLE_JSON};
use crate::model::deformation::Rigid;
use crate::model::deformation::{BeamDeformation, BeamPoint};
use crate::model::flow::ForebodyFlow;
use crate::model::gas::oblique_shock;

/// The shock angle recovered from the pressure jump is the oblique-shock solver's (NACA 1135
/// eqs. 128 and 139 are the same relation), to round-off, from a 0.1 deg to a 20 deg
/// deflection at Mach 3 to 10.
#[test]
fn analytic_shock_angle_of_jump_is_the_solvers() {
    const ROUND_OFF: f64 = 1e-12;
    for m1 in [3.0, 6.0, 8.0, 10.0] {
        for deg in [0.1, 2.0, 7.4, 20.0] {
            let s = oblique_shock::weak(m1, f64::to_radians(deg), 1.4).unwrap();
            let beta = shock_angle_of_jump(m1, s.p2_p1, 1.4);
            assert!((beta - s.beta_rad).abs() < ROUND_OFF, "M {m1}, {deg} deg");
        }
    }
}

/// A parabolic bend about mid-length, 1 cm at the ends of a 30 m beam: every panel turns.
struct Bent(f64);

impl BeamDeformation for Bent {
    fn at(&self, s_m: f64) -> BeamPoint {
        let c = 0.01 / (0.25 * self.0 * self.0);
        let x = s_m - 0.5 * self.0;
        BeamPoint {
            w_m: c * x * x,
            slope: 2.0 * c * x,
            ..BeamPoint::default()
        }
    }
    /// The length's bits: one bend per length.
    fn key(&self, key: &mut Vec<u64>) -> bool {
        key.clear();
        key.push(self.0.to_bits());
        true
    }
}

/// A deformation read through without its key.
struct Unkeyed<'a>(&'a dyn BeamDeformation);

impl BeamDeformation for Unkeyed<'_> {
    fn at(&self, s_m: f64) -> BeamPoint {
        self.0.at(s_m)
    }
}

/// Lift, drag and moment of `aero` at `alpha_rad` with the forebody march in `out` as the
/// caller left it (the forebody flow itself computed fresh).
fn forces(
    aero: &Aero,
    fs: &FlowState,
    alpha_rad: f64,
    beam: &dyn BeamDeformation,
    out: &mut AeroOutputs,
) -> [u64; 3] {
    forces_of(aero, fs, alpha_rad, beam, out, false)
}

/// [`forces`] by [`Aero::evaluate_recorded`] when `recorded`, by [`Aero::evaluate`]
/// otherwise.
fn forces_of(
    aero: &Aero,
    fs: &FlowState,
    alpha_rad: f64,
    beam: &dyn BeamDeformation,
    out: &mut AeroOutputs,
    recorded: bool,
) -> [u64; 3] {
    let fb = aero.forebody(fs, alpha_rad, beam).unwrap();
    let at = Point {
        fs,
        alpha_rad,
        forebody: &fb,
        elevator_rad: 0.0,
    };
    let how = if recorded { How::Recorded } else { How::Full };
    evaluated(aero, &at, beam, &aero.default_wall(), out, how)
}

/// The plain inputs of a test evaluation.
struct Point<'a> {
    fs: &'a FlowState,
    alpha_rad: f64,
    forebody: &'a ForebodyFlow,
    elevator_rad: f64,
}

/// Which entry point evaluates.
#[derive(Clone, Copy)]
enum How {
    Full,
    Recorded,
    After,
}

/// The bits of lift, drag and moment of `aero` at `at` with `beam` and `wall`, by `how`.
fn evaluated(
    aero: &Aero,
    at: &Point,
    beam: &dyn BeamDeformation,
    wall: &dyn WallTemperature,
    out: &mut AeroOutputs,
    how: How,
) -> [u64; 3] {
    let inp = AeroInputs {
        freestream: *at.fs,
        alpha_rad: at.alpha_rad,
        q_rad_s: 0.0,
        elevator_rad: at.elevator_rad,
        canard_rad: 0.0,
        cg_station_m: 0.5 * aero.geometry().length_m,
        deformation: beam,
        forebody: at.forebody,
        engine_exit: None,
        wall,
        piston: PistonTheory::Linear,
        piston_reference_m_s: None,
    };
    match how {
        How::Full => aero.evaluate(&inp, out),
        How::Recorded => aero.evaluate_recorded(&inp, out),
        How::After => aero.evaluate_after(&inp, out),
    }
    .unwrap();
    [out.lift_n_per_m, out.drag_n_per_m, out.moment_nm_per_m].map(f64::to_bits)
}

/// The recorded forebody march (lower forebody and the upper surface over its stations)
/// gives the bits of a fresh march when its inputs match, and a stale record (another
/// angle of attack, another bend) is not used (`regress_*`: the model's own fresh
/// evaluation). The beam is bent, so that every panel turns.
#[test]
fn regress_recorded_forebody_march_changes_no_bit() {
    let aero = Aero::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
    let fs = us76(25_000.0).unwrap().flow_at_mach(8.0);
    let (a, b) = (2f64.to_radians(), 3f64.to_radians());
    let bent = Bent(aero.geometry().length_m);
    let fresh = |alpha, beam: &dyn BeamDeformation| {
        forces(&aero, &fs, alpha, beam, &mut AeroOutputs::default())
    };
    let mut out = AeroOutputs::default();
    aero.forebody_recorded(&fs, a, &bent, &mut out.forebody_march)
        .unwrap();
    let record = &out.forebody_march;
    assert!(!record.panels.is_empty() && record.upper.len() == record.panels.len());
    assert_eq!(
        forces(&aero, &fs, a, &bent, &mut out),
        fresh(a, &bent),
        "matching"
    );
    assert_eq!(
        forces(&aero, &fs, b, &bent, &mut out),
        fresh(b, &bent),
        "alpha"
    );
    aero.forebody_recorded(&fs, a, &bent, &mut out.forebody_march)
        .unwrap();
    assert_eq!(
        forces(&aero, &fs, a, &Rigid, &mut out),
        fresh(a, &Rigid),
        "bend"
    );
}

/// The beam of the forebody record: after `forebody_recorded`, `evaluate_recorded` gives
/// the bits of a fresh evaluation; a record of another freestream is not used; a record of
/// another deformation (another key) is refused, and so is one of a deformation without a key
/// (the forces are then the fresh ones: before the keys, the panels kept the recorded bend).
#[test]
fn regress_recorded_beam_changes_no_bit() {
    let aero = Aero::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
    let (fs, other) = {
        let atm = us76(25_000.0).unwrap();
        (atm.flow_at_mach(8.0), atm.flow_at_mach(7.5))
    };
    let a = 2f64.to_radians();
    let bent = Bent(aero.geometry().length_m);
    let fresh = |fs: &FlowState, beam: &dyn BeamDeformation| {
        forces(&aero, fs, a, beam, &mut AeroOutputs::default())
    };
    let mut out = AeroOutputs::default();
    aero.forebody_recorded(&fs, a, &bent, &mut out.forebody_march)
        .unwrap();
    let recorded = forces_of(&aero, &fs, a, &bent, &mut out, true);
    assert_eq!(recorded, fresh(&fs, &bent), "matching");
    assert_ne!(fresh(&fs, &bent), fresh(&fs, &Rigid));
    aero.forebody_recorded(&fs, a, &bent, &mut out.forebody_march)
        .unwrap();
    let stale_key = forces_of(&aero, &fs, a, &Rigid, &mut out, true);
    assert_eq!(
        stale_key,
        fresh(&fs, &Rigid),
        "another deformation's record"
    );
    aero.forebody_recorded(&fs, a, &Unkeyed(&bent), &mut out.forebody_march)
        .unwrap();
    assert!(!out.forebody_march.keyed, "a deformation without a key");
    let unkeyed = forces_of(&aero, &fs, a, &Rigid, &mut out, true);
    assert_eq!(unkeyed, fresh(&fs, &Rigid), "a record without a key");
    aero.forebody_recorded(&other, a, &bent, &mut out.forebody_march)
        .unwrap();
    let stale = forces_of(&aero, &fs, a, &Rigid, &mut out, true);
    assert_eq!(stale, fresh(&fs, &Rigid), "another freestream");
}

/// `evaluate_after` reuses the fuselage stage only for the deformation and the wall it was
/// computed with: after an evaluation, one with only the elevator moved has the bits of a
/// fresh one (the reuse), and so have those with another wall (another key), another
/// deformation, or a deformation without a key (refused: `regress_*`, the model's own fresh
/// evaluation; before the keys, the stage of the old wall would have been taken).
#[test]
fn regress_evaluate_after_refuses_a_stale_wall_or_deformation() {
    let aero = Aero::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
    let fs = us76(25_000.0).unwrap().flow_at_mach(8.0);
    let a = 2f64.to_radians();
    let bent = Bent(aero.geometry().length_m);
    let fb = aero.forebody(&fs, a, &bent).unwrap();
    let eval = |beam: &dyn BeamDeformation,
                wall: &dyn WallTemperature,
                elevator_rad: f64,
                out: &mut AeroOutputs,
                after: bool| {
        let at = Point {
            fs: &fs,
            alpha_rad: a,
            forebody: &fb,
            elevator_rad,
        };
        evaluated(
            &aero,
            &at,
            beam,
            wall,
            out,
            if after { How::After } else { How::Full },
        )
    };
    let fresh = |beam: &dyn BeamDeformation, wall: &dyn WallTemperature, elevator_rad: f64| {
        eval(beam, wall, elevator_rad, &mut AeroOutputs::default(), false)
    };
    let (cool, hot) = (UniformWall(900.0), UniformWall(1400.0));
    assert_ne!(
        fresh(&bent, &cool, 0.1),
        fresh(&bent, &hot, 0.1),
        "the wall matters"
    );
    let mut out = AeroOutputs::default();
    eval(&bent, &cool, 0.0, &mut out, false);
    let cases: [(&dyn BeamDeformation, &UniformWall, f64, &str); 4] = [
        (&bent, &cool, 0.1, "the elevator moved"),
        (&bent, &hot, 0.1, "another wall"),
        (&Rigid, &hot, 0.1, "another deformation"),
        (&Unkeyed(&bent), &hot, 0.2, "a deformation without a key"),
    ];
    for (beam, wall, elevator, what) in cases {
        assert_eq!(
            eval(beam, wall, elevator, &mut out, true),
            fresh(beam, wall, elevator),
            "{what}"
        );
    }
}
