//! The published configuration (`resources/vehicle_published.json`) against seed 000's roots, and
//! the piston-theory forms side by side.

use HypersonicVehicle::model::atmosphere::us76;
use HypersonicVehicle::model::config::{
    load_shipped, resolve, DEFAULT_VEHICLE_JSON, PUBLISHED_VEHICLE_JSON,
};
use HypersonicVehicle::model::constants::M_PER_FT;
use HypersonicVehicle::model::vehicle::{default_scenario, Simulation};

/// The published trim condition: V = 7702.08 ft/s at 85 000 ft (REFERENCE_DATA.md, Parker et
/// al. 2007), with the given piston-theory order.
fn published_condition(piston_order: i32) -> HypersonicVehicle::model::vehicle::Scenario {
    let mut sc = default_scenario();
    sc.trim_altitude = 85_000.0 * M_PER_FT;
    sc.trim_mach = 7702.08 * M_PER_FT / us76(sc.trim_altitude).unwrap().a_m_s;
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

/// Seed 000 (piston-theory slides): the unstable short-period root moves from +1.444 (quasi-steady)
/// to +2.314 /s with piston theory, 1.60 times. The published configuration applies piston theory
/// in the papers' form (the vehicle's perturbation velocity from the trim drives it). Tolerance
/// 20 %: our model is a reconstruction of theirs (geometry choices, flow regions), and the issue
/// asks for the ratio within 20 %.
#[test]
fn ref_published_piston_theory_moves_the_unstable_root_outward() {
    const SEED_000_RATIO: f64 = 2.314 / 1.444;
    const RECONSTRUCTION_TOL: f64 = 0.20;
    let json = published_json();
    let (_, quasi_steady) = stiffness_and_unstable_root(&json, 0);
    let (_, piston) = stiffness_and_unstable_root(&json, 1);
    let ratio = piston / quasi_steady;
    println!("unstable root {quasi_steady:.4} -> {piston:.4} /s, ratio {ratio:.3}");
    assert!(
        (ratio / SEED_000_RATIO - 1.0).abs() < RECONSTRUCTION_TOL,
        "ratio {ratio} against seed 000's {SEED_000_RATIO}"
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

/// The trim checked from the outputs alone (seed 001 eqs. 1-2 at gamma = 0 over the spherical
/// earth): the net aerodynamic plus engine force has no component along the velocity, and its
/// component normal to it carries the weight less the centrifugal relief, m (g - V^2 / r). The
/// inlet turning force is reported as part of the engine's force. Tolerance: the trim's residual
/// (about 1e-11 in the state derivative) is far below it; 1e-8 of the weight allows rounding.
#[test]
fn analytic_trim_forces_balance_on_the_outputs() {
    use HypersonicVehicle::model::constants::EARTH_RADIUS_M;
    const BALANCE_TOL: f64 = 1e-8;
    // Both configurations take the local flow: the leading edge of the default 10 ft plate at
    // 17.7 deg and of the published 17 ft plate at 13.85 deg rises above the nacelle line, so the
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
