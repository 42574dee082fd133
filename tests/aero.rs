//! Aerodynamics of the generic vehicle: consistency checks, the nominal condition, and the
//! damping that piston theory must produce.
//!
//! Over 500 lines: one test file per subsystem (DESIGN.md), each test with its source.

#[path = "support/published.rs"]
mod published;

use serde_json::{json, Value};
use HypersonicVehicle::model::aero::{
    Aero, AeroInputs, AeroOutputs, ElevatorRegime, LowerPart, PistonTheory,
};
use HypersonicVehicle::model::atmosphere::us76;
use HypersonicVehicle::model::config::{parse, DEFAULT_VEHICLE_JSON};
use HypersonicVehicle::model::constants::{KG_PER_SLUG, M_PER_FT};
use HypersonicVehicle::model::deformation::{BeamDeformation, BeamPoint, Rigid};
use HypersonicVehicle::model::error::ModelError;
use HypersonicVehicle::model::flow::FlowState;
use HypersonicVehicle::model::gas::isentropic::pressure_ratio_between;
use HypersonicVehicle::model::gas::oblique_shock;
use HypersonicVehicle::model::gas::prandtl_meyer::expand;

fn default_doc() -> Value {
    parse(DEFAULT_VEHICLE_JSON).unwrap()
}

fn default_aero() -> Aero {
    Aero::from_config(&default_doc()).unwrap()
}

/// Mach 8 at 85 000 ft in US76 air (the nominal condition of Doman 2007 and Bolender 2009).
fn nominal_freestream() -> FlowState {
    us76(85_000.0 * M_PER_FT).unwrap().flow_at_mach(8.0)
}

const CG_M: f64 = 55.0 * M_PER_FT;

#[derive(Clone, Copy)]
struct Case {
    alpha: f64,
    q: f64,
    elevator: f64,
    cg: f64,
    piston: PistonTheory,
}

impl Case {
    fn at(alpha_deg: f64) -> Case {
        Case {
            alpha: alpha_deg.to_radians(),
            q: 0.0,
            elevator: 0.0,
            cg: CG_M,
            piston: PistonTheory::Linear,
        }
    }
}

fn try_eval(
    aero: &Aero,
    fs: FlowState,
    c: &Case,
    d: &dyn BeamDeformation,
) -> Result<AeroOutputs, ModelError> {
    let fb = aero.forebody(&fs, c.alpha, d)?;
    let wall = aero.default_wall();
    let inp = AeroInputs {
        freestream: fs,
        alpha_rad: c.alpha,
        q_rad_s: c.q,
        elevator_rad: c.elevator,
        canard_rad: 0.0,
        cg_station_m: c.cg,
        deformation: d,
        forebody: &fb,
        engine_exit: None,
        wall: &wall,
        piston: c.piston,
        piston_reference_m_s: None,
    };
    let mut out = AeroOutputs::default();
    aero.evaluate(&inp, &mut out)?;
    Ok(out)
}

fn eval(aero: &Aero, fs: FlowState, c: &Case, d: &dyn BeamDeformation) -> AeroOutputs {
    try_eval(aero, fs, c, d).unwrap()
}

/// The vehicle flattened to a zero-thickness plate: all surface angles 0, no inlet height, the
/// elevator on the reference line.
fn flat_plate_aero() -> Aero {
    let mut doc = default_doc();
    let g = doc.get_mut("geometry").unwrap();
    g["upper_forebody_angle_deg"] = json!(0.0);
    g["lower_forebody_angle_deg"] = json!(0.0);
    g["aftbody_ramp_angle_deg"] = json!(0.0);
    g["inlet_height_ft"] = json!(0.0);
    g["elevator"]["hinge_z_ft"] = json!(0.0);
    Aero::from_config(&doc).unwrap()
}

/// A zero-thickness flat plate (all surface angles 0, no inlet height, elevator on the reference
/// line) at zero incidence carries no lift and no moment; only skin-friction drag.
#[test]
fn analytic_flat_plate_zero_incidence_no_lift() {
    let aero = flat_plate_aero();
    let fs = nominal_freestream();
    let o = eval(&aero, fs, &Case::at(0.0), &Rigid);
    // scale: dynamic pressure on the whole length; rounding only
    let scale = fs.dynamic_pressure_pa() * aero.geometry().length_m;
    const ROUNDING_TOL: f64 = 1e-12;
    assert!(
        o.lift_n_per_m.abs() < ROUNDING_TOL * scale,
        "lift {}",
        o.lift_n_per_m
    );
    assert!(o.moment_nm_per_m.abs() < ROUNDING_TOL * scale * aero.geometry().length_m);
    assert!(o.steady.drag_n_per_m.abs() < ROUNDING_TOL * scale);
    assert!(o.viscous.drag_n_per_m > 0.0);
    for p in &o.panels {
        assert!(p.fz_n_per_m.abs() < ROUNDING_TOL * fs.dynamic_pressure_pa());
    }
}

