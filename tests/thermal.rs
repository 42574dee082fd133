//! Integration tests of the three-layer TPS conduction model (`model::thermal`) against closed
//! forms (semi-infinite slab, lumped radiative heating, radiative equilibrium, energy
//! conservation) and Doman's (2007) case 1.
//!
//! Over 500 lines: one test file per subsystem (DESIGN.md), each test with its source.

use serde_json::{json, Value};
use HypersonicVehicle::model::config::{parse, DEFAULT_VEHICLE_JSON};
use HypersonicVehicle::model::constants::{K_PER_DEG_R, STEFAN_BOLTZMANN, W_M2_PER_BTU_FT2_S};
use HypersonicVehicle::model::error::ModelError;
use HypersonicVehicle::model::thermal::conduction;
use HypersonicVehicle::model::thermal::{ConstantFlux, Scheme, SurfaceHeating, Thermal};

/// Doman 2007 case 1: constant heating of 15 BTU/(ft^2 s).
const CASE1_FLUX_W_M2: f64 = 15.0 * W_M2_PER_BTU_FT2_S;
/// Doman 2007 case 1: emissivity 0.6.
const CASE1_EMISSIVITY: f64 = 0.6;
/// Initial wall temperature of the transient tests (K): a wall at room temperature.
const T_INITIAL_K: f64 = 300.0;

/// The shipped vehicle configuration.
fn default_doc() -> Value {
    parse(DEFAULT_VEHICLE_JSON).unwrap()
}

/// The shipped configuration with `edit` applied to its `"thermal"` section.
fn doc_with(edit: impl FnOnce(&mut Value)) -> Value {
    let mut doc = default_doc();
    edit(&mut doc["thermal"]);
    doc
}

/// A material with temperature-independent properties.
fn constant_material(name: &str, rho: f64, k: f64, cp: f64) -> Value {
    json!({
        "name": name, "solid_density_kg_m3": rho, "solid_volume_fraction": 1.0,
        "conductivity": { "temperature_k": [300.0], "w_m_k": [k] },
        "specific_heat": { "temperature_k": [300.0], "j_kg_k": [cp] }
    })
}

/// A one-station, one-layer wall of a constant-property material.
fn single_layer(
    rho: f64,
    k: f64,
    cp: f64,
    thickness_in: f64,
    nodes: usize,
    eps: f64,
    min_step: f64,
) -> Thermal {
    let doc = doc_with(|t| {
        t["emissivity"] = json!(eps);
        t["min_stable_step_s"] = json!(min_step);
        t["materials"] = json!([constant_material("m", rho, k, cp)]);
        t["layers"] = json!([{ "name": "slab", "material": "m", "thickness_in": thickness_in, "nodes": nodes }]);
        t["stations"] = json!([{ "surface": "lower", "station_ft": 50.0 }]);
    });
    Thermal::from_config(&doc).unwrap()
}

/// The shipped wall at a single station (lower surface, 50 ft: Doman 2007 case 1's point).
fn case1_wall() -> Thermal {
    let doc = doc_with(|t| t["stations"] = json!([{ "surface": "lower", "station_ft": 50.0 }]));
    Thermal::from_config(&doc).unwrap()
}

/// `th` stepped by the explicit scheme.
fn explicit(th: Thermal) -> Thermal {
    th.with_scheme(Scheme::Explicit).unwrap()
}

