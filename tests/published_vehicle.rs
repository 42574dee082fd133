//! The published configuration (`resources/vehicle_published.json`) against Doman's (2007) roots, and
//! the piston-theory forms side by side.

use HypersonicVehicle::model::atmosphere::us76;
use HypersonicVehicle::model::config::{
    load_shipped, resolve, DEFAULT_VEHICLE_JSON, PUBLISHED_VEHICLE_JSON,
};
use HypersonicVehicle::model::constants::M_PER_FT;
use HypersonicVehicle::model::vehicle::{default_scenario, Simulation};

/// The published trim condition: V = 7702.08 ft/s at 85 000 ft (Parker et
/// al. 2007), with the given piston-theory order.
fn published_condition(piston_order: i32) -> HypersonicVehicle::model::vehicle::Scenario {
    let mut sc = default_scenario();
    sc.trim_altitude = published::ALTITUDE_FT * M_PER_FT;
    sc.trim_mach = published::VELOCITY_FT_S * M_PER_FT / us76(sc.trim_altitude).unwrap().a_m_s;
    sc.piston_theory_order = piston_order;
    sc
}

/// Pitch stiffness dQdot/dalpha (1/s^2) and the unstable real root (1/s) of the linearized
/// open-loop plant.
fn stiffness_and_unstable_root(json: &str, piston_order: i32) -> (f64, f64) {
    let sim = Simulation::new(json, &published_condition(piston_order), 0.0).unwrap();
    let lin = sim.linearize().unwrap();
    let n = lin.states.len();
    let idx = |s: &str| lin.states.iter().position(|x| x == s).unwrap();
    let m_alpha = lin.a[idx("Q") * n + idx("alpha")];
    let a = nalgebra::DMatrix::from_row_slice(n, n, &lin.a);
    let root = a
        .complex_eigenvalues()
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max);
    (m_alpha, root)
}

fn published_json() -> String {
    resolve(PUBLISHED_VEHICLE_JSON, &load_shipped)
        .unwrap()
        .to_string()
}

/// Doman 2007 (piston-theory slides): the unstable short-period root moves from +1.444 (quasi-steady)
/// to +2.314 /s with piston theory, 1.60 times. The published configuration applies piston theory
/// in the papers' form (the vehicle's perturbation velocity from the trim drives it). Tolerance
/// 20 %: our model is a reconstruction of theirs (geometry choices, flow regions), and the acceptance
/// bound is the ratio within 20 %.
#[test]
fn ref_published_piston_theory_moves_the_unstable_root_outward() {
    const DOMAN_2007_RATIO: f64 = 2.314 / 1.444;
    const RECONSTRUCTION_TOL: f64 = 0.20;
    let json = published_json();
    let (_, quasi_steady) = stiffness_and_unstable_root(&json, 0);
    let (_, piston) = stiffness_and_unstable_root(&json, 1);
    let ratio = piston / quasi_steady;
    println!("unstable root {quasi_steady:.4} -> {piston:.4} /s, ratio {ratio:.3}");
    assert!(
        (ratio / DOMAN_2007_RATIO - 1.0).abs() < RECONSTRUCTION_TOL,
        "ratio {ratio} against Doman's (2007) {DOMAN_2007_RATIO}"
    );
}

/// In the default form (surface motion: pitch rate and elastic rate only) piston theory adds no
/// pitch stiffness: at the trim (Q = 0, modal rates 0) its pressures vanish and do not depend on
/// alpha, so dQdot/dalpha is the same with and without it, to the finite difference's rounding.
#[test]
fn analytic_surface_motion_piston_theory_adds_no_pitch_stiffness() {
    const FINITE_DIFFERENCE_TOL: f64 = 1e-6;
    let (qs, _) = stiffness_and_unstable_root(DEFAULT_VEHICLE_JSON, 0);
    let (pt, _) = stiffness_and_unstable_root(DEFAULT_VEHICLE_JSON, 1);
    assert!(
        (pt / qs - 1.0).abs() < FINITE_DIFFERENCE_TOL,
        "{qs} vs {pt}"
    );
}

mod support;
use support::published;