/// Lift, drag and moment are continuous, with a continuous slope, as a surface crosses from
/// compression to expansion: the upper surface at alpha = tau_1U = 3 deg, the nacelle underside and
/// the elevator at alpha = 0 (elevator at 0). Shock and expansion agree to second order in the
/// turn (Busemann), so the one-sided derivatives at the crossing must agree. They are estimated
/// to O(h^2) by one-sided three-point formulas from each side.
#[test]
fn analytic_forces_smooth_across_compression_expansion() {
    const H_RAD: f64 = 1e-4;
    // O(h^2) truncation of the one-sided formulas relative to the slope, with margin
    const SLOPE_TOL: f64 = 1e-4;
    let aero = default_aero();
    let fs = nominal_freestream();
    for &a0 in &[3.0_f64, 0.0] {
        let f = |k: f64| {
            let mut c = Case::at(a0);
            c.alpha += k * H_RAD;
            let o = eval(&aero, fs, &c, &Rigid);
            [o.lift_n_per_m, o.drag_n_per_m, o.moment_nm_per_m]
        };
        let (m2, m1, z, p1, p2) = (f(-2.0), f(-1.0), f(0.0), f(1.0), f(2.0));
        for k in 0..3 {
            let left = (3.0 * z[k] - 4.0 * m1[k] + m2[k]) / (2.0 * H_RAD);
            let right = (-3.0 * z[k] + 4.0 * p1[k] - p2[k]) / (2.0 * H_RAD);
            // (a jump of the value at the crossing would show as a slope difference ~ jump / h)
            assert!(
                (left - right).abs() < SLOPE_TOL * left.abs().max(right.abs()),
                "alpha {a0}, component {k}: left {left} right {right}"
            );
        }
    }
}

/// Moment transfer: moving the moment reference (the cg) aft by d changes the moment by
/// -d Z_body... precisely M_b = M_a + (s_a - s_b) Z_body (Z down, nose-up moments), with the pitch
/// rate zero so that the piston velocities do not depend on the reference point.
#[test]
fn analytic_moment_transfer_between_reference_points() {
    const ROUNDING_TOL: f64 = 1e-10;
    let aero = default_aero();
    let fs = nominal_freestream();
    let mut a = Case::at(2.0);
    a.elevator = 5.0_f64.to_radians();
    let mut b = a;
    b.cg = CG_M + 3.0;
    let oa = eval(&aero, fs, &a, &Rigid);
    let ob = eval(&aero, fs, &b, &Rigid);
    let expected = oa.moment_nm_per_m + (a.cg - b.cg) * oa.z_body_n_per_m;
    assert!(
        (ob.moment_nm_per_m - expected).abs()
            < ROUNDING_TOL * oa.z_body_n_per_m.abs() * aero.geometry().length_m
    );
    assert_eq!(oa.lift_n_per_m, ob.lift_n_per_m);
}

/// At Mach 8, 85 000 ft, rigid, at the published trim of the control-oriented model (alpha =
/// 1.5153 deg, elevator 11.4635 deg; Parker et al. 2007) the lift is of the order of the weight,
/// 300 slug/ft x 31.887 ft/s^2 (g at 85 kft, Parker et al. 2007) = 9566 lbf/ft = 139.6 kN/m.
/// Tolerance 30 %: the published trim also has the thrust's lift component and a different
/// elevator and pressure model; this checks the order, not the trim.
#[test]
fn ref_nominal_lift_supports_weight() {
    const ORDER_TOL: f64 = 0.3;
    let aero = default_aero();
    let mut c = Case::at(published::ALPHA_DEG);
    c.elevator = published::ELEVATOR_DEG.to_radians();
    let o = eval(&aero, nominal_freestream(), &c, &Rigid);
    let weight = 300.0 * KG_PER_SLUG / M_PER_FT * 31.887 * M_PER_FT;
    let ratio = o.lift_n_per_m / weight;
    println!(
        "L = {:.1} N/m, W = {weight:.1} N/m, L/W = {ratio:.4}, D = {:.1} N/m, M = {:.1} N m/m",
        o.lift_n_per_m, o.drag_n_per_m, o.moment_nm_per_m
    );
    assert!((ratio - 1.0).abs() < ORDER_TOL, "L/W = {ratio}");
    assert!(
        o.drag_n_per_m > 0.0
            && o.lift_n_per_m / o.drag_n_per_m > 2.0
            && o.lift_n_per_m / o.drag_n_per_m < 10.0
    );
}