/// The model with each scheme: explicit, and implicit with its default sub-step.
fn both_schemes(th: Thermal) -> [(&'static str, Thermal); 2] {
    [("explicit", explicit(th.clone())), ("implicit", th)]
}

/// Radiative-equilibrium temperature (q / (eps sigma))^(1/4) with a 0 K sink (K).
fn radiative_equilibrium_k(q: f64, eps: f64) -> f64 {
    (q / (eps * STEFAN_BOLTZMANN)).powf(0.25)
}

/// erf(x) by its Maclaurin series (Abramowitz and Stegun 7.1.5), accurate to ~1e-12 for |x| <= 3.
fn erf(x: f64) -> f64 {
    let mut sum = 0.0;
    let mut term = x; // (-1)^n x^(2n+1) / n!
    for n in 0..200 {
        let contrib = term / (2 * n + 1) as f64;
        sum += contrib;
        if contrib.abs() < 1e-17 * sum.abs() {
            break;
        }
        term *= -x * x / (n + 1) as f64;
    }
    sum * 2.0 / std::f64::consts::PI.sqrt()
}

/// ierfc(z) = exp(-z^2)/sqrt(pi) - z erfc(z) (Carslaw and Jaeger, appendix II).
fn ierfc(z: f64) -> f64 {
    (-z * z).exp() / std::f64::consts::PI.sqrt() - z * (1.0 - erf(z))
}

/// Relative error of the temperature rise of the finite-volume solution against the
/// semi-infinite closed form. The scheme is second order in space (node on the face) and the
/// sub-steps are ~0.01 s against t >= 10 s; the measured worst case is 1.3e-4 (5 mm deep at
/// 10 s, where the profile is steepest relative to dx = 0.25 mm).
const SEMI_INFINITE_REL_TOL: f64 = 5e-4;

/// Constant flux q into a semi-infinite slab of constant properties (Carslaw and Jaeger 2.9):
/// T(x, t) - T0 = (2 q / k) sqrt(alpha t) ierfc(x / (2 sqrt(alpha t))); at the surface
/// 2 q sqrt(t / (pi k rho c)). Compared while the heat has not reached the back face
/// (4 sqrt(alpha t) = 63 mm < 100 mm at 100 s).
#[test]
fn analytic_semi_infinite_slab_constant_flux() {
    let (rho, k, cp) = (8000.0, 10.0, 500.0);
    let alpha = k / (rho * cp);
    let q = 1.0e5;
    let slab = single_layer(rho, k, cp, 0.1 / 0.0254, 400, 0.0, 1e-4);
    // Implicit in sub-steps of 0.01 s, about the explicit scheme's stable step on this grid
    // (dx = 0.25 mm), since the test resolves the first 10 s.
    let implicit = slab
        .clone()
        .with_scheme(Scheme::Implicit { max_step_s: 0.01 })
        .unwrap();
    for (name, th) in [("explicit", explicit(slab)), ("implicit", implicit)] {
        println!("{name}:");
        semi_infinite_check(&th, q, k, rho, cp, alpha);
    }
}

fn semi_infinite_check(th: &Thermal, q: f64, k: f64, rho: f64, cp: f64, alpha: f64) {
    let mut st = th.initial_state(T_INITIAL_K);
    let mut depth = vec![0.0; th.nodes_per_station()];
    th.layup().node_depths_m(&mut depth);
    let probe = 20; // node 20: 5.0 mm deep
    let mut t = 0.0;
    for &t_check in &[10.0, 25.0, 50.0, 100.0] {
        th.step(&mut st, t_check - t, &ConstantFlux(q)).unwrap();
        t = t_check;
        let wall = th.wall_temperatures_k(&st, 0).unwrap();
        let rise_surface = 2.0 * q * (t / (std::f64::consts::PI * k * rho * cp)).sqrt();
        let got = wall[0] - T_INITIAL_K;
        println!(
            "t = {t:5.1} s: surface rise {got:.3} K vs {rise_surface:.3} K ({:+.2e})",
            got / rise_surface - 1.0
        );
        assert!(
            (got / rise_surface - 1.0).abs() < SEMI_INFINITE_REL_TOL,
            "t = {t}: surface rise {got} vs {rise_surface}"
        );
        let r = (alpha * t).sqrt();
        let rise_probe = 2.0 * q / k * r * ierfc(depth[probe] / (2.0 * r));
        let got = wall[probe] - T_INITIAL_K;
        println!(
            "          5 mm deep rise {got:.3} K vs {rise_probe:.3} K ({:+.2e})",
            got / rise_probe - 1.0
        );
        assert!(
            (got / rise_probe - 1.0).abs() < SEMI_INFINITE_REL_TOL,
            "t = {t}: rise at {} m {got} vs {rise_probe}",
            depth[probe]
        );
        // The back face has not moved (the slab is still semi-infinite).
        assert!((wall[wall.len() - 1] - T_INITIAL_K).abs() < 1e-3);
    }
}

/// The radiative-equilibrium temperature of Doman 2007 case 1: (q / (eps sigma))^(1/4).
/// Doman 2007 quotes "about 2690 degR"; the rounding of that figure sets the tolerance.
const DOMAN_2007_2690_DEGR_REL_TOL: f64 = 2e-3;

#[test]
fn ref_doman_2007_case1_radiative_equilibrium_temperature() {
    let t_eq_deg_r = radiative_equilibrium_k(CASE1_FLUX_W_M2, CASE1_EMISSIVITY) / K_PER_DEG_R;
    // 2690 degR: Doman 2007 case 1.
    assert!(
        (t_eq_deg_r / 2690.0 - 1.0).abs() < DOMAN_2007_2690_DEGR_REL_TOL,
        "{t_eq_deg_r} degR"
    );
}

/// Explicit Euler in time at the caller's 0.01 s step against the exact time to 99 % of
/// equilibrium (~40 s): O(h) error, well under 0.1 %.
const LUMPED_TIME_REL_TOL: f64 = 1e-3;

/// A one-node (lumped) outer skin under case 1: C dT/dt = q - eps sigma T^4 integrates to
/// t(T) = C / (4 eps sigma Te^3) [ln((Te + T)/(Te - T)) + 2 atan(T/Te)] from T0 to T.
#[test]
fn analytic_lumped_skin_time_to_radiative_equilibrium() {
    let (rho, k, cp, thick_in) = (718.0, 2.0, 600.0, 0.5);
    let th = single_layer(rho, k, cp, thick_in, 1, CASE1_EMISSIVITY, 1e-3);
    let c = rho * cp * thick_in * 0.0254; // J/(m^2 K): the single node holds the whole layer
    let te = radiative_equilibrium_k(CASE1_FLUX_W_M2, CASE1_EMISSIVITY);
    let f = |t: f64| ((te + t) / (te - t)).ln() + 2.0 * (t / te).atan();
    let scale = c / (4.0 * CASE1_EMISSIVITY * STEFAN_BOLTZMANN * te.powi(3));
    let target = 0.99 * te;
    let t_exact = scale * (f(target) - f(T_INITIAL_K));
    let mut st = th.initial_state(T_INITIAL_K);
    let h = 0.01;
    let mut time = 0.0;
    let mut prev = T_INITIAL_K;
    let t_cross = loop {
        th.step(&mut st, h, &ConstantFlux(CASE1_FLUX_W_M2)).unwrap();
        time += h;
        let now = th.surface_temperature_k(&st, 0).unwrap();
        if now >= target {
            break time - h * (now - target) / (now - prev); // linear interpolation in the step
        }
        prev = now;
        assert!(time < 10.0 * t_exact, "never reached 99 % of equilibrium");
    };
    println!(
        "lumped 0.5 in skin: 99 % of {te:.1} K after {t_cross:.2} s (closed form {t_exact:.2} s)"
    );
    assert!((t_cross / t_exact - 1.0).abs() < LUMPED_TIME_REL_TOL);
}

/// Residual of the full-wall equilibrium after 30 time constants of the slowest mode (K).
const EQUILIBRIUM_TOL_K: f64 = 0.05;

/// With an insulated inner face the only steady state is the whole wall at the radiative
/// equilibrium temperature (energy balance q = eps sigma T^4): the shipped three-layer wall,
/// temperature-dependent properties, run until steady.
#[test]
fn analytic_full_wall_reaches_radiative_equilibrium() {
    for (name, th) in both_schemes(case1_wall()) {
        println!("{name}:");
        full_wall_equilibrium_check(&th);
    }
}

fn full_wall_equilibrium_check(th: &Thermal) {
    let te = radiative_equilibrium_k(CASE1_FLUX_W_M2, CASE1_EMISSIVITY);
    let mut st = th.initial_state(T_INITIAL_K);
    for _ in 0..300 {
        th.step(&mut st, 1000.0, &ConstantFlux(CASE1_FLUX_W_M2))
            .unwrap();
    }
    let wall = th.wall_temperatures_k(&st, 0).unwrap();
    println!(
        "full wall after 3e5 s: surface {:.3} K, structure {:.3} K, equilibrium {te:.3} K",
        wall[0],
        wall[wall.len() - 1]
    );
    for (j, t) in wall.iter().enumerate() {
        assert!(
            (t - te).abs() < EQUILIBRIUM_TOL_K,
            "node {j}: {t} K vs {te} K"
        );
    }
    let net = th
        .net_surface_flux_w_m2(&st, 0, &ConstantFlux(CASE1_FLUX_W_M2))
        .unwrap();
    // Net flux vanishes at equilibrium: 4 eps sigma Te^3 * residual ~ 455 W/m2/K * 0.05 K.
    assert!(net.abs() < 25.0, "net flux {net} W/m2");
}

/// Doman 2007 case 1 on the shipped wall: the outer layer reaches (quasi-)steady state, a large
/// temperature drop across the insulation, little rise in the structure. Prints the history.
/// Thresholds are the qualitative statements of Doman 2007 made numeric for the chosen layup.
#[test]
fn ref_doman_2007_case1_three_layer_history() {
    let th = case1_wall();
    let te = radiative_equilibrium_k(CASE1_FLUX_W_M2, CASE1_EMISSIVITY);
    let mut st = th.initial_state(T_INITIAL_K);
    let heating = ConstantFlux(CASE1_FLUX_W_M2);
    let (ins_first, ins_last) = {
        let cells = th.layup().cells();
        let first = cells.iter().position(|c| c.layer == 1).unwrap();
        let last = cells.iter().rposition(|c| c.layer == 1).unwrap();
        (first, last)
    };
    let mut t = 0.0;
    let mut t99 = None;
    println!("Doman 2007 case 1 (15 BTU/ft2/s, eps 0.6, 0 degR sink), lower surface 50 ft, from {T_INITIAL_K} K:");
    println!("   t (s)  surface degR  PM2000 mean  insulation outer/inner node  Ti mean (degR)");
    for &t_report in &[
        10.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1200.0, 1800.0, 3600.0,
    ] {
        while t < t_report {
            th.step(&mut st, 1.0, &heating).unwrap();
            t += 1.0;
            if t99.is_none() && th.surface_temperature_k(&st, 0).unwrap() >= 0.99 * te {
                t99 = Some(t);
            }
        }
        let wall = th.wall_temperatures_k(&st, 0).unwrap();
        println!(
            "  {t:6.0}  {:10.1}  {:10.1}  {:10.1} / {:8.1}  {:10.1}",
            wall[0] / K_PER_DEG_R,
            th.layer_mean_temperature_k(&st, 0, 0).unwrap() / K_PER_DEG_R,
            wall[ins_first] / K_PER_DEG_R,
            wall[ins_last] / K_PER_DEG_R,
            th.structure_mean_temperature_k(&st, 0).unwrap() / K_PER_DEG_R,
        );
        if t_report == 1800.0 {
            let rise = wall[0] - T_INITIAL_K;
            // Outer layer at steady state: within 2 % of radiative equilibrium (the loss into
            // the insulation is a few kW/m2 of the 170 kW/m2).
            assert!(
                (wall[0] / te - 1.0).abs() < 0.02,
                "surface {} K vs {te} K",
                wall[0]
            );
            // Large drop across the insulation: more than 80 % of the surface rise.
            assert!(wall[ins_first] - wall[ins_last] > 0.8 * rise);
            // Little rise in the structure: under 10 % of the surface rise.
            let ti = th.structure_mean_temperature_k(&st, 0).unwrap();
            assert!(ti - T_INITIAL_K < 0.1 * rise, "structure {ti} K");
        }
    }
    let report = th.step(&mut st, 1.0, &heating).unwrap();
    println!(
        "hot wall: stable step {:.3} s, {} sub-steps per 1 s step; worst case over the valid range {:.3} s",
        th.stable_dt_s(&st),
        report.max_substeps,
        th.worst_case_stable_dt_s()
    );
    let t99 = t99.expect("surface reached 99 % of equilibrium");
    println!(
        "surface within 1 % of {:.1} degR after {t99} s",
        te / K_PER_DEG_R
    );
}

/// Energy conservation to round-off: each face flux leaves one cell and enters the next, so
/// stored-energy change = absorbed - radiated. Round-off of ~1e4 enthalpy inversions, each
/// ~1e-16 of the stored ~1e7 J/m^2, against ~1e8 J/m^2 absorbed.
const ENERGY_ROUNDOFF_REL_TOL: f64 = 1e-12;

/// A Newtonian convective heating q = h (T_aw - T_w) (the default finite-difference
/// conductance of the trait is exercised).
struct Newtonian {
    h_w_m2_k: f64,
    t_aw_k: f64,
}

impl SurfaceHeating for Newtonian {
    fn convective_flux_w_m2(&self, _station: usize, t_wall_k: f64) -> f64 {
        self.h_w_m2_k * (self.t_aw_k - t_wall_k)
    }
}

#[test]
fn analytic_energy_conservation_to_roundoff() {
    for (name, th) in both_schemes(Thermal::from_config(&default_doc()).unwrap()) {
        println!("{name}:");
        energy_conservation_check(&th);
    }
}

fn energy_conservation_check(th: &Thermal) {
    let heatings: [&dyn SurfaceHeating; 2] = [
        &ConstantFlux(CASE1_FLUX_W_M2),
        &Newtonian {
            h_w_m2_k: 300.0,
            t_aw_k: 2400.0,
        },
    ];
    for heating in heatings {
        let mut st = th.initial_state(T_INITIAL_K);
        let e0: Vec<f64> = (0..th.station_count())
            .map(|i| th.stored_energy_j_m2(&st, i).unwrap())
            .collect();
        // Uneven communication steps, some below and some far above the stability limit.
        for k in 0..400 {
            th.step(&mut st, 0.05 + (k % 7) as f64 * 3.3, heating)
                .unwrap();
        }
        for (i, e0) in e0.iter().enumerate() {
            let stored = th.stored_energy_j_m2(&st, i).unwrap() - e0;
            let absorbed = th.absorbed_energy_j_m2(&st, i).unwrap();
            let radiated = th.radiated_energy_j_m2(&st, i).unwrap();
            let err = (stored - (absorbed - radiated)) / absorbed;
            if i == 2 {
                println!("station 2: absorbed {absorbed:.6e}, radiated {radiated:.6e}, stored {stored:.6e} J/m2, imbalance {err:+.2e}");
            }
            assert!(
                err.abs() < ENERGY_ROUNDOFF_REL_TOL,
                "station {i}: relative imbalance {err:e}"
            );
        }
    }
}

/// Absorbed energy of a constant flux must be q * dt exactly if the sub-steps land on dt:
/// round-off of summing a few hundred sub-steps.
const LANDING_REL_TOL: f64 = 1e-12;
/// Temperature difference between one coarse call (sub-steps at 0.9 of the limit) and many fine
/// calls: explicit Euler's O(h) time error over 100 s of case 1 heating.
const SUBSTEP_VS_FINE_TOL_K: f64 = 2.0;

/// A communication step far above the stability limit is sub-stepped, lands exactly on dt, and
/// agrees with many small calls.
#[test]
fn analytic_large_step_is_substepped() {
    let th = explicit(case1_wall());
    let heating = ConstantFlux(CASE1_FLUX_W_M2);
    let mut coarse = th.initial_state(T_INITIAL_K);
    let limit = th.stable_dt_s(&coarse);
    let dt = 100.0;
    let report = th.step(&mut coarse, dt, &heating).unwrap();
    assert!(
        report.max_substeps as f64 >= dt / limit,
        "{} sub-steps for limit {limit} s",
        report.max_substeps
    );
    let absorbed = th.absorbed_energy_j_m2(&coarse, 0).unwrap();
    assert!((absorbed / (CASE1_FLUX_W_M2 * dt) - 1.0).abs() < LANDING_REL_TOL);
    let mut fine = th.initial_state(T_INITIAL_K);
    for _ in 0..1000 {
        th.step(&mut fine, dt / 1000.0, &heating).unwrap();
    }
    let (a, b) = (
        th.wall_temperatures_k(&coarse, 0).unwrap(),
        th.wall_temperatures_k(&fine, 0).unwrap(),
    );
    for (j, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() < SUBSTEP_VS_FINE_TOL_K,
            "node {j}: {x} vs {y}"
        );
    }
    // Maximum principle: heated from outside, the wall stays between T0 and the surface value.
    assert!(a
        .iter()
        .all(|t| *t >= T_INITIAL_K - 1e-9 && *t <= a[0] + 1e-9));
}

