//! The wall's thermal state at initialization (`initial_thermal_state`) and a trim that holds:
//! the open-loop vehicle stays at its trim as long as its unstable root allows, an elevator
//! pulse grows at that root, the wall the aerodynamics sees is continuous in time, and a
//! soaked start is where a simulated cruise ends.

use HypersonicVehicle::model::atmosphere::us76;
use HypersonicVehicle::model::config::{
    load_shipped, parse, resolve, DEFAULT_VEHICLE_JSON, PUBLISHED_VEHICLE_JSON,
};
use HypersonicVehicle::model::constants::M_PER_FT;
use HypersonicVehicle::model::thermal::Thermal;
use HypersonicVehicle::model::vehicle::{
    default_scenario, Inputs, Scenario, Simulation, WALL_TOL_K,
};

/// The default experiment's communication step (s).
const H: f64 = 0.01;

fn sim(json: &str, sc: &Scenario) -> Simulation {
    Simulation::new(json, sc, 0.0).expect("initialization")
}

/// The open-loop plant a control engineer looks at: SAS off, constant mass, default start.
fn bare(json_published: bool) -> (String, Scenario) {
    let mut sc = default_scenario();
    sc.sas_enabled = false;
    sc.constant_mass = true;
    if !json_published {
        return (DEFAULT_VEHICLE_JSON.to_string(), sc);
    }
    // the published trim condition: 7702.08 ft/s at 85 000 ft (Parker et al. 2007)
    sc.trim_altitude = 85_000.0 * M_PER_FT;
    sc.trim_mach = 7702.08 * M_PER_FT / us76(sc.trim_altitude).unwrap().a_m_s;
    let json = resolve(PUBLISHED_VEHICLE_JSON, &load_shipped)
        .unwrap()
        .to_string();
    (json, sc)
}

/// alpha (rad) at every communication point of `t_end` seconds from the trim, with the
/// elevator increment `pulse_rad` over the first step.
fn alphas(json: &str, sc: &Scenario, pulse_rad: f64, t_end: f64) -> Vec<f64> {
    let mut s = sim(json, sc);
    let mut out = vec![s.outputs().alpha];
    for k in 0..(t_end / H).round() as usize {
        let inp = Inputs {
            delta_elevator: if k == 0 { pulse_rad } else { 0.0 },
            ..Inputs::default()
        };
        s.do_step(k as f64 * H, H, &inp).expect("step");
        out.push(s.outputs().alpha);
    }
    out
}