/// Reference length and area for coefficients: the vehicle length (per unit span).
fn coefficient_scale(aero: &Aero, fs: &FlowState) -> (f64, f64) {
    let c = aero.geometry().length_m;
    (fs.dynamic_pressure_pa() * c * c, c)
}

/// Piston theory gives a negative pitch-damping derivative C_mq = dC_m / d(q c / 2V) at Mach 8,
/// 85 000 ft (central difference in q; C_m on q_bar c^2 with c = L = 100 ft). With piston
/// theory off the moment does not depend on q at all.
#[test]
fn analytic_pitch_damping_cmq_negative() {
    const DQ: f64 = 0.01; // rad/s; linear piston theory is exactly linear in q
    let aero = default_aero();
    let fs = nominal_freestream();
    let m = |q: f64, piston| {
        let mut c = Case::at(published::ALPHA_DEG);
        c.q = q;
        c.piston = piston;
        eval(&aero, fs, &c, &Rigid).moment_nm_per_m
    };
    let (qc2, c) = coefficient_scale(&aero, &fs);
    let dm_dq = (m(DQ, PistonTheory::Linear) - m(-DQ, PistonTheory::Linear)) / (2.0 * DQ);
    let cmq = dm_dq / qc2 * 2.0 * fs.v_m_s / c;
    println!("C_mq = {cmq:.4} (dM/dq = {dm_dq:.4e} N m s/m)");
    assert!(cmq < 0.0);
    let third = (m(DQ, PistonTheory::ThirdOrder) - m(-DQ, PistonTheory::ThirdOrder)) / (2.0 * DQ);
    // the third-order terms are O(v_n/a) ~ 1e-3 at this rate
    assert!(
        (third / dm_dq - 1.0).abs() < 1e-2,
        "third-order {third} vs linear {dm_dq}"
    );
    assert_eq!(m(DQ, PistonTheory::Off), m(-DQ, PistonTheory::Off));
}

/// Free-free first bending shape phi(s) (Euler-Bernoulli, beta L = 4.7300408), for the test.
struct FirstBending {
    length: f64,
    eta_dot: f64,
}

impl FirstBending {
    const BETA_L: f64 = 4.730_040_745;
    fn phi(&self, s: f64) -> (f64, f64) {
        let b = Self::BETA_L / self.length;
        let bl = Self::BETA_L;
        let sig = (bl.cosh() - bl.cos()) / (bl.sinh() - bl.sin());
        let x = b * s;
        let phi = x.cosh() + x.cos() - sig * (x.sinh() + x.sin());
        let dphi = b * (x.sinh() - x.sin() - sig * (x.cosh() + x.cos()));
        (phi, dphi)
    }
}

impl BeamDeformation for FirstBending {
    fn at(&self, s_m: f64) -> BeamPoint {
        let (phi, dphi) = self.phi(s_m);
        BeamPoint {
            w_m: 0.0,
            slope: 0.0,
            w_dot_m_s: self.eta_dot * phi,
            slope_dot: self.eta_dot * dphi,
        }
    }
}