/// The computed limit is real: a raw explicit step at 3x the limit breaks the discrete maximum
/// principle (a node overshoots its neighbours), one at 0.9x does not.
#[test]
fn analytic_step_above_limit_overshoots() {
    let th = single_layer(4000.0, 2.0, 500.0, 0.5, 10, 0.0, 1e-4);
    let mut wall = vec![T_INITIAL_K; th.nodes_per_station()];
    wall[5] = 400.0; // a hot spot inside the slab
    let limit = conduction::stable_dt_s(th.layup(), &wall, 0.0);
    let mut ok = wall.clone();
    conduction::explicit_step(th.layup(), &mut ok, 0.9 * limit, 0.0).unwrap();
    assert!(ok.iter().all(|t| (T_INITIAL_K..=400.0).contains(t)));
    let mut bad = wall.clone();
    conduction::explicit_step(th.layup(), &mut bad, 3.0 * limit, 0.0).unwrap();
    assert!(
        bad[5] < T_INITIAL_K,
        "the hot spot should overshoot below its cold neighbours: {}",
        bad[5]
    );
}

/// A wall whose worst-case limit is below min_stable_step_s is refused by the explicit scheme
/// with a clear message.
#[test]
fn impossible_stability_config_is_refused() {
    let doc = doc_with(|t| t["layers"][2]["nodes"] = json!(1000));
    // The implicit scheme has no stability limit: the same wall is accepted by it.
    assert!(Thermal::from_config(&doc).is_ok());
    match Thermal::from_config(&doc).and_then(|t| t.with_scheme(Scheme::Explicit)) {
        Err(ModelError::Config(m)) => {
            assert!(
                m.contains("min_stable_step_s") && m.contains("Ti-6Al-4V structure"),
                "{m}"
            );
        }
        other => panic!("expected a configuration error, got {other:?}"),
    }
}