/// The FMU selects the published configuration with `vehicle_config`, resolving its `"base"` on
/// the shipped vehicle.json in the resources folder: its trim is the library's on the same layered
/// document, bit for bit.
#[test]
fn analytic_fmu_selects_the_published_configuration() {
    use std::ffi::CString;
    use support::fmu::{self, Fmu, OK};
    use HypersonicVehicle::fmi2;
    let mut f = Fmu::instantiate("published", Some(&fmu::resource_uri())).expect("instantiate");
    assert_eq!(f.setup(0.0), OK);
    assert_eq!(unsafe { fmi2::fmi2EnterInitializationMode(f.c) as i32 }, OK);
    let vr = fmu::vr("vehicle_config");
    let value = CString::new("vehicle_published.json").unwrap();
    let p = value.as_ptr();
    assert_eq!(unsafe { fmi2::fmi2SetString(f.c, &vr, 1, &p) as i32 }, OK);
    let sc = published_condition(1);
    assert_eq!(f.set_real(&[fmu::vr("trim_mach")], &[sc.trim_mach]), OK);
    assert_eq!(
        unsafe { fmi2::fmi2ExitInitializationMode(f.c) as i32 },
        OK,
        "{}",
        f.log_text()
    );
    let (s, v) = f.get_real(&[fmu::vr("trim_alpha"), fmu::vr("trim_elevator")]);
    assert_eq!(s, OK);
    let sim = Simulation::new(&published_json(), &sc, 0.0).unwrap();
    assert_eq!(
        v,
        vec![sim.outputs().trim_alpha, sim.outputs().trim_elevator]
    );
}

/// The trim checked from the outputs alone (Bolender 2009, eqs. 1-2 at gamma = 0 over the spherical
/// earth): the net aerodynamic plus engine force has no component along the velocity, and its
/// component normal to it carries the weight less the centrifugal relief, m (g - V^2 / r). The
/// inlet turning force is reported as part of the engine's force. Tolerance: the trim's residual
/// (about 1e-11 in the state derivative) is far below it; 1e-8 of the weight allows rounding.
#[test]
fn analytic_trim_forces_balance_on_the_outputs() {
    use HypersonicVehicle::model::constants::EARTH_RADIUS_M;
    const BALANCE_TOL: f64 = 1e-8;
    // Both configurations take the local flow: the leading edge of the default 10 ft plate at
    // 17.7 deg and of the published 17 ft plate at 12.8 deg rises above the nacelle line, so the
    // upper face is in the plume (2); the default with its plates in the freestream (0) as well.
    let mut free: serde_json::Value = serde_json::from_str(DEFAULT_VEHICLE_JSON).unwrap();
    free["aero"]["control_surface_inflow"] = serde_json::json!("freestream");
    for (json, regime) in [
        (DEFAULT_VEHICLE_JSON.to_string(), 2),
        (free.to_string(), 0),
        (published_json(), 2),
    ] {
        let sim = Simulation::new(&json, &published_condition(1), 0.0).unwrap();
        let o = sim.outputs();
        let (sa, ca) = o.alpha.sin_cos();
        let along = o.net_force_x * ca + o.net_force_z * sa;
        let normal = o.net_force_x * sa - o.net_force_z * ca;
        let weight = o.mass * o.gravity;
        let relief = o.mass * o.velocity * o.velocity / (EARTH_RADIUS_M + o.altitude);
        assert!(along.abs() < BALANCE_TOL * weight, "along {along}");
        assert!(
            (normal - (weight - relief)).abs() < BALANCE_TOL * weight,
            "normal {normal} vs {}",
            weight - relief
        );
        assert!(o.inlet_force_x.is_finite() && o.inlet_force_z != 0.0);
        assert_eq!(o.elevator_regime, regime);
    }
}

/// The published trim at V = 7702.08 ft/s, 85 000 ft (Parker et al. 2007):
/// alpha 1.5153 deg, elevator 11.4635 deg, equivalence ratio 0.2514. The tolerances are the
/// issue's (0.2 deg, 1.5 deg, 0.03): the published values come from a curve fit of a model we
/// reconstruct; the configuration's one fitted parameter is the hinge station
/// (vehicle_published.json, geometry.elevator.about).
#[test]
fn ref_published_configuration_trims_near_the_published_trim() {
    const PUBLISHED: (f64, f64, f64) = (
        published::ALPHA_DEG,
        published::ELEVATOR_DEG,
        published::EQUIVALENCE_RATIO,
    );
    const TOL: (f64, f64, f64) = (0.2, 1.5, 0.03);
    let sim = Simulation::new(&published_json(), &published_condition(1), 0.0).unwrap();
    let o = sim.outputs();
    let (alpha, de, phi) = (
        o.trim_alpha.to_degrees(),
        o.trim_elevator.to_degrees(),
        o.trim_equivalence_ratio,
    );
    println!("trim alpha {alpha:.4} deg, elevator {de:.4} deg, phi {phi:.4}");
    assert!((alpha - PUBLISHED.0).abs() < TOL.0, "alpha {alpha}");
    assert!((de - PUBLISHED.1).abs() < TOL.1, "elevator {de}");
    assert!((phi - PUBLISHED.2).abs() < TOL.2, "phi {phi}");
}