/// Positive flexible-mode aerodynamic damping: with w_dot = eta_dot phi(s) (first free-free
/// bending shape, no displacement), the change of the generalized force
/// N = sum(fz phi ds) + F_elevator phi(s_e) opposes eta_dot. For the fuselage panels the linear
/// piston result is known in closed form from the panels' own edge states:
/// dN = -eta_dot sum(rho_i a_i phi^2 ds cos(sigma)) over both surfaces (n_z^2 l = ds cos sigma).
#[test]
fn analytic_flexible_mode_damping_positive() {
    const ROUNDING_TOL: f64 = 1e-9;
    let aero = default_aero();
    let fs = nominal_freestream();
    let length = aero.geometry().length_m;
    let c = Case::at(published::ALPHA_DEG);
    let base = eval(&aero, fs, &c, &Rigid);
    for &eta_dot in &[0.05, -0.05] {
        let mode = FirstBending { length, eta_dot };
        let o = eval(&aero, fs, &c, &mode);
        let fuselage: f64 = o
            .panels
            .iter()
            .zip(&base.panels)
            .map(|(p, b)| (p.fz_n_per_m - b.fz_n_per_m) * mode.phi(p.s_m).0 * p.ds_m)
            .sum();
        let elevator = (o.elevator_fz_n - base.elevator_fz_n) * mode.phi(o.elevator_station_m).0;
        assert!(
            (fuselage + elevator) * eta_dot < 0.0,
            "eta_dot {eta_dot}: dN = {}",
            fuselage + elevator
        );
        // closed form over the fuselage: edges come in (upper, lower) pairs per station
        let expected: f64 = o
            .edges
            .iter()
            .zip(o.panels.iter().flat_map(|p| [p, p]))
            .map(|(e, p)| {
                let sigma_cos = if e.upper {
                    aero.geometry().tau_upper_rad.cos()
                } else {
                    lower_sigma_cos(&aero, e.s_m)
                };
                -eta_dot
                    * e.edge.rho_kg_m3
                    * e.edge.a_m_s
                    * mode.phi(e.s_m).0.powi(2)
                    * p.ds_m
                    * sigma_cos
            })
            .sum();
        assert!(
            (fuselage / expected - 1.0).abs() < ROUNDING_TOL,
            "{fuselage} vs {expected}"
        );
        println!(
            "eta_dot {eta_dot} m/s: generalized damping force {:.1} N/m",
            fuselage + elevator
        );
    }
}

fn lower_sigma_cos(aero: &Aero, s: f64) -> f64 {
    aero.geometry().lower(s).1.cos()
}

/// A beam deflection that is a pure small rotation about the cg, w = -theta (s - s_cg) with
/// slope -theta, turns every surface like a nose-down rotation, i.e. like alpha - theta on the
/// rigid vehicle: lift and drag agree to second order in theta. The moment differs at first order
/// by theta sum((z - z_cg) F_z), because beam kinematics move the surface points only vertically
/// (a rigid rotation also shifts them by theta (z - z_cg) along the body); the test bounds that
/// term by theta max|z - z_cg| sum|F_z|.
#[test]
fn analytic_beam_rotation_equals_angle_of_attack() {
    struct Rotation(f64);
    impl BeamDeformation for Rotation {
        fn at(&self, s: f64) -> BeamPoint {
            BeamPoint {
                w_m: -self.0 * (s - CG_M),
                slope: -self.0,
                w_dot_m_s: 0.0,
                slope_dot: 0.0,
            }
        }
    }
    const THETA: f64 = 1e-4;
    const SECOND_ORDER_TOL: f64 = 1e-6; // ~theta^2 x curvature / value, with margin
    let aero = default_aero();
    let fs = nominal_freestream();
    let mut c = Case::at(2.0);
    c.elevator = 3.0_f64.to_radians();
    let flex = eval(&aero, fs, &c, &Rotation(THETA));
    c.alpha -= THETA;
    let rigid = eval(&aero, fs, &c, &Rigid);
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(
        rel(flex.lift_n_per_m, rigid.lift_n_per_m) < SECOND_ORDER_TOL,
        "{} {}",
        flex.lift_n_per_m,
        rigid.lift_n_per_m
    );
    assert!(rel(flex.drag_n_per_m, rigid.drag_n_per_m) < SECOND_ORDER_TOL);
    let g = aero.geometry();
    let z_max =
        (g.z_inlet_m() + g.inlet_height_m).max(g.elevator.hinge_z_m + 0.5 * g.elevator.chord_m);
    let fz_abs: f64 = rigid
        .panels
        .iter()
        .map(|p| (p.fz_n_per_m * p.ds_m).abs())
        .sum::<f64>()
        + rigid.elevator_fz_n.abs();
    let bound = THETA * z_max * fz_abs;
    let dm = (flex.moment_nm_per_m - rigid.moment_nm_per_m).abs();
    println!("moment difference {dm:.3} N m/m, bound {bound:.3}");
    assert!(dm < bound);
}

/// Piston theory below its configured local-Mach limit (set to 4 here) is refused; without it
/// the same condition evaluates.
#[test]
fn analytic_piston_theory_mach_limit() {
    let mut doc = default_doc();
    doc["aero"]["piston_min_local_mach"] = json!(4.0);
    let aero = Aero::from_config(&doc).unwrap();
    let fs = us76(20_000.0).unwrap().flow_at_mach(3.0);
    match try_eval(&aero, fs, &Case::at(1.0), &Rigid) {
        Err(ModelError::MachOutOfRange { min, .. }) => assert_eq!(min, 4.0),
        other => panic!(
            "expected MachOutOfRange, got {:?}",
            other.map(|o| o.lift_n_per_m)
        ),
    }
    let mut c = Case::at(1.0);
    c.piston = PistonTheory::Off;
    assert!(try_eval(&aero, fs, &c, &Rigid).is_ok());
}