#[test]
fn bad_configs_are_refused() {
    let cases: [fn(&mut Value); 8] = [
        |t| t["emissivity"] = json!(1.5),
        |t| t["unknown_key"] = json!(1),
        |t| t["layers"][0]["material"] = json!("unobtainium"),
        |t| t["layers"][1]["thickness_in"] = json!(-1.0),
        |t| t["stations"] = json!([]),
        |t| t["stations"][0]["surface"] = json!("side"),
        |t| t["materials"][0]["conductivity"]["w_m_k"] = json!([11.0]),
        |t| t["stability_safety_factor"] = json!(0.0),
    ];
    for (n, edit) in cases.iter().enumerate() {
        let doc = doc_with(edit);
        assert!(
            matches!(Thermal::from_config(&doc), Err(ModelError::Config(_))),
            "case {n} accepted"
        );
    }
}

/// (Explicit) a convective conductance too large for the grid is reported, not silently
/// sub-stepped to nothing; a wall leaving its valid temperature range is reported.
#[test]
fn runtime_limits_are_reported() {
    let th = explicit(case1_wall());
    let mut st = th.initial_state(T_INITIAL_K);
    let stiff = Newtonian {
        h_w_m2_k: 1.0e7,
        t_aw_k: 1000.0,
    };
    assert!(matches!(
        th.step(&mut st, 1.0, &stiff),
        Err(ModelError::InvalidInput(_))
    ));
    let mut st = th.initial_state(T_INITIAL_K);
    let melt = ConstantFlux(1.0e8);
    assert!(matches!(
        th.step(&mut st, 10.0, &melt),
        Err(ModelError::Envelope(_))
    ));
    assert!(th.step(&mut st, f64::NAN, &melt).is_err());
    assert!(th.step(&mut st, -1.0, &melt).is_err());
}