/// The rigid-body block of the linear model (V, gamma, h, alpha, Q) with the bending modes
/// frozen at their trim deflection, and with them residualized (quasi-static: eta_dot = 0, eta
/// from the modal rows), in SI.
struct RigidBlocks {
    frozen: nalgebra::DMatrix<f64>,
    residualized: nalgebra::DMatrix<f64>,
    full: nalgebra::DMatrix<f64>,
}

fn rigid_blocks(json: &str, sc: &HypersonicVehicle::model::vehicle::Scenario) -> RigidBlocks {
    let sim = Simulation::new(json, sc, 0.0).unwrap();
    let lin = sim.linearize().unwrap();
    let n = lin.states.len();
    let full = nalgebra::DMatrix::from_row_slice(n, n, &lin.a);
    let rigid: Vec<usize> = ["V", "gamma", "h", "alpha", "Q"]
        .iter()
        .map(|s| lin.states.iter().position(|x| x == s).unwrap())
        .collect();
    let flex: Vec<usize> = (0..n).filter(|i| !rigid.contains(i)).collect();
    let sub = |r: &[usize], c: &[usize]| {
        nalgebra::DMatrix::from_fn(r.len(), c.len(), |i, j| full[(r[i], c[j])])
    };
    let frozen = sub(&rigid, &rigid);
    let a_ff = sub(&flex, &flex);
    let coupling = a_ff.lu().solve(&sub(&flex, &rigid)).unwrap();
    let residualized = &frozen - sub(&rigid, &flex) * coupling;
    RigidBlocks {
        frozen,
        residualized,
        full,
    }
}

/// The oscillatory pair slower than 0.1 rad/s (the phugoid), as (real part, frequency); None
/// when the slow roots are all real.
fn phugoid(a: &nalgebra::DMatrix<f64>) -> Option<(f64, f64)> {
    a.complex_eigenvalues()
        .iter()
        .find(|p| p.im > 0.0 && p.norm() < 0.1)
        .map(|p| (p.re, p.im))
}

/// Why the phugoid is slow (manual, "Phugoid"): static aeroelasticity. With the bending
/// modes frozen at their trim deflection, the rigid-body block's phugoid is Doman's (2007) (piston-
/// theory slides: -4.9e-5 +- 0.0335j at Mach 8, 85 000 ft; tolerance 20 % on the frequency: a
/// reconstruction of their vehicle). With the modes free, their quasi-static deflection follows
/// the dynamic pressure, so the elastic share of the pitching moment grows like q^2 while the
/// rest grows like q: altitude (density) enters the pitch balance at fixed alpha. dQdot/dh of
/// the residualized block is then hundreds of times the frozen one (measured 3500x), and the
/// phugoid of the full model is slower by more than a quarter (measured 0.0116 against 0.0375).
#[test]
fn ref_phugoid_is_doman_2007s_with_the_modes_frozen_and_slowed_by_static_aeroelasticity() {
    const DOMAN_2007_PHUGOID_RAD_S: f64 = 0.0335;
    const RECONSTRUCTION_TOL: f64 = 0.20;
    let b = rigid_blocks(DEFAULT_VEHICLE_JSON, &default_scenario());
    let (_, w_frozen) = phugoid(&b.frozen).expect("oscillatory phugoid, modes frozen");
    let (_, w_full) = phugoid(&b.full).expect("oscillatory phugoid, flexible model");
    let (h, q) = (2, 4);
    let (dqdh_frozen, dqdh_resid) = (b.frozen[(q, h)], b.residualized[(q, h)]);
    println!(
        "phugoid {w_frozen:.4} rad/s (modes frozen), {w_full:.4} (flexible); dQdot/dh {dqdh_frozen:.3e} -> {dqdh_resid:.3e} /(m s^2)"
    );
    assert!(
        (w_frozen / DOMAN_2007_PHUGOID_RAD_S - 1.0).abs() < RECONSTRUCTION_TOL,
        "frozen-mode phugoid {w_frozen}"
    );
    assert!(w_full < 0.75 * w_frozen, "{w_full} vs {w_frozen}");
    assert!(
        dqdh_resid.abs() > 100.0 * dqdh_frozen.abs(),
        "{dqdh_resid} vs {dqdh_frozen}"
    );
}