/// Rigid forebody: one straight ramp, so the inlet state is the single oblique shock of
/// tau_1L + alpha, and the bow shock angle is that shock's.
#[test]
fn analytic_rigid_forebody_is_one_oblique_shock() {
    const ROUNDING_TOL: f64 = 1e-12;
    let aero = default_aero();
    let fs = nominal_freestream();
    let alpha = published::ALPHA_DEG.to_radians();
    let fb = aero.forebody(&fs, alpha, &Rigid).unwrap();
    let theta = aero.geometry().tau_lower_rad + alpha;
    let sh = oblique_shock::weak(fs.mach, theta, 1.4).unwrap();
    assert!((fb.shock_angle_rad - sh.beta_rad).abs() < ROUNDING_TOL);
    assert!((fb.at_inlet.p_pa / fs.p_pa / sh.p2_p1 - 1.0).abs() < ROUNDING_TOL);
    assert!((fb.ramp_angle_rad - theta).abs() < ROUNDING_TOL);
    // the lip seen from the nose in wind axes, and the shock: report both
    let lip_angle = fb.lip_z_m.atan2(fb.lip_x_m);
    println!(
        "bow shock {:.3} deg, lip at {:.3} deg from the nose",
        sh.beta_rad.to_degrees(),
        lip_angle.to_degrees()
    );
    assert!(fb.lip_x_m > 0.0 && fb.lip_z_m > 0.0);
}

/// The outline must close: the slide's tau_2 = 14.4 deg with tau_1L = 6 deg misses the tail by
/// 0.16 ft and is refused with the closing value in the message.
#[test]
fn contract_open_outline_refused() {
    let mut doc = default_doc();
    doc["geometry"]["aftbody_ramp_angle_deg"] = json!(14.4);
    match Aero::from_config(&doc) {
        Err(ModelError::Config(m)) => assert!(m.contains("14.1453"), "{m}"),
        other => panic!("expected a closure error, got {other:?}"),
    }
    // with tau_1L = 6.2 deg (the AFRL journal value) 14.4 deg closes within 0.01 ft
    doc["geometry"]["lower_forebody_angle_deg"] = json!(6.2);
    assert!(Aero::from_config(&doc).is_ok());
    doc["geometry"]["unknown_key_ft"] = json!(1.0);
    assert!(Aero::from_config(&doc).is_err());
}

/// The structural loads and the point loads add up to the total z-force.
#[test]
fn analytic_panel_loads_sum_to_total() {
    const ROUNDING_TOL: f64 = 1e-10;
    let aero = default_aero();
    let mut c = Case::at(2.0);
    c.elevator = 8.0_f64.to_radians();
    c.q = 0.05;
    let o = eval(&aero, nominal_freestream(), &c, &Rigid);
    let sum: f64 = o.panels.iter().map(|p| p.fz_n_per_m * p.ds_m).sum::<f64>()
        + o.elevator_fz_n
        + o.canard_fz_n;
    assert!((sum / o.z_body_n_per_m - 1.0).abs() < ROUNDING_TOL);
    let expected_edges = 2 * o.panels.len();
    assert_eq!(o.edges.len(), expected_edges);
}

/// Linear piston theory on the zero-thickness plate at zero incidence (both faces in the
/// freestream, all points on the reference line): the pitch-damping moment is exactly
/// dM/dq = -2 rho_inf a_inf sum((s - s_cg)^2 dl) over the fuselage panels and the elevator panels
/// (midpoint rule, as the panels are evaluated), and the skin friction does not depend on q.
#[test]
fn analytic_flat_plate_pitch_damping_closed_form() {
    const ROUNDING_TOL: f64 = 1e-10;
    let aero = flat_plate_aero();
    let fs = nominal_freestream();
    let mut c = Case::at(0.0);
    c.q = 0.02;
    let o = eval(&aero, fs, &c, &Rigid);
    let fuselage: f64 = o
        .panels
        .iter()
        .map(|p| (p.s_m - CG_M).powi(2) * p.ds_m)
        .sum();
    let e = aero.geometry().elevator;
    let n = aero.options().panels_control_surface;
    let dl = e.chord_m / n as f64;
    let elevator: f64 = (0..n)
        .map(|k| (e.hinge_s_m - 0.5 * e.chord_m + (k as f64 + 0.5) * dl - CG_M).powi(2) * dl)
        .sum();
    let expected = -2.0 * fs.rho_kg_m3 * fs.a_m_s * (fuselage + elevator) * c.q;
    assert!(
        (o.unsteady.moment_nm_per_m / expected - 1.0).abs() < ROUNDING_TOL,
        "{} vs {expected}",
        o.unsteady.moment_nm_per_m
    );
    // the plunge force of the same motion: F_z = -2 rho a q sum((s - s_cg) dl), lift = -F_z at alpha 0
    let first: f64 = o
        .panels
        .iter()
        .map(|p| (p.s_m - CG_M) * p.ds_m)
        .sum::<f64>()
        + (0..n)
            .map(|k| (e.hinge_s_m - 0.5 * e.chord_m + (k as f64 + 0.5) * dl - CG_M) * dl)
            .sum::<f64>();
    let lift = 2.0 * fs.rho_kg_m3 * fs.a_m_s * first * c.q;
    assert!(
        (o.unsteady.lift_n_per_m / lift - 1.0).abs() < ROUNDING_TOL,
        "{} vs {lift}",
        o.unsteady.lift_n_per_m
    );
}