/// The state is plain data: it round-trips through a slice; a wrong length or a non-physical
/// temperature is refused.
#[test]
fn state_round_trips_through_slice() {
    let th = Thermal::from_config(&default_doc()).unwrap();
    let mut st = th.initial_state(T_INITIAL_K);
    th.step(&mut st, 30.0, &ConstantFlux(CASE1_FLUX_W_M2))
        .unwrap();
    let copy = th.state_from_slice(st.as_slice()).unwrap();
    assert_eq!(copy, st);
    assert_eq!(st.as_slice().len(), th.state_len());
    assert!(th.state_from_slice(&st.as_slice()[1..]).is_err());
    let mut bad = st.as_slice().to_vec();
    bad[0] = -5.0;
    assert!(th.state_from_slice(&bad).is_err());
}

/// Mass-weighted structure mean: the titanium layer's three equal cells give the arithmetic mean
/// of its nodes; a uniform wall gives its temperature. Stations are where the config put them.
#[test]
fn analytic_structure_mean_and_stations() {
    let th = Thermal::from_config(&default_doc()).unwrap();
    let st = th.initial_state(500.0);
    assert!((th.structure_mean_temperature_k(&st, 3).unwrap() - 500.0).abs() < 1e-12);
    let mut data = st.as_slice().to_vec();
    let n = th.nodes_per_station();
    data[n - 3] = 400.0;
    data[n - 2] = 500.0;
    data[n - 1] = 900.0;
    let st = th.state_from_slice(&data).unwrap();
    assert!((th.structure_mean_temperature_k(&st, 0).unwrap() - 600.0).abs() < 1e-12);
    // Shipped stations: lower surface 50 ft is the third (Doman 2007 case 1's point).
    let (upper, s_m) = th.station(2).unwrap();
    assert!(!upper && (s_m - 50.0 * 0.3048).abs() < 1e-12);
    assert!(th.station(th.station_count()).is_none());
    assert!(th.surface_temperature_k(&st, th.station_count()).is_err());
}

