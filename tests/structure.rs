//! Integration tests of the assumed-modes structure through the public API.
//!
//! Over 500 lines: one test file per subsystem (DESIGN.md), each test with its source.

use nalgebra::{DMatrix, SymmetricEigen};
use serde_json::{json, Value};
use HypersonicVehicle::model::constants::{KG_PER_SLUG, M_PER_FT};
use HypersonicVehicle::model::deformation::BeamDeformation;
use HypersonicVehicle::model::structure::*;

/// Room (reference) temperature of the configured modulus relation (K), vehicle.json.
const T_REF_K: f64 = 293.15;
/// Mass per ft of span (slug/ft) -> kg per m of span.
const KG_M_PER_SLUG_FT: f64 = KG_PER_SLUG / M_PER_FT;

fn vehicle() -> Structure {
    Structure::default_vehicle().expect("shipped structure configuration is valid")
}

fn room() -> TemperatureProfile {
    TemperatureProfile::uniform(T_REF_K)
}

fn omegas(m: &Modes) -> Vec<f64> {
    m.omegas_rad_s().to_vec()
}

/// 1500 F in kelvin (Doman's (2007) hot structure).
const T_1500F_K: f64 = (1500.0 + 459.67) * 5.0 / 9.0;

/// The shipped vehicle's modes fully fuelled with the structure uniformly at `t_k` (K).
fn full_fuel_modes_at(s: &Structure, t_k: f64) -> Modes {
    s.solve_modes(
        s.fuel_capacity_kg_per_m(),
        &TemperatureProfile::uniform(t_k),
        None,
    )
    .expect("modes")
}

/// A structure section for a test beam: `mass` and `inertia` as (station ft, value) tables,
/// optional payload blocks (name, start ft, end ft, slug/ft).
fn beam_doc(
    basis: usize,
    retained: usize,
    mass: &[(f64, f64)],
    inertia: &[(f64, f64)],
    blocks: &[(&str, f64, f64, f64)],
) -> Value {
    let col = |t: &[(f64, f64)], k: usize| -> Vec<f64> {
        t.iter().map(|p| if k == 0 { p.0 } else { p.1 }).collect()
    };
    let payloads: Vec<Value> = blocks
        .iter()
        .map(|b| json!({"name": b.0, "start_ft": b.1, "end_ft": b.2, "mass_slug_per_ft": b.3}))
        .collect();
    json!({ "structure": {
        "length_ft": 100.0,
        "basis_functions": basis,
        "retained_modes": retained,
        "damping_ratio": 0.02,
        "quadrature_segments": 60,
        "quadrature_points": 6,
        "shape_grid_intervals": 400,
        "airframe": { "station_ft": col(mass, 0), "line_mass_slug_per_ft2": col(mass, 1) },
        "payloads": payloads,
        "fuel_tanks": [],
        "off_axis_pitch_inertia_slug_ft2_per_ft": 0.0,
        "section": { "station_ft": col(inertia, 0), "second_moment_ft4_per_ft": col(inertia, 1) },
        "material": {
            "name": "Ti-6Al-4V", "youngs_modulus_ref_gpa": 114.0,
            "reference_temperature_k": T_REF_K,
            // Straight line through two points: E falls by 5e-4 E_ref per K (test beams only).
            "modulus_curve": { "temperature_k": [T_REF_K, 1193.15], "youngs_modulus_gpa": [114.0, 62.7] },
            "valid_min_temperature_k": 150.0, "valid_max_temperature_k": 1144.0
        },
        "resolve": { "min_interval_s": 1.0, "fuel_change_kg_per_m": 5.0, "temperature_change_k": 2.0 }
    }})
}

fn uniform_beam(basis: usize, retained: usize, mass_slug_ft2: f64, i_ft3: f64) -> Structure {
    let doc = beam_doc(
        basis,
        retained,
        &[(0.0, mass_slug_ft2), (100.0, mass_slug_ft2)],
        &[(0.0, i_ft3), (100.0, i_ft3)],
        &[],
    );
    Structure::from_config(&doc).expect("uniform beam config")
}

/// beta_n L = (omega^2 m L^4 / EI)^(1/4) of a uniform beam.
fn beta_l(s: &Structure, omega: f64) -> f64 {
    let l = s.length_m();
    let m = s.line_mass_kg_m2(0.0, 0.5 * l).expect("line mass");
    let ei = s.bending_stiffness(&room(), 0.5 * l).expect("stiffness");
    (omega * omega * m * l.powi(4) / ei).powf(0.25)
}

/// Uniform free-free beam: beta L = 4.7300, 7.8532, 10.9956 (Blevins 1979,
/// table 8-1) within 0.1 %.
#[test]
fn analytic_uniform_beam_free_free_eigenvalues() {
    const ISSUE_TOL: f64 = 1e-3;
    let s = uniform_beam(8, 3, 3.0, 0.08);
    let modes = s.solve_modes(0.0, &room(), None).expect("modes");
    for (i, want) in [4.7300, 7.8532, 10.9956].iter().enumerate() {
        let got = beta_l(&s, modes.omega_rad_s(i));
        assert!(
            (got / want - 1.0).abs() < ISSUE_TOL,
            "mode {i}: beta L {got} vs {want}"
        );
    }
}