/// The optional canard (off by default) adds a lift increment of the sign of its deflection, acts
/// ahead of the cg (nose-up moment for a positive increment) and reports its point load.
#[test]
fn analytic_canard_adds_lift_ahead_of_cg() {
    let mut doc = default_doc();
    doc["geometry"]["canard"]["enabled"] = json!(true);
    let with = Aero::from_config(&doc).unwrap();
    let without = default_aero();
    let fs = nominal_freestream();
    let run = |aero: &Aero, canard: f64| {
        let fb = aero.forebody(&fs, 0.02, &Rigid).unwrap();
        let wall = aero.default_wall();
        let inp = AeroInputs {
            freestream: fs,
            alpha_rad: 0.02,
            q_rad_s: 0.0,
            elevator_rad: 0.0,
            canard_rad: canard,
            cg_station_m: CG_M,
            deformation: &Rigid,
            forebody: &fb,
            engine_exit: None,
            wall: &wall,
            piston: PistonTheory::Linear,
            piston_reference_m_s: None,
        };
        let mut out = AeroOutputs::default();
        aero.evaluate(&inp, &mut out).unwrap();
        out
    };
    let base = run(&without, 0.1);
    let o = run(&with, 0.1);
    assert!(o.lift_n_per_m > base.lift_n_per_m && o.moment_nm_per_m > base.moment_nm_per_m);
    assert!(o.canard_fz_n < 0.0 && base.canard_fz_n == 0.0);
    assert!((o.canard_station_m - 20.0 * M_PER_FT).abs() < 1e-12);
    assert!(o.regions.canard_lower_pa > o.regions.canard_upper_pa);
}

/// A nozzle exit state above the freestream pressure raises the aftbody pressure (plume law) and
/// so the lift and the nose-down moment, relative to the flow-through duct.
#[test]
fn analytic_engine_exit_pressure_loads_the_aftbody() {
    let aero = default_aero();
    let fs = nominal_freestream();
    let alpha = 0.026;
    let fb = aero.forebody(&fs, alpha, &Rigid).unwrap();
    let wall = aero.default_wall();
    let mut inp = AeroInputs {
        freestream: fs,
        alpha_rad: alpha,
        q_rad_s: 0.0,
        elevator_rad: 0.0,
        canard_rad: 0.0,
        cg_station_m: CG_M,
        deformation: &Rigid,
        forebody: &fb,
        engine_exit: None,
        wall: &wall,
        piston: PistonTheory::Linear,
        piston_reference_m_s: None,
    };
    let mut off = AeroOutputs::default();
    aero.evaluate(&inp, &mut off).unwrap();
    let e = fb.at_inlet;
    inp.engine_exit = Some(FlowState::from_p_t_mach(
        4.0 * e.p_pa,
        3.0 * e.t_k,
        4.5,
        1.4,
        e.p_pa / (e.rho_kg_m3 * e.t_k),
    ));
    let mut on = AeroOutputs::default();
    aero.evaluate(&inp, &mut on).unwrap();
    assert!(on.regions.aftbody_pa > off.regions.aftbody_pa);
    assert!(on.lift_n_per_m > off.lift_n_per_m && on.moment_nm_per_m < off.moment_nm_per_m);
    // the ramp faces aft: the plume pushes the vehicle forward
    assert!(on.drag_n_per_m < off.drag_n_per_m);
}