/// Self-convergence of the shipped grid: tripling every layer's node count changes the case-1
/// surface and structure temperatures after two hours by less than this (K), against rises of
/// ~1200 K and ~240 K (measured with the 4.5 in insulation: 0.0 K and 0.67 K): the shipped node
/// counts resolve the wall.
const GRID_CONVERGENCE_TOL_K: f64 = 1.0;

#[test]
fn regress_shipped_grid_is_resolved() {
    let run = |factor: usize| {
        let doc = doc_with(|t| {
            t["stations"] = json!([{ "surface": "lower", "station_ft": 50.0 }]);
            for l in 0..3 {
                let n = t["layers"][l]["nodes"].as_u64().unwrap() as usize;
                t["layers"][l]["nodes"] = json!(n * factor);
            }
            t["min_stable_step_s"] = json!(1e-3);
        });
        let th = Thermal::from_config(&doc).unwrap();
        let mut st = th.initial_state(T_INITIAL_K);
        th.step(&mut st, 7200.0, &ConstantFlux(CASE1_FLUX_W_M2))
            .unwrap();
        (
            th.surface_temperature_k(&st, 0).unwrap(),
            th.structure_mean_temperature_k(&st, 0).unwrap(),
        )
    };
    let (coarse, fine) = (run(1), run(3));
    println!(
        "7200 s: shipped grid surface {:.2} K, structure {:.2} K; 3x grid {:.2} K, {:.2} K",
        coarse.0, coarse.1, fine.0, fine.1
    );
    assert!((coarse.0 - fine.0).abs() < GRID_CONVERGENCE_TOL_K);
    assert!((coarse.1 - fine.1).abs() < GRID_CONVERGENCE_TOL_K);
}