/// EI/m = 6.47e7 ft^4/s^2 on L = 100 ft gives omega_1 = 18 rad/s (a uniform-beam check of Doman's (2007) 18 rad/s, "uniform
/// beam check", to its 3 digits).
#[test]
fn ref_uniform_beam_check_18_rad_s() {
    const THREE_DIGITS: f64 = 5e-3;
    let e_psf = 114e9 / HypersonicVehicle::model::constants::PA_PER_PSF;
    // I = (EI/m) m / E with m = 3 slug/ft^2 (ft^4 per ft of span).
    let i_ft3 = 6.47e7 * 3.0 / e_psf;
    let s = uniform_beam(6, 1, 3.0, i_ft3);
    let w = s
        .solve_modes(0.0, &room(), None)
        .expect("modes")
        .omega_rad_s(0);
    assert!((w / 18.0 - 1.0).abs() < THREE_DIGITS, "omega_1 = {w}");
}

/// Frequencies scale as 1/sqrt(mass) and sqrt(E) (analytic: omega^2 = k/m for the same
/// shapes), on the non-uniform vehicle-like beam.
#[test]
fn analytic_frequencies_scale_with_mass_and_modulus() {
    // Round-off of the eigen-solution relative to the largest eigenvalue of the basis.
    const EIGEN_ROUND_OFF: f64 = 1e-8;
    let mass = [(0.0, 1.0), (40.0, 3.0), (100.0, 2.0)];
    let inertia = [(0.0, 0.01), (50.0, 0.08), (100.0, 0.02)];
    let build = |k: f64| {
        let m: Vec<(f64, f64)> = mass.iter().map(|p| (p.0, p.1 * k)).collect();
        Structure::from_config(&beam_doc(10, 3, &m, &inertia, &[])).expect("config")
    };
    let base = omegas(&build(1.0).solve_modes(0.0, &room(), None).expect("modes"));
    let heavy = omegas(&build(4.0).solve_modes(0.0, &room(), None).expect("modes"));
    // T where E(T) = 0.64 E_ref: 1 - 5e-4 (T - T_ref) = 0.64.
    let hot_t = T_REF_K + 0.36 / 5.0e-4;
    let hot = omegas(
        &build(1.0)
            .solve_modes(0.0, &TemperatureProfile::uniform(hot_t), None)
            .expect("modes"),
    );
    for i in 0..3 {
        assert!(
            (heavy[i] / base[i] - 0.5).abs() < EIGEN_ROUND_OFF,
            "mass scaling mode {i}"
        );
        assert!(
            (hot[i] / base[i] - 0.8).abs() < EIGEN_ROUND_OFF,
            "modulus scaling mode {i}"
        );
    }
}