/// The largest real part of the linearized plant's eigenvalues at the trim (1/s).
fn unstable_root(json: &str, sc: &Scenario) -> f64 {
    let lin = sim(json, sc).linearize().unwrap();
    let n = lin.states.len();
    nalgebra::DMatrix::from_row_slice(n, n, &lin.a)
        .complex_eigenvalues()
        .iter()
        .map(|p| p.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// With no input the open-loop vehicle leaves its trim only as its unstable root amplifies
/// the trim's own residual: a constant residual r in the pitch acceleration (the solver's
/// largest scaled residual, rad/s^2) drives alpha'' - lambda^2 alpha = r, so alpha departs as
/// (r / (2 lambda^2)) e^(lambda t). That bound, with a factor 20 for the residual's spread over
/// the other states, lies below 1e-6 rad at 5 s in both configurations, and the run stays
/// within it. (Before the wall
/// started in equilibrium the first thermal update kicked the default configuration to
/// 0.158 rad at 5 s.)
#[test]
fn analytic_open_loop_trim_holds_for_five_seconds() {
    for published in [false, true] {
        let (json, sc) = bare(published);
        let s = sim(&json, &sc);
        let residual = s.outputs().trim_residual;
        let lambda = unstable_root(&json, &sc);
        let bound = 10.0 * residual.max(1e-14) / (lambda * lambda) * (lambda * 5.0).exp();
        assert!(bound <= 1e-6, "published {published}: bound {bound:e}");
        let a = alphas(&json, &sc, 0.0, 5.0);
        let d = (a[a.len() - 1] - a[0]).abs();
        println!("published {published}: |d alpha(5 s)| = {d:.3e}, bound {bound:.3e}");
        assert!(
            d <= bound.max(1e-12),
            "published {published}: {d:e} > {bound:e}"
        );
    }
}

/// A 0.01 deg elevator pulse over one step grows, between 3 and 5 s, at the unstable root of
/// the linearized plant within 2 % (the fastest stable root, about -2 /s, has decayed by e^-6
/// at 3 s; the slow roots barely move alpha).
#[test]
fn analytic_elevator_pulse_grows_at_the_unstable_root() {
    let (json, sc) = bare(false);
    let lambda = unstable_root(&json, &sc);
    let a = alphas(&json, &sc, 0.01f64.to_radians(), 5.0);
    let at = |t: f64| a[(t / H).round() as usize] - a[0];
    let rate = (at(5.0).abs() / at(3.0).abs()).ln() / 2.0;
    println!("pulse growth {rate:.4} /s, unstable root {lambda:.4} /s");
    assert!(
        (rate / lambda - 1.0).abs() < 0.02,
        "{rate} against {lambda}"
    );
}

/// The wall the aerodynamics sees moves continuously: from the cold start, whose first
/// interval heats the skin by hundreds of kelvins, and from the default start (the fuel burn
/// moving the flight), no surface temperature changes between consecutive 0.01 s steps by more
/// than the fastest the skin can heat, the convective flux into the cold wall over the heat
/// capacity of the outer node alone (no conduction, no radiation), times the step. (Before,
/// the whole interval's rise arrived in one step.) The bare plant from the default start (SAS
/// off, constant mass) keeps its surface within `WALL_TOL_K` (1e-6 K) of where it started
/// over the 3 s: the coupled iterations stop when the wall's estimated distance from its
/// balance with the trimmed flight is below that, and the flight does not move.
#[test]
fn analytic_wall_temperatures_are_continuous_in_time() {
    let th = Thermal::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
    let c0 = th.layup().cells()[0];
    let cp_min = th.layup().materials()[c0.material]
        .specific_heat
        .table()
        .min_value();
    let capacity = c0.mass_kg_m2 * cp_min;
    let mut cold_sc = default_scenario();
    cold_sc.initial_thermal_state = "cold".into();
    let q_max = sim(DEFAULT_VEHICLE_JSON, &cold_sc)
        .outputs()
        .net_heat_flux
        .iter()
        .copied()
        .fold(0.0, f64::max);
    let heating_bound = q_max / capacity * H;
    let (_, bare_sc) = bare(false);
    for (name, sc, bound) in [
        ("cold", cold_sc, heating_bound),
        ("default", default_scenario(), heating_bound),
        ("default, bare plant", bare_sc, f64::INFINITY),
    ] {
        let mut s = sim(DEFAULT_VEHICLE_JSON, &sc);
        let first = s.outputs().surface_temperature;
        let mut prev = first;
        let (mut worst, mut drift) = (0.0f64, 0.0f64);
        for k in 0..300 {
            s.do_step(k as f64 * H, H, &Inputs::default()).unwrap();
            let now = s.outputs().surface_temperature;
            for ((a, b), c) in prev.iter().zip(&now).zip(&first) {
                worst = worst.max((b - a).abs());
                drift = drift.max((b - c).abs());
            }
            prev = now;
        }
        println!(
            "{name}: largest change per step {worst:.3e} K (bound {bound:.3e} K), from the \
             start {drift:.3e} K"
        );
        assert!(worst <= bound, "{name}: {worst} K > {bound} K");
        if name == "cold" {
            assert!(worst > 0.1, "the cold wall heats");
        }
        if name == "default, bare plant" {
            assert!(drift <= WALL_TOL_K, "{name}: {drift} K from the start");
        }
    }
}

/// The three starts: cold is the configuration's uniform wall; surface_equilibrium is a hot
/// skin over a structure at the initial temperature, balanced (its state stands still); a
/// soak of 0 s is the equilibrium itself, to the bit; an unknown name or a negative soak is
/// refused with a message naming the parameter.
#[test]
fn analytic_initial_thermal_states() {
    let start = |name: &str, soak: f64| {
        let mut sc = default_scenario();
        sc.initial_thermal_state = name.into();
        sc.initial_soak_time = soak;
        Simulation::new(DEFAULT_VEHICLE_JSON, &sc, 0.0)
    };
    let cold = start("cold", 0.0).unwrap();
    let o = cold.outputs();
    let t0 = o.surface_temperature[0];
    assert!(o.surface_temperature.iter().all(|t| *t == t0));
    assert!(o
        .structure_temperature
        .iter()
        .all(|t| (*t - t0).abs() < 1e-9));
    let eq = start("surface_equilibrium", 0.0).unwrap();
    let e = eq.outputs();
    for i in 0..10 {
        assert!(e.surface_temperature[i] > t0 + 300.0, "station {i} hot");
        assert!(
            e.structure_temperature[i] < t0 + 2.0,
            "station {i} structure cold"
        );
    }
    let default = sim(DEFAULT_VEHICLE_JSON, &default_scenario());
    assert_eq!(default.outputs().surface_temperature, e.surface_temperature);
    let soaked0 = start("soaked", 0.0).unwrap();
    assert_eq!(soaked0.outputs().trim_alpha, e.trim_alpha);
    assert_eq!(soaked0.outputs().surface_temperature, e.surface_temperature);
    for (name, soak, word) in [
        ("warm", 0.0, "initial_thermal_state"),
        ("soaked", -1.0, "initial_soak_time"),
        ("soaked", f64::NAN, "initial_soak_time"),
    ] {
        let err = start(name, soak).expect_err("refused").to_string();
        assert!(err.contains(word), "{err}");
    }
}

/// A soaked start of two hours begins with the first bending frequency within 0.3 % of where
/// a simulated two-hour cruise from the same trim ends (constant mass, the autopilot holding
/// the condition, 1 s communication steps), and with the structure as hot (within 3 K); the
/// frequency has fallen by a few percent from the equilibrium start (the modulus of
/// Ti-6Al-4V falls as it heats).
#[test]
#[ignore = "slow: a two-hour cruise (run in release by the test command)"]
fn analytic_soaked_start_matches_a_simulated_cruise() {
    let mut sc = default_scenario();
    sc.constant_mass = true;
    let mut cruise = sim(DEFAULT_VEHICLE_JSON, &sc);
    let omega_start = cruise.outputs().omega[0];
    for k in 0..7200 {
        cruise
            .do_step(k as f64, 1.0, &Inputs::default())
            .expect("cruise step");
    }
    let mut soaked_sc = sc.clone();
    soaked_sc.initial_thermal_state = "soaked".into();
    soaked_sc.initial_soak_time = 7200.0;
    let soaked = sim(DEFAULT_VEHICLE_JSON, &soaked_sc);
    let (c, s) = (cruise.outputs(), soaked.outputs());
    println!(
        "omega_1: start {omega_start:.5}, cruise end {:.5}, soaked {:.5} rad/s",
        c.omega[0], s.omega[0]
    );
    assert!((s.omega[0] / c.omega[0] - 1.0).abs() < 3e-3);
    assert!(s.omega[0] < 0.99 * omega_start, "the hot structure softens");
    for i in 0..10 {
        let (a, b) = (c.structure_temperature[i], s.structure_temperature[i]);
        assert!(
            (a - b).abs() < 3.0,
            "station {i}: cruise {a} K, soaked {b} K"
        );
    }
}