/// Stations are independent walls: an unheated, non-radiating station keeps its temperature
/// exactly while its neighbours are heated, and each heated station absorbs its own h (T_aw - T).
#[test]
fn analytic_stations_are_independent() {
    use HypersonicVehicle::model::thermal::RecoveryHeating;
    let th = Thermal::from_config(&doc_with(|t| t["emissivity"] = json!(0.0))).unwrap();
    let n = th.station_count();
    let mut h = vec![150.0; n];
    h[0] = 0.0;
    let t_aw = vec![1800.0; n];
    let heating = RecoveryHeating {
        h_w_m2_k: &h,
        t_aw_k: &t_aw,
    };
    let mut st = th.initial_state(T_INITIAL_K);
    th.step(&mut st, 120.0, &heating).unwrap();
    assert!(th
        .wall_temperatures_k(&st, 0)
        .unwrap()
        .iter()
        .all(|t| *t == T_INITIAL_K));
    assert_eq!(th.absorbed_energy_j_m2(&st, 0).unwrap(), 0.0);
    for i in 1..n {
        assert!(th.surface_temperature_k(&st, i).unwrap() > T_INITIAL_K + 100.0);
        // Same heating, same wall: every heated station is bit-identical.
        assert_eq!(
            th.wall_temperatures_k(&st, i).unwrap(),
            th.wall_temperatures_k(&st, 1).unwrap()
        );
    }
}