/// Golden values of the nominal evaluation (Mach 8, 85 kft, alpha 1.5153 deg, elevator
/// 11.4635 deg, rigid, linear piston theory, q = 0, flow-through engine), generated on purpose
/// with this model on 2026-12-12 to catch unintended changes, with the panel counts pinned to
/// those of the golden run (24 / 10 / 16) and the flow regions of that date (nacelle and plates
/// in the freestream). Tolerance: last printed digits.
#[test]
fn regress_nominal_evaluation() {
    const GOLDEN_TOL: f64 = 1e-6;
    let mut doc = default_doc();
    doc["aero"]["nacelle_inflow"] = json!("freestream");
    doc["aero"]["control_surface_inflow"] = json!("freestream");
    doc["aero"]["panels_forebody"] = json!(24);
    doc["aero"]["panels_engine"] = json!(10);
    doc["aero"]["panels_aftbody"] = json!(16);
    let aero = Aero::from_config(&doc).unwrap();
    let mut c = Case::at(published::ALPHA_DEG);
    c.elevator = published::ELEVATOR_DEG.to_radians();
    let o = eval(&aero, nominal_freestream(), &c, &Rigid);
    let golden = [
        (o.lift_n_per_m, 133_140.485, "lift"),
        (o.drag_n_per_m, 24_912.677, "drag"),
        (o.moment_nm_per_m, 178_924.480, "moment"),
        (o.viscous.drag_n_per_m, 6_715.882_8, "viscous drag"),
        (o.elevator_fz_n, -49_009.253, "elevator fz"),
    ];
    for (v, g, what) in golden {
        assert!(
            (v / g - 1.0).abs() < GOLDEN_TOL,
            "{what}: {v} vs golden {g}"
        );
    }
}

/// Nacelle inflow option: at Mach 8 the bow shock passes outside the lip, so "shock_layer" feeds
/// the nacelle underside with the forebody flow expanded around the lip (6 deg at alpha 1.5 deg).
/// Shock then expansion is nearly reversible, so the pressure is a little below (the entropy of
/// the 7.5 deg shock) that of the freestream compressed by alpha: within 2 %. At Mach 12 the
/// shock lies inside the lip and both options agree exactly.
#[test]
fn analytic_nacelle_inflow_option() {
    let mut doc = default_doc();
    doc["aero"]["nacelle_inflow"] = json!("shock_layer");
    let layer = Aero::from_config(&doc).unwrap();
    doc["aero"]["nacelle_inflow"] = json!("freestream");
    let free = Aero::from_config(&doc).unwrap();
    let c = Case::at(published::ALPHA_DEG);
    let fs8 = nominal_freestream();
    let (a, b) = (eval(&layer, fs8, &c, &Rigid), eval(&free, fs8, &c, &Rigid));
    println!(
        "nacelle: shock layer {:.1} Pa, freestream {:.1} Pa",
        a.regions.nacelle_pa, b.regions.nacelle_pa
    );
    assert!(a.regions.nacelle_pa < b.regions.nacelle_pa);
    assert!(a.regions.nacelle_pa > 0.98 * b.regions.nacelle_pa);
    let fs12 = us76(85_000.0 * M_PER_FT).unwrap().flow_at_mach(12.0);
    let (a, b) = (
        eval(&layer, fs12, &c, &Rigid),
        eval(&free, fs12, &c, &Rigid),
    );
    assert_eq!(a.lift_n_per_m, b.lift_n_per_m);
}

/// Rounding of a few wave calculations chained in the same order as the model does them.
const WAVE_ROUNDING_TOL: f64 = 1e-12;

/// The default vehicle with the control surfaces in the flow that reaches them.
fn local_doc() -> Value {
    let mut doc = default_doc();
    doc["aero"]["control_surface_inflow"] = json!("local");
    doc
}

/// The flow under the nacelle (rigid, q = 0: every nacelle panel carries the same state) as the
/// boundary-layer edges report it.
fn under_nacelle_state(aero: &Aero, o: &AeroOutputs) -> FlowState {
    let g = aero.geometry();
    o.edges
        .iter()
        .find(|e| !e.upper && g.lower_part(e.s_m) == LowerPart::Nacelle)
        .unwrap()
        .edge
}