/// Free-free natural frequencies of a beam by cubic Hermite finite elements (independent
/// reference; consistent mass, 4-point Gauss per element, error O(h^4)).
fn fe_frequencies(s: &Structure, elements: usize, count: usize) -> Vec<f64> {
    let gauss = [
        (-0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
        (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
        (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
        (0.861_136_311_594_052_6, 0.347_854_845_137_453_8),
    ];
    let l = s.length_m();
    let h = l / elements as f64;
    let n = 2 * (elements + 1);
    let mut mm = DMatrix::<f64>::zeros(n, n);
    let mut kk = DMatrix::<f64>::zeros(n, n);
    for e in 0..elements {
        for (g, wg) in gauss {
            let xi = 0.5 * (g + 1.0);
            let st = (e as f64 + xi) * h;
            let m = s.line_mass_kg_m2(0.0, st).expect("mass");
            let ei = s.bending_stiffness(&room(), st).expect("EI");
            let nv = [
                1.0 - 3.0 * xi * xi + 2.0 * xi.powi(3),
                h * (xi - 2.0 * xi * xi + xi.powi(3)),
                3.0 * xi * xi - 2.0 * xi.powi(3),
                h * (xi.powi(3) - xi * xi),
            ];
            let nc = [
                (-6.0 + 12.0 * xi) / (h * h),
                (-4.0 + 6.0 * xi) / h,
                (6.0 - 12.0 * xi) / (h * h),
                (-2.0 + 6.0 * xi) / h,
            ];
            let w = 0.5 * wg * h;
            for a in 0..4 {
                for b in 0..4 {
                    mm[(2 * e + a, 2 * e + b)] += w * m * nv[a] * nv[b];
                    kk[(2 * e + a, 2 * e + b)] += w * ei * nc[a] * nc[b];
                }
            }
        }
    }
    let chol = nalgebra::Cholesky::new(mm).expect("FE mass matrix positive definite");
    let lf = chol.l();
    let x = lf.solve_lower_triangular(&kk).expect("triangular solve");
    let a = lf
        .solve_lower_triangular(&x.transpose())
        .expect("triangular solve");
    let mut ev: Vec<f64> = SymmetricEigen::new((&a + a.transpose()) * 0.5)
        .eigenvalues
        .iter()
        .copied()
        .collect();
    ev.sort_by(f64::total_cmp);
    ev.iter()
        .skip(2)
        .take(count)
        .map(|l| l.max(0.0).sqrt())
        .collect()
}

/// A linearly tapered beam (not represented exactly by the uniform-beam basis): the Ritz
/// frequencies fall monotonically as basis functions are added (nested bases) and converge to
/// an independent 80-element finite-element solution.
#[test]
fn analytic_tapered_beam_converges_to_finite_elements() {
    // Ritz upper bounds can only fall as the basis grows; allow round-off.
    const MONOTONE_SLACK: f64 = 1e-9;
    // 0.1 % accuracy with the highest basis.
    const CONVERGED_TOL: f64 = 1e-3;
    let mass = [(0.0, 4.0), (100.0, 1.0)];
    let inertia = [(0.0, 0.12), (100.0, 0.03)];
    let make = |nb| Structure::from_config(&beam_doc(nb, 3, &mass, &inertia, &[])).expect("cfg");
    let reference = fe_frequencies(&make(4), 80, 3);
    let mut last: Option<Vec<f64>> = None;
    let mut errors = Vec::new();
    for nb in [3, 4, 6, 8, 12, 16] {
        let w = omegas(&make(nb).solve_modes(0.0, &room(), None).expect("modes"));
        if let Some(prev) = &last {
            for i in 0..3 {
                assert!(
                    w[i] <= prev[i] * (1.0 + MONOTONE_SLACK),
                    "nb {nb} mode {i} rose"
                );
            }
        }
        errors.push(
            (0..3)
                .map(|i| (w[i] / reference[i] - 1.0).abs())
                .fold(0.0, f64::max),
        );
        last = Some(w);
    }
    let final_err = errors.last().copied().unwrap_or(f64::NAN);
    assert!(
        final_err.abs() < CONVERGED_TOL,
        "errors by basis size {errors:?}"
    );
    assert!(
        errors[0] > 10.0 * final_err.abs(),
        "no convergence: {errors:?}"
    );
}

/// Fully fuelled mass 300 slug/ft, cg 55 ft aft of the nose, I_yy 5.0e5 slug ft^2/ft
/// (Parker et al. 2007; Doman 2007 for the cg).
#[test]
fn ref_vehicle_mass_properties_fully_fuelled() {
    // The configuration's values carry 5 significant digits.
    const MASS_TOL: f64 = 1e-4;
    const CG_TOL_FT: f64 = 0.01;
    const IYY_TOL: f64 = 1e-3;
    let s = vehicle();
    let mp = s
        .mass_properties(s.fuel_capacity_kg_per_m())
        .expect("mass properties");
    let mass_slug_ft = mp.mass_kg_per_m / KG_M_PER_SLUG_FT;
    let iyy = mp.iyy_kg_m2_per_m / (KG_PER_SLUG * M_PER_FT);
    assert!(
        (mass_slug_ft / 300.0 - 1.0).abs() < MASS_TOL,
        "mass {mass_slug_ft}"
    );
    assert!(
        (mp.cg_station_m / M_PER_FT - 55.0).abs() < CG_TOL_FT,
        "cg {}",
        mp.cg_station_m
    );
    assert!((iyy / 5.0e5 - 1.0).abs() < IYY_TOL, "iyy {iyy}");
}

/// Fuel burn: mass falls by exactly the fuel (analytic), and the empty vehicle is 200
/// slug/ft (the configured 100 slug/ft of LH2); the inertia falls with it.
#[test]
fn analytic_vehicle_mass_falls_with_fuel() {
    const ROUND_OFF: f64 = 1e-9;
    let s = vehicle();
    let cap = s.fuel_capacity_kg_per_m();
    assert!(
        (cap / KG_M_PER_SLUG_FT / 100.0 - 1.0).abs() < ROUND_OFF,
        "capacity {cap}"
    );
    let full = s.mass_properties(cap).expect("full");
    let empty = s.mass_properties(0.0).expect("empty");
    assert!(((full.mass_kg_per_m - empty.mass_kg_per_m) / cap - 1.0).abs() < ROUND_OFF);
    assert!(empty.iyy_kg_m2_per_m < full.iyy_kg_m2_per_m);
    assert!(s.mass_properties(-1.0).is_err());
    assert!(s.mass_properties(1.01 * cap).is_err());
    assert!(s.mass_properties(f64::NAN).is_err());
}

/// First bending frequency near 18 rad/s fully fuelled (Doman 2007, "Refined Structural
/// Model") and rising monotonically as the fuel burns (Doman 2007 conclusions: "frequencies
/// increase ... with fuel burn").
#[test]
fn ref_vehicle_first_bending_18_rad_s_rising_with_burn() {
    // The section stiffness was scaled to 18 rad/s; 1 % allows later retuning of the layout.
    const RETUNING_TOL: f64 = 0.01;
    let s = vehicle();
    let cap = s.fuel_capacity_kg_per_m();
    let mut prev = 0.0;
    for k in (0..=10).rev() {
        let w = s
            .solve_modes(cap * k as f64 / 10.0, &room(), None)
            .expect("modes")
            .omega_rad_s(0);
        if k == 10 {
            assert!((w / 18.0 - 1.0).abs() < RETUNING_TOL, "full omega_1 {w}");
        } else {
            assert!(w > prev, "omega_1 {w} did not rise at {k}/10 fuel");
        }
        prev = w;
    }
}

/// Fully fuelled frequency ratios of the published control-oriented model (Parker et al. 2007:
/// about 21.2, 53.9, 109.1 rad/s, i.e. omega_2/omega_1 = 2.55, omega_3/omega_1 = 5.15; marked
/// uncertain), within 3 %; a uniform free-free beam would give 2.757, 5.404.
#[test]
fn ref_vehicle_frequency_ratios_published() {
    // The published frequencies are given as "about" values: 3 %.
    const PUBLISHED_TOL: f64 = 0.03;
    let s = vehicle();
    let m = s
        .solve_modes(s.fuel_capacity_kg_per_m(), &room(), None)
        .expect("modes");
    let w = omegas(&m);
    for (i, want) in [(1, 2.55), (2, 5.15)] {
        let got = w[i] / w[0];
        assert!(
            (got / want - 1.0).abs() < PUBLISHED_TOL,
            "omega_{}/omega_1 = {got} vs {want}",
            i + 1
        );
    }
}

/// The mass change of the fuel burn: from full tanks to 2 % fuel (300 -> 202 slug/ft) omega_1
/// rises by 21.0 % (this configuration's choice of tanks, regression), close to the
/// sqrt(300/202) - 1 = 21.9 % of removing the same mass uniformly (the tanks span 72 % of the
/// length), and more than seven times the 2-3 % that two hours of heating take off
/// (Doman 2007), so the fuel state matters more than the temperature for the flexible modes.
#[test]
fn regress_fuel_burn_raises_first_bending() {
    // Recorded with the shipped configuration; round-off of the eigen-solution only, so a
    // change of the layout must re-record it.
    const RECORDED_RISE: f64 = 0.2105;
    const RECORD_TOL: f64 = 5e-4;
    // Doman's (2007) upper figure for two hours at Mach 8.
    const DOMAN_2007_THERMAL_DROP: f64 = 0.03;
    let s = vehicle();
    let cap = s.fuel_capacity_kg_per_m();
    let full = s
        .solve_modes(cap, &room(), None)
        .expect("full")
        .omega_rad_s(0);
    let low = s
        .solve_modes(0.02 * cap, &room(), None)
        .expect("2 %")
        .omega_rad_s(0);
    let rise = low / full - 1.0;
    assert!((rise - RECORDED_RISE).abs() < RECORD_TOL, "rise {rise}");
    let m_full = s.mass_properties(cap).expect("full").mass_kg_per_m;
    let m_low = s.mass_properties(0.02 * cap).expect("2 %").mass_kg_per_m;
    let uniform = (m_full / m_low).sqrt() - 1.0;
    assert!(
        (rise - uniform).abs() < 0.02,
        "rise {rise} vs uniform {uniform}"
    );
    assert!(rise > 7.0 * DOMAN_2007_THERMAL_DROP);
}

/// A uniform 1500 F structure (Doman 2007, "Temperature Effects") scales all frequencies by
/// sqrt(E(1500 F)/E_ref) and leaves the shapes (analytic: the same EI shape, scaled).
#[test]
fn analytic_uniform_1500f_lowers_by_sqrt_modulus_ratio() {
    const EIGEN_ROUND_OFF: f64 = 1e-8;
    let s = vehicle();
    let cold = full_fuel_modes_at(&s, T_REF_K);
    let hot = full_fuel_modes_at(&s, T_1500F_K);
    let ratio = s.modulus().ratio(T_1500F_K).sqrt();
    for i in 0..cold.count() {
        let r = hot.omega_rad_s(i) / cold.omega_rad_s(i);
        assert!(
            (r - ratio).abs() < EIGEN_ROUND_OFF,
            "mode {i}: {r} vs {ratio}"
        );
        assert!(
            (hot.shape(i, 20.0) - cold.shape(i, 20.0)).abs() < 1e-7,
            "shape {i} changed"
        );
    }
}

/// Measured dynamic modulus of Ti-6Al-4V (Fukuhara and Sanpei, J. Mater. Sci. Lett. 12, 1993,
/// 1122-1124; single digitised measurements, GPa, relative to their 103.34 GPa at 296 K): the
/// configured curve passes through them within their scatter, and it is not a straight line:
/// flat near room temperature, falling about twice as fast at 700-800 K.
#[test]
fn ref_titanium_modulus_follows_measured_curve() {
    // Scatter of the digitised points about a smooth curve (about 1 GPa of 100) plus the
    // digitisation itself.
    const MEASUREMENT_SCATTER: f64 = 0.015;
    const MEASURED_AT_296_K: f64 = 103.34;
    let s = vehicle();
    let m = s.modulus();
    for (t, e) in [
        (418.43, 98.7),
        (601.13, 90.532),
        (804.0, 78.213),
        (995.27, 70.201),
        (1087.35, 65.691),
    ] {
        let want = e / MEASURED_AT_296_K;
        let got = m.ratio(t);
        assert!(
            (got - want).abs() < MEASUREMENT_SCATTER,
            "{t} K: {got} vs {want}"
        );
    }
    let slope = |a: f64, b: f64| (m.ratio(a) - m.ratio(b)) / (b - a);
    assert!(slope(700.0, 800.0) > 1.5 * slope(296.3, 400.0));
    assert!(
        m.modulus_pa(1200.0).is_err(),
        "beyond the measured alpha-beta range"
    );
}

/// Doman 2007 ("Assumed Modes Method: Temperature Effects", "Thermal Modeling"): "~10 %
/// reduction in frequencies for a 'hot' structure", a uniform 1500 F titanium beam. The
/// measured Ti-6Al-4V curve gives E(1500 F) = 0.632 E_ref, so omega_1 falls by 20.5 %: about
/// twice the slide's figure, which this alloy's data reach near 725 K (845 F), not 1500 F. The
/// expected value is the data's; the slide is not reproduced (manual, "Structure", E(T)).
#[test]
fn ref_uniform_1500f_drop_from_titanium_data() {
    // The curve's uncertainty (about 1.5 % of E, ref_titanium_modulus_follows_measured_curve)
    // is half that in the frequency.
    const DATA_UNCERTAINTY: f64 = 0.0075;
    // 1 - sqrt(65.35 / 103.34): the measured curve interpolated at 1088.7 K.
    const DATA_DROP: f64 = 0.2048;
    let s = vehicle();
    let cold = full_fuel_modes_at(&s, T_REF_K).omega_rad_s(0);
    let hot = full_fuel_modes_at(&s, T_1500F_K).omega_rad_s(0);
    let drop = 1.0 - hot / cold;
    assert!((drop - DATA_DROP).abs() < DATA_UNCERTAINTY, "drop {drop}");
}

/// A hot aft section (thermal gradient) lowers the frequencies less than the uniform hot
/// structure and changes the shapes (Doman 2007: "spatially varying temperature will affect
/// mode shapes").
#[test]
fn analytic_temperature_gradient_changes_shapes() {
    const SHAPE_CHANGE_MIN: f64 = 1e-4;
    let s = vehicle();
    let l = s.length_m();
    let cold = s.solve_modes(0.0, &room(), None).expect("cold");
    let grad = TemperatureProfile::new(vec![0.0, l], vec![T_REF_K, 900.0]).expect("profile");
    let warm = s.solve_modes(0.0, &grad, None).expect("warm");
    let hot = s
        .solve_modes(0.0, &TemperatureProfile::uniform(900.0), None)
        .expect("hot");
    for i in 0..cold.count() {
        assert!(
            warm.omega_rad_s(i) < cold.omega_rad_s(i) && warm.omega_rad_s(i) > hot.omega_rad_s(i)
        );
    }
    let change = (warm.shape(0, l) - cold.shape(0, l)).abs();
    assert!(change > SHAPE_CHANGE_MIN, "tail deflection change {change}");
    assert!(s
        .solve_modes(0.0, &TemperatureProfile::uniform(2000.0), None)
        .is_err());
}

/// Gauss-Legendre integral of `f` over [0, L], split at every mass-distribution break.
fn integrate_over_layout(s: &Structure, f: impl Fn(f64) -> f64) -> f64 {
    let mut breaks = vec![0.0, s.length_m()];
    let layout = s.mass_layout();
    breaks.extend_from_slice(layout.airframe_kg_m2.stations_m());
    for b in layout.payloads.iter().chain(&layout.tanks_full) {
        breaks.extend([b.start_m, b.end_m]);
    }
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    let g = [
        (-0.774_596_669_241_483_4, 5.0 / 9.0),
        (0.0, 8.0 / 9.0),
        (0.774_596_669_241_483_4, 5.0 / 9.0),
    ];
    let mut sum = 0.0;
    for pair in breaks.windows(2) {
        let pieces = 40;
        let h = (pair[1] - pair[0]) / pieces as f64;
        for k in 0..pieces {
            let a = pair[0] + k as f64 * h;
            for (x, w) in g {
                sum += 0.5 * h * w * f(a + 0.5 * h * (x + 1.0));
            }
        }
    }
    sum
}

/// Mean axes: integral m phi_i ds = 0 and integral m s phi_i ds = 0 for every retained mode
/// (analytic: eigenvectors are mass-orthogonal to the rigid shapes in the basis), at full and
/// half fuel; relative to integral m |phi_i| ds and integral m |s - L/2| |phi_i| ds.
#[test]
fn analytic_mean_axes_condition() {
    // Limited by the Hermite interpolation of the shapes (400 intervals) in this check.
    const MEAN_AXES_TOL: f64 = 1e-6;
    let s = vehicle();
    let l = s.length_m();
    for fuel in [s.fuel_capacity_kg_per_m(), 0.5 * s.fuel_capacity_kg_per_m()] {
        let modes = s.solve_modes(fuel, &room(), None).expect("modes");
        let m = |x: f64| s.line_mass_kg_m2(fuel, x).expect("mass");
        for i in 0..modes.count() {
            let phi = |x: f64| modes.shape(i, x);
            let lin = integrate_over_layout(&s, |x| m(x) * phi(x));
            let lin_abs = integrate_over_layout(&s, |x| m(x) * phi(x).abs());
            let ang = integrate_over_layout(&s, |x| m(x) * (x - 0.5 * l) * phi(x));
            let ang_abs = integrate_over_layout(&s, |x| m(x) * (x - 0.5 * l).abs() * phi(x).abs());
            assert!(
                lin.abs() < MEAN_AXES_TOL * lin_abs,
                "mode {i}: sum m phi = {lin}"
            );
            assert!(
                ang.abs() < MEAN_AXES_TOL * ang_abs,
                "mode {i}: sum m s phi = {ang}"
            );
        }
    }
}

/// Nose normalisation phi_i(0) = +1 and generalized mass M_i = integral m phi_i^2 ds
/// (definition, Bolender 2009, eq. 26 applied to the mode).
#[test]
fn analytic_nose_normalisation_and_generalized_mass() {
    const INTERP_TOL: f64 = 1e-6;
    let s = vehicle();
    let fuel = s.fuel_capacity_kg_per_m();
    let modes = s.solve_modes(fuel, &room(), None).expect("modes");
    for i in 0..modes.count() {
        assert!(
            (modes.shape(i, 0.0) - 1.0).abs() < 1e-12,
            "mode {i} nose {}",
            modes.shape(i, 0.0)
        );
        let mi = integrate_over_layout(&s, |x| {
            s.line_mass_kg_m2(fuel, x).expect("mass") * modes.shape(i, x).powi(2)
        });
        assert!(
            (mi / modes.generalized_mass(i) - 1.0).abs() < INTERP_TOL,
            "mode {i}: {mi}"
        );
        assert!((modes.zeta(i) - 0.02).abs() < 1e-15);
    }
    assert!(modes.omega_rad_s(modes.count()).is_nan());
    assert!(modes.shape(modes.count(), 1.0).is_nan());
}

/// The Hermite-interpolated shape and slope on the 400-interval grid agree with a 20 000-
/// interval grid of the same solution (regression of the interpolation accuracy), and the
/// slope is the derivative of the shape (central differences).
#[test]
fn analytic_shape_interpolation_accuracy() {
    // Cubic Hermite error ~ h^4 phi''''/384 with h = 0.076 m and modes of <= 2 waves.
    const VALUE_TOL: f64 = 1e-7;
    const SLOPE_TOL: f64 = 1e-7;
    let coarse = vehicle();
    let mut doc = HypersonicVehicle::model::config::parse(
        HypersonicVehicle::model::config::DEFAULT_VEHICLE_JSON,
    )
    .expect("json");
    doc["structure"]["shape_grid_intervals"] = json!(20_000);
    let fine = Structure::from_config(&doc).expect("fine grid");
    let a = coarse.solve_modes(0.0, &room(), None).expect("coarse");
    let b = fine.solve_modes(0.0, &room(), None).expect("fine");
    let h = 1e-4;
    for i in 0..a.count() {
        for k in 0..97 {
            let st = 0.013 + k as f64 * 0.31;
            assert!(
                (a.shape(i, st) - b.shape(i, st)).abs() < VALUE_TOL,
                "shape {i} at {st}"
            );
            assert!(
                (a.slope(i, st) - b.slope(i, st)).abs() < SLOPE_TOL,
                "slope {i} at {st}"
            );
            let fd = (b.shape(i, st + h) - b.shape(i, st - h)) / (2.0 * h);
            assert!(
                (fd - b.slope(i, st)).abs() < SLOPE_TOL * 10.0,
                "fd slope {i} at {st}"
            );
        }
    }
}

/// Generalized forces (Bolender 2009, eq. 7): a point load F at the nose gives N_i = F phi_i(0) = F;
/// a uniform load over the whole body on the uniform beam gives N_i = f integral phi_i = 0
/// (mean axes with uniform mass); a load panel equals the point loads at its Gauss points.
#[test]
fn analytic_generalized_forces() {
    const ROUND_OFF: f64 = 1e-9;
    let s = vehicle();
    let modes = s.solve_modes(0.0, &room(), None).expect("modes");
    let n = modes.count();
    let mut out = vec![0.0; n];
    modes
        .generalized_forces(&[], &[(0.0, 1000.0)], &mut out)
        .expect("forces");
    for v in &out {
        assert!((v - 1000.0).abs() < ROUND_OFF * 1000.0);
    }
    let beam = uniform_beam(8, 3, 3.0, 0.08);
    let um = beam.solve_modes(0.0, &room(), None).expect("modes");
    let l = beam.length_m();
    let panels: Vec<(f64, f64, f64)> = (0..200)
        .map(|k| ((k as f64 + 0.5) * l / 200.0, l / 200.0, 500.0))
        .collect();
    let mut uo = vec![0.0; 3];
    um.generalized_forces(&panels, &[], &mut uo)
        .expect("forces");
    for (i, v) in uo.iter().enumerate() {
        // Scale: f L = 500 N/m^2 * 30.48 m; phi of order 1.
        assert!(v.abs() < 1e-6 * 500.0 * l, "mode {i}: {v}");
    }
    let (c, len, f) = (10.0, 2.0, -300.0);
    let d = len * 0.5 / 3f64.sqrt();
    let mut a = vec![0.0; n];
    let mut b = vec![0.0; n];
    modes
        .generalized_forces(&[(c, len, f)], &[], &mut a)
        .expect("forces");
    modes
        .generalized_forces(
            &[],
            &[(c - d, 0.5 * len * f), (c + d, 0.5 * len * f)],
            &mut b,
        )
        .expect("forces");
    for i in 0..n {
        assert!((a[i] - b[i]).abs() < ROUND_OFF * f.abs());
    }
    assert!(modes
        .generalized_forces(&[], &[], &mut vec![0.0; n + 1])
        .is_err());
}

/// Modal deformation: w(0) = sum eta_i (each mode is 1 at the nose), slope = sum phi_i' eta_i,
/// rates likewise; and the modal equation is in equilibrium at eta_i = N_i / (M_i omega_i^2).
#[test]
fn analytic_modal_deformation_and_equation() {
    const ROUND_OFF: f64 = 1e-12;
    let s = vehicle();
    let modes = s.solve_modes(0.0, &room(), None).expect("modes");
    let eta = [0.01, -0.004, 0.002];
    let eta_dot = [0.1, 0.2, -0.3];
    let def = ModalDeformation::new(&modes, &eta, &eta_dot);
    let nose = def.at(0.0);
    assert!((nose.w_m - 0.008).abs() < ROUND_OFF);
    assert!((nose.w_dot_m_s - 0.0).abs() < ROUND_OFF);
    let st = 21.0;
    let p = def.at(st);
    let slope: f64 = (0..3).map(|i| modes.slope(i, st) * eta[i]).sum();
    let w_dot: f64 = (0..3).map(|i| modes.shape(i, st) * eta_dot[i]).sum();
    assert!((p.slope - slope).abs() < ROUND_OFF && (p.w_dot_m_s - w_dot).abs() < ROUND_OFF);
    let forces = [1e4, -2e3, 5e2];
    let eq: Vec<f64> = (0..3)
        .map(|i| forces[i] / (modes.generalized_mass(i) * modes.omega_rad_s(i).powi(2)))
        .collect();
    let mut acc = [1.0; 3];
    modes
        .modal_accelerations(&eq, &[0.0; 3], &forces, &mut acc)
        .expect("acc");
    for a in acc {
        assert!(a.abs() < 1e-9, "equilibrium acceleration {a}");
    }
    assert!((modes.elastic_acceleration(0.0, &[1.0, 2.0, 3.0]) - 6.0).abs() < ROUND_OFF);
}

/// A 2 % fuel step: every mode matched to its predecessor (MAC > 0.999) and stiffer; an
/// untracked solution reports MAC = 1.
#[test]
fn regress_tracking_small_fuel_step() {
    const MAC_ROUND_OFF: f64 = 1e-9;
    let s = vehicle();
    let cap = s.fuel_capacity_kg_per_m();
    let a = s.solve_modes(cap, &room(), None).expect("modes");
    let b = s
        .solve_modes(0.98 * cap, &room(), Some(&a))
        .expect("tracked");
    for i in 0..a.count() {
        assert!(
            b.tracking_mac(i) > 1.0 - 1e-3,
            "mode {i} MAC {}",
            b.tracking_mac(i)
        );
        assert!(
            b.omega_rad_s(i) > a.omega_rad_s(i),
            "mode {i} did not stiffen with burn"
        );
    }
    assert!((a.tracking_mac(0) - 1.0).abs() < MAC_ROUND_OFF);
}

/// Fuel burn from full to empty in one step, the largest change the vehicle sees: every mode
/// is still matched to its predecessor (MAC near 1) and keeps its sign (nose = +1, tail of the
/// same sign as before).
#[test]
fn regress_tracking_full_to_empty_in_one_step() {
    // Fuel burn changes the shapes little (measured MAC > 0.95 on this layout).
    const SAME_SHAPE_MAC: f64 = 0.9;
    let s = vehicle();
    let l = s.length_m();
    let full = s
        .solve_modes(s.fuel_capacity_kg_per_m(), &room(), None)
        .expect("full");
    let empty = s.solve_modes(0.0, &room(), Some(&full)).expect("empty");
    for i in 0..full.count() {
        assert!(
            empty.tracking_mac(i) > SAME_SHAPE_MAC,
            "mode {i} MAC {}",
            empty.tracking_mac(i)
        );
        assert!(
            full.shape(i, l) * empty.shape(i, l) > 0.0,
            "mode {i} tail changed sign"
        );
        assert!(empty.omega_rad_s(i) > full.omega_rad_s(i));
    }
    let other = uniform_beam(6, 3, 1.0, 0.1);
    let m = other.solve_modes(0.0, &room(), None).expect("other");
    let wrong = uniform_beam(8, 3, 1.0, 0.1);
    assert!(
        wrong.solve_modes(0.0, &room(), Some(&m)).is_err(),
        "foreign previous accepted"
    );
}

/// Configuration errors are reported, never panics: unknown key, more retained modes than
/// basis functions, a negative line mass, stations out of order.
#[test]
fn contract_config_errors_reported() {
    let good = beam_doc(
        6,
        2,
        &[(0.0, 1.0), (100.0, 1.0)],
        &[(0.0, 0.1), (100.0, 0.1)],
        &[],
    );
    assert!(Structure::from_config(&good).is_ok());
    let mut bad = good.clone();
    bad["structure"]["unknown_key"] = json!(1);
    assert!(Structure::from_config(&bad).is_err());
    let mut bad = good.clone();
    bad["structure"]["retained_modes"] = json!(7);
    assert!(Structure::from_config(&bad).is_err());
    let mut bad = good.clone();
    bad["structure"]["airframe"]["line_mass_slug_per_ft2"] = json!([1.0, -1.0]);
    assert!(Structure::from_config(&bad).is_err());
    let mut bad = good.clone();
    bad["structure"]["section"]["station_ft"] = json!([100.0, 0.0]);
    assert!(Structure::from_config(&bad).is_err());
    let mut bad = good;
    bad["structure"]["material"]["modulus_curve"]["youngs_modulus_gpa"] = json!([114.0, -1.0]);
    assert!(Structure::from_config(&bad).is_err());
    assert!(Structure::from_config(&json!({})).is_err());
}

/// Uniform beam without off-axis inertia: cg at L/2 and I_yy = m L^3 / 12 per unit span
/// (analytic, slender rod).
#[test]
fn analytic_uniform_beam_mass_properties() {
    const ROUND_OFF: f64 = 1e-12;
    let s = uniform_beam(4, 1, 3.0, 0.08);
    let l = s.length_m();
    let m = s.line_mass_kg_m2(0.0, 1.0).expect("mass");
    let mp = s.mass_properties(0.0).expect("mass properties");
    assert!((mp.mass_kg_per_m / (m * l) - 1.0).abs() < ROUND_OFF);
    assert!((mp.cg_station_m / (0.5 * l) - 1.0).abs() < ROUND_OFF);
    assert!((mp.iyy_kg_m2_per_m / (m * l.powi(3) / 12.0) - 1.0).abs() < ROUND_OFF);
}

/// Doman 2007 ("Plant Characteristics: Heating Effects"): a 125 F temperature rise "predicts 3%
/// change in frequency". From room temperature the measured Ti-6Al-4V curve is flat (E falls
/// 1.9 % by 362.6 K), so omega_1 falls by 0.96 %: the slide's 3 % is not reproduced (it would need
/// E to fall 6 % in 69 K, 8.7e-4 per K, steeper than the curve anywhere below 1100 K).
#[test]
fn ref_doman_2007_frequency_drop_for_125f_rise() {
    // The curve's uncertainty near room temperature (about 1 % of E) is half that in omega.
    const DATA_UNCERTAINTY: f64 = 0.005;
    // 1 - sqrt(E(362.6 K)/E(296.3 K)) of the measured curve, interpolated.
    const DATA_DROP: f64 = 0.0096;
    const ROUND_OFF: f64 = 1e-8;
    let s = vehicle();
    let cold = full_fuel_modes_at(&s, T_REF_K).omega_rad_s(0);
    let rise_k = 125.0 * 5.0 / 9.0;
    let warm = full_fuel_modes_at(&s, T_REF_K + rise_k).omega_rad_s(0);
    let drop = 1.0 - warm / cold;
    assert!((drop - (1.0 - s.modulus().ratio(T_REF_K + rise_k).sqrt())).abs() < ROUND_OFF);
    assert!((drop - DATA_DROP).abs() < DATA_UNCERTAINTY, "drop {drop}");
}

/// A frequency veering: a heavy, stiff hub at mid-length carries two nearly identical arms,
/// whose local bending modes (modes 3 and 4, about 245 and 256 rad/s) are weakly coupled.
/// Moving 4 slug/ft of mass from the front arm to the rear arm swaps which arm's mode is the
/// lower. Tracked, each slot keeps its arm (MAC near 1, the slot frequencies swap against the
/// sorted solution) and its sign; the untracked sorted solution jumps to the other arm.
#[test]
fn analytic_tracking_through_frequency_veering() {
    // Weak hub coupling leaves the localised modes of the two cases correlated > 0.9.
    const SAME_SHAPE_MAC: f64 = 0.9;
    let mass = [(0.0, 1.0), (100.0, 1.0)];
    let inertia = [
        (0.0, 0.1),
        (40.0, 0.1),
        (40.01, 100.0),
        (59.99, 100.0),
        (60.0, 0.1),
        (100.0, 0.1),
    ];
    let make = |front: f64, rear: f64| {
        let blocks = [
            ("hub", 40.0, 60.0, 2000.0),
            ("front", 0.0, 40.0, front),
            ("rear", 60.0, 100.0, rear),
        ];
        Structure::from_config(&beam_doc(20, 4, &mass, &inertia, &blocks)).expect("config")
    };
    let a = make(4.0, 0.0)
        .solve_modes(0.0, &room(), None)
        .expect("front heavy");
    let b = make(0.0, 4.0);
    let tracked = b.solve_modes(0.0, &room(), Some(&a)).expect("tracked");
    let sorted = b.solve_modes(0.0, &room(), None).expect("sorted");
    // Mass-blind shape correlation on a grid, signed.
    let corr = |x: &Modes, i: usize, y: &Modes, j: usize| {
        let (mut xy, mut xx, mut yy) = (0.0, 0.0, 0.0);
        for k in 0..=300 {
            let st = k as f64 * x.length_m() / 300.0;
            let (p, q) = (x.shape(i, st), y.shape(j, st));
            xy += p * q;
            xx += p * p;
            yy += q * q;
        }
        xy / (xx * yy).sqrt()
    };
    for i in 0..4 {
        assert!(
            tracked.tracking_mac(i) > SAME_SHAPE_MAC,
            "slot {i} MAC {}",
            tracked.tracking_mac(i)
        );
        assert!(
            corr(&a, i, &tracked, i) > SAME_SHAPE_MAC,
            "slot {i} lost its shape or sign"
        );
        assert!((tracked.shape(i, 0.0).abs() - 1.0).abs() < 1e-12);
    }
    // The pair swapped: slot 2 holds the higher frequency now, and the sorted slot 2 is the
    // other arm's mode.
    assert!(tracked.omega_rad_s(2) > tracked.omega_rad_s(3));
    assert_eq!(tracked.omega_rad_s(2), sorted.omega_rad_s(3));
    assert!(
        corr(&a, 2, &sorted, 2).abs() < 0.5,
        "the sorted mode 3 did not change arm"
    );
}

/// The shipped discretisation (12 basis functions, 40 x 6 Gauss points) is converged: 40 basis
/// functions and 200 x 8 points change the retained frequencies by less than 0.1 % (the
/// accuracy asked of the uniform beam), full and empty.
#[test]
fn analytic_vehicle_discretisation_converged() {
    const ISSUE_TOL: f64 = 1e-3;
    let coarse = vehicle();
    let mut doc = HypersonicVehicle::model::config::parse(
        HypersonicVehicle::model::config::DEFAULT_VEHICLE_JSON,
    )
    .expect("json");
    doc["structure"]["basis_functions"] = json!(40);
    doc["structure"]["quadrature_segments"] = json!(200);
    doc["structure"]["quadrature_points"] = json!(8);
    let fine = Structure::from_config(&doc).expect("fine");
    for fuel in [coarse.fuel_capacity_kg_per_m(), 0.0] {
        let a = omegas(&coarse.solve_modes(fuel, &room(), None).expect("coarse"));
        let b = omegas(&fine.solve_modes(fuel, &room(), None).expect("fine"));
        for i in 0..3 {
            assert!(
                (a[i] / b[i] - 1.0).abs() < ISSUE_TOL,
                "mode {i}: {} vs {}",
                a[i],
                b[i]
            );
        }
    }
}

/// Re-solve policy of vehicle.json (1 s, 5 kg/m, 2 K): due only after the interval and when a
/// threshold is reached (definition).
#[test]
fn analytic_resolve_policy() {
    let p = vehicle().resolve_policy();
    assert!(!p.due(0.5, 100.0, 100.0), "before the interval");
    assert!(!p.due(2.0, 1.0, 0.5), "below both thresholds");
    assert!(p.due(2.0, 5.0, 0.0) && p.due(2.0, 0.0, -2.5));
}

/// Stations outside [0, L] are clamped to the ends and a NaN station gives NaN, never a panic.
#[test]
fn analytic_shape_outside_body_clamped() {
    let s = vehicle();
    let m = s.solve_modes(0.0, &room(), None).expect("modes");
    let l = s.length_m();
    assert_eq!(m.shape(0, -5.0), m.shape(0, 0.0));
    assert_eq!(m.slope(1, l + 3.0), m.slope(1, l));
    assert!(m.shape(0, f64::NAN).is_nan() && m.slope(0, f64::NAN).is_nan());
    let def = ModalDeformation::new(&m, &[0.1], &[]);
    assert_eq!(
        def.at(10.0).w_m,
        0.0,
        "modes beyond eta_dot's length are ignored"
    );
}