/// Largest node-temperature error (K) of either scheme on the shipped grid over 600 s (at 1 s and
/// every minute) of case 1 heating and of a Newtonian heating from cold, in 1 s calls (the
/// vehicle's thermal interval), against backward Euler in 1 ms steps
/// (time error 500x below the implicit scheme's). The implicit scheme at its default sub-step
/// must be within IMPLICIT_VS_EXPLICIT of the explicit scheme's error ("the same accuracy").
const IMPLICIT_VS_EXPLICIT: f64 = 1.5;

#[test]
fn analytic_implicit_as_accurate_as_explicit() {
    let wall = case1_wall();
    let reference = wall
        .clone()
        .with_scheme(Scheme::Implicit { max_step_s: 1e-3 })
        .unwrap();
    let [(_, ex), (_, im)] = both_schemes(wall);
    // Case 1, and a Newtonian heating from cold like the vehicle's first seconds (300 kW/m2 at
    // the start, h = 150 W/m2/K).
    let newtonian = Newtonian {
        h_w_m2_k: 150.0,
        t_aw_k: 2300.0,
    };
    let heatings: [&dyn SurfaceHeating; 2] = [&ConstantFlux(CASE1_FLUX_W_M2), &newtonian];
    for heating in heatings {
        accuracy_check(&reference, &ex, &im, heating);
    }
}

fn accuracy_check(reference: &Thermal, ex: &Thermal, im: &Thermal, heating: &dyn SurfaceHeating) {
    let run = |th: &Thermal| {
        let mut st = th.initial_state(T_INITIAL_K);
        let mut history = Vec::new();
        for k in 1..=600 {
            th.step(&mut st, 1.0, heating).unwrap();
            if k == 1 || k % 60 == 0 {
                history.push(th.wall_temperatures_k(&st, 0).unwrap().to_vec());
            }
        }
        history
    };
    let exact = run(reference);
    let max_error = |th: &Thermal| {
        run(th)
            .iter()
            .zip(&exact)
            .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
            .fold(0.0, f64::max)
    };
    let (e_ex, e_im) = (max_error(ex), max_error(im));
    println!("largest node error over 600 s: explicit {e_ex:.3} K, implicit {e_im:.3} K");
    assert!(e_im <= IMPLICIT_VS_EXPLICIT * e_ex, "{e_im} K vs {e_ex} K");
}