/// Local elevator inflow (default) with the plate below the shear layer (5 deg): its lower face
/// is the flow under the nacelle turned by the deflection through one weak oblique shock, its upper
/// face the same flow expanded by the deflection (Prandtl-Meyer); both computed here from the
/// nacelle's edge state with the gas-dynamics functions.
#[test]
fn analytic_elevator_faces_fed_by_the_flow_under_the_nacelle() {
    let aero = Aero::from_config(&local_doc()).unwrap();
    let fs = nominal_freestream();
    let mut c = Case::at(published::ALPHA_DEG);
    c.elevator = 5.0_f64.to_radians();
    let o = eval(&aero, fs, &c, &Rigid);
    assert_eq!(o.elevator_regime, ElevatorRegime::UnderNacelle);
    let n = under_nacelle_state(&aero, &o);
    let g = aero.options().gamma;
    let lower = n.p_pa * oblique_shock::weak(n.mach, c.elevator, g).unwrap().p2_p1;
    let m_up = expand(n.mach, c.elevator, g).unwrap();
    let upper = n.p_pa * pressure_ratio_between(n.mach, m_up, g);
    for (v, e, what) in [
        (o.regions.elevator_lower_pa, lower, "lower face"),
        (o.regions.elevator_upper_pa, upper, "upper face"),
    ] {
        assert!(
            (v / e - 1.0).abs() < WAVE_ROUNDING_TOL,
            "{what}: {v} vs {e}"
        );
    }
}

/// The regime follows the leading edge: the plate (chord c, hinge at depth z_h) meets the shear
/// layer (the nacelle line, depth z_n) at sin(delta) = (z_h - z_n) / (c/2), 12.2 deg with the
/// default geometry; above it the upper face takes the plume's (higher) pressure. The freestream
/// option reports its own regime.
#[test]
fn analytic_elevator_regime_changes_where_the_leading_edge_crosses_the_shear_layer() {
    let aero = Aero::from_config(&local_doc()).unwrap();
    let geo = aero.geometry();
    let z_n = geo.z_inlet_m() + geo.inlet_height_m;
    let e = geo.elevator;
    let crossing = ((e.hinge_z_m - z_n) / (0.5 * e.chord_m)).asin();
    assert!((crossing.to_degrees() - 12.2).abs() < 0.05);
    let fs = nominal_freestream();
    let at = |aero: &Aero, delta: f64| {
        let mut c = Case::at(published::ALPHA_DEG);
        c.elevator = delta;
        eval(aero, fs, &c, &Rigid)
    };
    const MARGIN_RAD: f64 = 1e-3;
    let below = at(&aero, crossing - MARGIN_RAD);
    let above = at(&aero, crossing + MARGIN_RAD);
    assert_eq!(below.elevator_regime, ElevatorRegime::UnderNacelle);
    assert_eq!(above.elevator_regime, ElevatorRegime::UpperFaceInPlume);
    assert!(below.elevator_leading_edge_z_m > below.shear_layer_z_m);
    assert!(above.elevator_leading_edge_z_m < above.shear_layer_z_m);
    // flow-through engine: the plume (about 290 Pa at the leading edge) starts at the inlet
    // state, above the flow under the nacelle expanded by 12 deg (about 200 Pa)
    println!(
        "upper face {} Pa below, {} Pa above",
        below.regions.elevator_upper_pa, above.regions.elevator_upper_pa
    );
    assert!(above.regions.elevator_upper_pa > below.regions.elevator_upper_pa);
    let mut doc = default_doc();
    doc["aero"]["control_surface_inflow"] = json!("freestream");
    let free = Aero::from_config(&doc).unwrap();
    assert_eq!(at(&free, 0.2).elevator_regime, ElevatorRegime::Freestream);
}

/// Local canard inflow: at zero deflection the plate lies along the reference line, so its lower
/// face takes the lower-forebody flow at its station expanded by the forebody angle tau_1L.
#[test]
fn analytic_canard_fed_by_the_forebody_flow_at_its_station() {
    let mut doc = default_doc();
    doc["geometry"]["canard"]["enabled"] = json!(true);
    doc["aero"]["control_surface_inflow"] = json!("local");
    let aero = Aero::from_config(&doc).unwrap();
    let fs = nominal_freestream();
    let o = eval(&aero, fs, &Case::at(published::ALPHA_DEG), &Rigid);
    let s_c = aero.geometry().canard.unwrap().hinge_s_m;
    let local = o
        .edges
        .iter()
        .filter(|e| !e.upper)
        .min_by(|a, b| (a.s_m - s_c).abs().total_cmp(&(b.s_m - s_c).abs()))
        .unwrap()
        .edge;
    let g = aero.options().gamma;
    let m = expand(local.mach, aero.geometry().tau_lower_rad, g).unwrap();
    let expected = local.p_pa * pressure_ratio_between(local.mach, m, g);
    assert!(
        (o.regions.canard_lower_pa / expected - 1.0).abs() < WAVE_ROUNDING_TOL,
        "{} vs {expected}",
        o.regions.canard_lower_pa
    );
}
