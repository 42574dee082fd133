//! Integration tests of the scramjet through the public API.
//!
//! The forebody flow is built here from the oblique-shock relations (NACA 1135 eqs. 128-150)
//! for the rigid AFRL vehicle of Doman 2007: a straight lower forebody at tau_1L = 6 deg to the
//! body axis, L_f = 47 ft, inlet height h_i = 3.5 ft, cowl lip h_i below the end of the ramp,
//! cg 55 ft aft of the nose on the body reference line. Freestream from the US76 layer
//! equations at 85 000 ft.
//!
//! Over 500 lines: one test file per subsystem (DESIGN.md), each test with its source.

#[path = "support/published.rs"]
mod published;

use HypersonicVehicle::model::config::{parse, DEFAULT_VEHICLE_JSON};
use HypersonicVehicle::model::constants::{
    AIR_MOLAR_MASS_US76, G0_M_S2, GAMMA_AIR, H2_LHV_J_KG, H2_STOICH_FUEL_AIR, M_PER_FT, N_PER_LBF,
    RAD_PER_DEG, R_AIR, R_UNIVERSAL_US76,
};
use HypersonicVehicle::model::error::ModelError;
use HypersonicVehicle::model::flow::{FlowState, ForebodyFlow};
use HypersonicVehicle::model::gas::isentropic;
use HypersonicVehicle::model::propulsion::{
    Engine, EngineGeometry, EngineInputs, EngineOutputs, InletRegime,
};

const G: f64 = GAMMA_AIR;
/// Doman 2007 "Vehicle Configuration": forebody 47 ft, lower forebody 6 deg, inlet 3.5 ft,
/// cg 55 ft from the nose.
const L_F_FT: f64 = 47.0;
const TAU_1L_DEG: f64 = 6.0;
const H_I_FT: f64 = 3.5;
const X_CG_FT: f64 = 55.0;
/// Trim of the control-oriented model (Parker et al. 2007, as read from public MATLAB implementations of
/// Parker et al.): 85 000 ft, V = 7702.08 ft/s, alpha = 1.5153 deg, phi = 0.2514.
const TRIM_ALT_FT: f64 = published::ALTITUDE_FT;
const TRIM_V_FT_S: f64 = published::VELOCITY_FT_S;
const TRIM_ALPHA_DEG: f64 = published::ALPHA_DEG;
const TRIM_PHI: f64 = published::EQUIVALENCE_RATIO;
/// Round-off of a chain of a few dozen floating-point operations on O(1e5) quantities.
const CONSERVATION_TOL: f64 = 1e-10;

/// US76 first stratospheric layer 20-32 km geopotential (NOAA-S/T 76-1562, table 4): base
/// T = 216.65 K, p = 5474.89 Pa at 20 km, lapse +1 K/km.
fn us76(alt_geometric_m: f64) -> (f64, f64) {
    let r0 = 6_356_766.0;
    let h = r0 * alt_geometric_m / (r0 + alt_geometric_m);
    let t = 216.65 + 1e-3 * (h - 20_000.0);
    let expo = G0_M_S2 * AIR_MOLAR_MASS_US76 / (R_UNIVERSAL_US76 * 1e-3);
    (t, 5_474.89 * (216.65 / t).powf(expo))
}

/// tan(theta) of the theta-beta-M relation (NACA 1135 eq. 138).
fn tan_deflection(m: f64, beta: f64) -> f64 {
    let s2 = (m * beta.sin()).powi(2);
    2.0 / beta.tan() * (s2 - 1.0) / (m * m * (G + (2.0 * beta).cos()) + 2.0)
}

/// Weak oblique shock: (beta, state behind). Bisection between the Mach angle and the
/// angle of maximum deflection (found by golden-section search).
fn oblique(up: &FlowState, theta: f64) -> (f64, FlowState) {
    let m = up.mach;
    let (mut a, mut b) = ((1.0 / m).asin(), std::f64::consts::FRAC_PI_2);
    for _ in 0..200 {
        let c = b - 0.618_033_988_75 * (b - a);
        let d = a + 0.618_033_988_75 * (b - a);
        if tan_deflection(m, c) > tan_deflection(m, d) {
            b = d
        } else {
            a = c
        }
    }
    let (mut lo, mut hi) = ((1.0 / m).asin(), 0.5 * (a + b));
    assert!(tan_deflection(m, hi) > theta.tan(), "detached");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if tan_deflection(m, mid) < theta.tan() {
            lo = mid
        } else {
            hi = mid
        }
    }
    let beta = 0.5 * (lo + hi);
    let mn1 = m * beta.sin();
    let p21 = 1.0 + 2.0 * G / (G + 1.0) * (mn1 * mn1 - 1.0);
    let r21 = (G + 1.0) * mn1 * mn1 / ((G - 1.0) * mn1 * mn1 + 2.0);
    let mn2 = ((1.0 + 0.5 * (G - 1.0) * mn1 * mn1) / (G * mn1 * mn1 - 0.5 * (G - 1.0))).sqrt();
    let m2 = mn2 / (beta - theta).sin();
    (beta, FlowState::air(up.p_pa * p21, up.t_k * p21 / r21, m2))
}

/// Forebody flow of the rigid vehicle at freestream `fs` and angle of attack `alpha`.
fn forebody(fs: FlowState, alpha: f64) -> ForebodyFlow {
    let tau = TAU_1L_DEG * RAD_PER_DEG;
    let delta = tau + alpha;
    let (beta, behind) = oblique(&fs, delta);
    // lip in body coordinates (s aft, z down), rotated nose-up by alpha into wind axes
    let (s, z) = (L_F_FT * M_PER_FT, (L_F_FT * tau.tan() + H_I_FT) * M_PER_FT);
    let (sa, ca) = alpha.sin_cos();
    ForebodyFlow {
        freestream: fs,
        at_inlet: behind,
        shock_angle_rad: beta,
        ramp_angle_rad: delta,
        lip_x_m: s * ca - z * sa,
        lip_z_m: s * sa + z * ca,
        inlet_height_m: H_I_FT * M_PER_FT * tau.cos(),
    }
}

fn trim_freestream() -> FlowState {
    let (t, p) = us76(TRIM_ALT_FT * M_PER_FT);
    let a = (G * R_AIR * t).sqrt();
    FlowState::air(p, t, TRIM_V_FT_S * M_PER_FT / a)
}

fn geometry() -> EngineGeometry {
    EngineGeometry::rigid(
        L_F_FT * M_PER_FT,
        TAU_1L_DEG * RAD_PER_DEG,
        X_CG_FT * M_PER_FT,
        H_I_FT * M_PER_FT,
    )
}

fn inputs(fs: FlowState, alpha_deg: f64, phi: f64) -> EngineInputs {
    EngineInputs {
        forebody: forebody(fs, alpha_deg * RAD_PER_DEG),
        alpha_rad: alpha_deg * RAD_PER_DEG,
        equivalence_ratio: phi,
        diffuser_area_ratio: 1.0,
        geometry: geometry(),
        duct_state: None,
    }
}

fn engine() -> Engine {
    Engine::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap()
}

fn trim() -> (Engine, EngineInputs, EngineOutputs) {
    let e = engine();
    let inp = inputs(trim_freestream(), TRIM_ALPHA_DEG, TRIM_PHI);
    let out = e.evaluate(&inp).unwrap();
    (e, inp, out)
}

/// Freestream at the trim condition: q = 2000 psf (Doman 2007; Bolender 2009), to 0.5 % (the trim
/// speed is quoted for q = 2000 psf; US76 density at 85 000 ft rounds it).
#[test]
fn ref_trim_freestream_dynamic_pressure() {
    let q_psf = trim_freestream().dynamic_pressure_pa() / (N_PER_LBF / (M_PER_FT * M_PER_FT));
    assert!((q_psf / 2_000.0 - 1.0).abs() < 5e-3, "q = {q_psf} psf");
}

/// Mass conservation: air in + fuel = rho_e V_e A_e at the nozzle exit.
#[test]
fn analytic_mass_conservation() {
    let (_, _, o) = trim();
    let out = o.exit.rho_kg_m3 * o.exit.v_m_s * o.exit_area_m;
    let expect = o.captured_mass_flow_kg_s + o.fuel_mass_flow_kg_s;
    assert!(
        (out / expect - 1.0).abs() < CONSERVATION_TOL,
        "{out} vs {expect}"
    );
    assert!((o.exit_mass_flow_kg_s / expect - 1.0).abs() < CONSERVATION_TOL);
    // fuel = phi f_st mdot_air with the default hydrogen constants
    let f = o.fuel_mass_flow_kg_s / o.captured_mass_flow_kg_s;
    assert!((f / (TRIM_PHI * H2_STOICH_FUEL_AIR) - 1.0).abs() < CONSERVATION_TOL);
}

/// Energy: total-enthalpy rise from inlet to nozzle exit = eta mdot_f LHV (adiabatic
/// diffuser and nozzle, heat release only in the combustor), below choking.
#[test]
fn analytic_energy_conservation() {
    let (e, inp, o) = trim();
    assert!(!o.choked);
    let cp = G * R_AIR / (G - 1.0);
    let t0 = |s: &FlowState| s.t_k * isentropic::total_temperature_ratio(s.mach, G);
    let rise = cp
        * (o.exit_mass_flow_kg_s * t0(&o.exit)
            - o.captured_mass_flow_kg_s * t0(&inp.forebody.at_inlet));
    let released = e.params.combustion_efficiency * o.fuel_mass_flow_kg_s * H2_LHV_J_KG;
    assert!(
        (rise / released - 1.0).abs() < CONSERVATION_TOL,
        "{rise} vs {released}"
    );
    assert!((o.heat_release_w / released - 1.0).abs() < CONSERVATION_TOL);
}

/// Thrust at the control-oriented model's trim (Mach 7.85, 85 000 ft, alpha 1.5153 deg,
/// phi 0.2514). Reference: in trim thrust balances drag, and for this vehicle at q = 2000 psf
/// that is of order 10^3 lbf per ft of span ("a few thousand lbf per ft" at the published trim;
/// Doman 2007 reference area and lift/drag levels). This model's geometry-derived constants
/// (nozzle area ratio, efficiency) are not those of the published model, so the band is an
/// order-of-magnitude check: 1 000 - 10 000 lbf/ft.
#[test]
fn ref_thrust_order_at_trim() {
    let (_, _, o) = trim();
    let t_lbf_ft = o.thrust_n_per_m / (N_PER_LBF / M_PER_FT);
    eprintln!(
        "trim: thrust {t_lbf_ft:.0} lbf/ft, mdot {:.1} slug/s/ft, regime {:?}, capture {:.4}, \
         M2 {:.3} M3 {:.3} Me {:.3} T02 {:.0} K T03 {:.0} K pe {:.0} Pa, moment {:.0} lbf ft/ft",
        o.captured_mass_flow_kg_s / 14.593_902_937 * M_PER_FT,
        o.regime,
        o.capture_ratio,
        o.combustor_entry.mach,
        o.combustor_exit.mach,
        o.exit.mach,
        o.combustor_entry_t0_k,
        o.combustor_exit_t0_k,
        o.exit.p_pa,
        o.moment_nm_per_m / N_PER_LBF,
    );
    assert!(
        t_lbf_ft > 1_000.0 && t_lbf_ft < 10_000.0,
        "thrust {t_lbf_ft} lbf/ft"
    );
}

/// Thrust rises strictly with equivalence ratio up to the choking point.
#[test]
fn analytic_thrust_monotonic_in_phi_below_choking() {
    let e = engine();
    let mut last = f64::NEG_INFINITY;
    let mut n = 0;
    for i in 0..=40 {
        let phi = 0.025 * i as f64;
        let o = e
            .evaluate(&inputs(trim_freestream(), TRIM_ALPHA_DEG, phi))
            .unwrap();
        if o.choked {
            break;
        }
        assert!(
            o.thrust_n_per_m > last,
            "phi {phi}: {} <= {last}",
            o.thrust_n_per_m
        );
        last = o.thrust_n_per_m;
        n += 1;
    }
    assert!(n > 10, "only {n} unchoked points");
}

/// Captured mass flow is continuous where the bow shock crosses the lip: find the Mach number
/// of shock-on-lip by bisection and compare both sides 1e-7 apart in Mach. The jump must be of
/// the order of the step (relative slope of mdot in Mach is O(1)).
#[test]
fn analytic_capture_continuous_across_spillage_boundary() {
    let e = engine();
    let (t, p) = us76(TRIM_ALT_FT * M_PER_FT);
    let at = |m: f64| e.evaluate(&inputs(FlowState::air(p, t, m), TRIM_ALPHA_DEG, TRIM_PHI));
    let (mut lo, mut hi) = (6.0, 14.0);
    assert_eq!(at(lo).unwrap().regime, InletRegime::Spillage);
    assert_eq!(at(hi).unwrap().regime, InletRegime::ShockInside);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if at(mid).unwrap().regime == InletRegime::Spillage {
            lo = mid
        } else {
            hi = mid
        }
    }
    let dm = 1e-7;
    let below = at(lo - dm).unwrap();
    let above = at(hi + dm).unwrap();
    eprintln!("shock-on-lip Mach {lo:.6} at alpha {TRIM_ALPHA_DEG} deg");
    assert_eq!(below.regime, InletRegime::Spillage);
    assert_eq!(above.regime, InletRegime::ShockInside);
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    // per unit Mach the capture changes by O(1/M); a jump would be O(1)
    assert!(rel(above.captured_mass_flow_kg_s, below.captured_mass_flow_kg_s) < 1e-5);
    assert!(rel(above.thrust_n_per_m, below.thrust_n_per_m) < 1e-5);
    // the same by angle of attack at Mach 11 (at Mach 7.85 the shock stays forward of the
    // lip for every attached-shock alpha)
    let fs = FlowState::air(p, t, 11.0);
    let at_a = |a: f64| e.evaluate(&inputs(fs, a, TRIM_PHI)).unwrap();
    let (mut lo, mut hi) = (TRIM_ALPHA_DEG, TRIM_ALPHA_DEG + 10.0);
    let reg_lo = at_a(lo).regime;
    assert_ne!(reg_lo, at_a(hi).regime);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if at_a(mid).regime == reg_lo {
            lo = mid
        } else {
            hi = mid
        }
    }
    let (a, b) = (at_a(lo - 1e-7), at_a(hi + 1e-7));
    assert!(rel(a.captured_mass_flow_kg_s, b.captured_mass_flow_kg_s) < 1e-5);
}

/// Spillage reduces the capture below the nose-to-lip stream tube; for the straight-wedge
/// forebody the shocked stream fills the inlet: mdot = rho_2 V_2 h_n, with h_n the lip's
/// distance from the ramp line normal to the flow (mass conservation across the bow shock).
#[test]
fn analytic_spillage_fills_inlet_with_shocked_flow() {
    let (t, p) = us76(TRIM_ALT_FT * M_PER_FT);
    let inp = inputs(FlowState::air(p, t, 6.0), TRIM_ALPHA_DEG, TRIM_PHI);
    let o = engine().evaluate(&inp).unwrap();
    assert_eq!(o.regime, InletRegime::Spillage);
    assert!(o.capture_ratio < 1.0);
    let f = &inp.forebody;
    let hn = f.lip_z_m * f.ramp_angle_rad.cos() - f.lip_x_m * f.ramp_angle_rad.sin();
    let expect = f.at_inlet.rho_kg_m3 * f.at_inlet.v_m_s * hn;
    // the oblique-shock helper is solved by bisection to round-off
    assert!((o.captured_mass_flow_kg_s / expect - 1.0).abs() < 1e-9);
}

/// Too much fuel chokes the combustor: flagged, warned, heat limited, all outputs finite, and
/// thrust no larger than at the choking point (the extra fuel releases no heat).
#[test]
fn analytic_thermal_choke_flagged_and_limited() {
    let e = engine();
    let o = e
        .evaluate(&inputs(trim_freestream(), TRIM_ALPHA_DEG, 3.0))
        .unwrap();
    assert!(o.choked);
    assert!(o.warning().unwrap().contains("choked"));
    assert_eq!(o.combustor_exit.mach, 1.0);
    assert!(o.combustor_exit_t0_k < o.combustor_exit_t0_requested_k);
    for v in [
        o.thrust_n_per_m,
        o.moment_nm_per_m,
        o.exit.p_pa,
        o.exit.mach,
        o.heat_release_w,
    ] {
        assert!(v.is_finite());
    }
    let cp = G * R_AIR / (G - 1.0);
    let limited = cp
        * (o.exit_mass_flow_kg_s * o.combustor_exit_t0_k
            - o.captured_mass_flow_kg_s * o.combustor_entry_t0_k);
    assert!((o.heat_release_w / limited - 1.0).abs() < CONSERVATION_TOL);
    assert!(
        o.heat_release_w < e.params.combustion_efficiency * o.fuel_mass_flow_kg_s * H2_LHV_J_KG
    );
}

/// Invalid inputs give errors, out-of-range diffuser ratios a flagged saturation.
#[test]
fn analytic_input_validation() {
    let e = engine();
    let base = inputs(trim_freestream(), TRIM_ALPHA_DEG, TRIM_PHI);
    let with_phi = |phi| EngineInputs {
        equivalence_ratio: phi,
        ..base
    };
    assert!(matches!(
        e.evaluate(&with_phi(-0.1)),
        Err(ModelError::InvalidInput(_))
    ));
    assert!(matches!(
        e.evaluate(&with_phi(f64::NAN)),
        Err(ModelError::InvalidInput(_))
    ));
    let nan_ad = EngineInputs {
        diffuser_area_ratio: f64::NAN,
        ..base
    };
    assert!(matches!(
        e.evaluate(&nan_ad),
        Err(ModelError::InvalidInput(_))
    ));
    let big = EngineInputs {
        diffuser_area_ratio: 5.0,
        ..base
    };
    let o = e.evaluate(&big).unwrap();
    assert!(o.diffuser_saturated && o.warning().is_some());
    assert_eq!(o.diffuser_area_ratio, e.params.diffuser_area_ratio_max);
    let o = e.evaluate(&base).unwrap();
    assert!(!o.diffuser_saturated && o.warning().is_none());
}

/// Diffuser contraction raises the combustor pressure and lowers its Mach number (Doman 2007:
/// "allows pressure at combustor inlet to be adjusted").
#[test]
fn analytic_diffuser_compresses() {
    let e = engine();
    let base = inputs(trim_freestream(), TRIM_ALPHA_DEG, TRIM_PHI);
    let wide = e.evaluate(&base).unwrap();
    let narrow = e
        .evaluate(&EngineInputs {
            diffuser_area_ratio: 0.5,
            ..base
        })
        .unwrap();
    assert!(narrow.combustor_entry.mach < wide.combustor_entry.mach);
    assert!(narrow.combustor_entry.p_pa > wide.combustor_entry.p_pa);
}

/// Signs of forces and moments for the rigid vehicle: thrust forward along body x, thrust
/// line below the cg gives a nose-up moment z T; the turning force pushes the inlet (8 ft
/// ahead of the cg) down and forward: nose-down moment.
#[test]
fn analytic_force_and_moment_signs() {
    let (_, inp, o) = trim();
    assert!(o.thrust_n_per_m > 0.0);
    let zt = inp.geometry.thrust_line_z_m;
    assert!((o.thrust_moment_nm / (zt * o.thrust_n_per_m) - 1.0).abs() < 1e-14);
    assert!(o.inlet_fz_n > 0.0 && o.inlet_fx_n > 0.0);
    assert!(o.inlet_moment_nm < 0.0);
    // turning through tau_1L: Fz/Fx = sin / (1 - cos) of 6 deg
    let tau = TAU_1L_DEG * RAD_PER_DEG;
    assert!((o.inlet_fz_n / o.inlet_fx_n / (tau.sin() / (1.0 - tau.cos())) - 1.0).abs() < 1e-10);
    assert!((o.fx_n_per_m - o.thrust_n_per_m - o.inlet_fx_n).abs() < 1e-9 * o.thrust_n_per_m);
}

/// Pitching the engine axis nose-up by eps tilts the thrust upward: fz = -T sin(eps) + inlet.
#[test]
fn analytic_engine_axis_pitch_rotates_thrust() {
    let e = engine();
    let mut inp = inputs(trim_freestream(), TRIM_ALPHA_DEG, TRIM_PHI);
    inp.geometry.axis_pitch_rad = 0.01;
    let o = e.evaluate(&inp).unwrap();
    assert!(
        (o.fz_n_per_m - o.inlet_fz_n + o.thrust_n_per_m * 0.01_f64.sin()).abs()
            < 1e-9 * o.thrust_n_per_m
    );
}

/// Duct dynamics: the equilibrium state reproduces the quasi-steady engine and is steady; after
/// a step in angle of attack the thrust moves from the old to the new quasi-steady value
/// gradually (time constant), not at once.
#[test]
fn analytic_duct_dynamics_equilibrium_and_lag() {
    let e = engine();
    let base = inputs(trim_freestream(), TRIM_ALPHA_DEG, TRIM_PHI);
    let x0 = e.duct_equilibrium(&base).unwrap();
    let qs = e.evaluate(&base).unwrap();
    let dyn0 = e
        .evaluate(&EngineInputs {
            duct_state: Some(x0),
            ..base
        })
        .unwrap();
    assert!((dyn0.thrust_n_per_m / qs.thrust_n_per_m - 1.0).abs() < 1e-9);
    let d = e.duct_derivative(&base, &x0).unwrap();
    assert!(d[1].abs() * e.params.duct_length_m < 1e-6 * qs.combustor_entry.p_pa * qs.inlet_area_m);

    let stepped = inputs(trim_freestream(), TRIM_ALPHA_DEG + 1.0, TRIM_PHI);
    let target = e.evaluate(&stepped).unwrap().thrust_n_per_m;
    let mut x = x0;
    let v = qs.combustor_entry.v_m_s;
    let transit = e.params.duct_length_m / v;
    let dt = transit / 200.0;
    let thrust = |x: [f64; 3]| {
        e.evaluate(&EngineInputs {
            duct_state: Some(x),
            ..stepped
        })
        .unwrap()
        .thrust_n_per_m
    };
    let first = thrust(x);
    for _ in 0..(200 * 40) {
        let d = e.duct_derivative(&stepped, &x).unwrap();
        for i in 0..3 {
            x[i] += dt * d[i];
        }
    }
    let last = thrust(x);
    eprintln!(
        "duct step: qs {:.0} -> {target:.0} N/m; dynamic {first:.0} -> {last:.0}",
        qs.thrust_n_per_m
    );
    // right after the step the thrust is still far from the new value
    assert!((first - target).abs() > 0.3 * (target - qs.thrust_n_per_m).abs());
    // after 40 transit times it has settled to within 1 % of the step
    assert!((last - target).abs() < 0.01 * (target - qs.thrust_n_per_m).abs());
}

/// Bad configuration values are rejected with a message.
#[test]
fn analytic_config_validation() {
    let mut doc = parse(DEFAULT_VEHICLE_JSON).unwrap();
    doc["engine"]["combustion_efficiency"] = serde_json::json!(1.5);
    assert!(matches!(
        Engine::from_config(&doc),
        Err(ModelError::Config(_))
    ));
    let mut doc = parse(DEFAULT_VEHICLE_JSON).unwrap();
    doc["engine"]["nozzle_area_ratio_typo"] = serde_json::json!(2.0);
    assert!(matches!(
        Engine::from_config(&doc),
        Err(ModelError::Config(_))
    ));
}

/// With the aerodynamics' own forebody flow (`Aero::forebody`, rigid, trim condition, US76 via
/// `atmosphere::us76`): the engine runs, the captured air fills the inlet with shocked flow when
/// it spills (mass conservation across the bow shock, to the forebody marcher's round-off), and
/// thrust is compared with the aerodynamic drag of the whole vehicle with this engine's exit
/// feeding the plume. In trim T cos(alpha) ~ D (Parker et al. 2007; the published trim balances
/// them): accepted within a factor 2 (measured 1.21) because this model's engine constants (nozzle area ratio,
/// combustion efficiency) are not the published model's.
#[test]
fn ref_thrust_vs_aero_drag_at_trim() {
    use HypersonicVehicle::model::aero::{Aero, AeroInputs, AeroOutputs, PistonTheory};
    use HypersonicVehicle::model::atmosphere::us76 as atm;
    use HypersonicVehicle::model::deformation::Rigid;

    let doc = parse(DEFAULT_VEHICLE_JSON).unwrap();
    let aero = Aero::from_config(&doc).unwrap();
    let e = Engine::from_config(&doc).unwrap();
    let air = atm(TRIM_ALT_FT * M_PER_FT).unwrap();
    let fs = air.flow_at_mach(TRIM_V_FT_S * M_PER_FT / air.a_m_s);
    let alpha = TRIM_ALPHA_DEG * RAD_PER_DEG;
    let fb = aero.forebody(&fs, alpha, &Rigid).unwrap();
    let inp = EngineInputs {
        forebody: fb,
        ..inputs(fs, TRIM_ALPHA_DEG, TRIM_PHI)
    };
    let o = e.evaluate(&inp).unwrap();
    if o.regime == InletRegime::Spillage {
        let hn = fb.lip_z_m * fb.ramp_angle_rad.cos() - fb.lip_x_m * fb.ramp_angle_rad.sin();
        let expect = fb.at_inlet.rho_kg_m3 * fb.at_inlet.v_m_s * hn;
        assert!((o.captured_mass_flow_kg_s / expect - 1.0).abs() < 1e-6);
    }
    let wall = aero.default_wall();
    let ai = AeroInputs {
        freestream: fs,
        alpha_rad: alpha,
        q_rad_s: 0.0,
        elevator_rad: published::ELEVATOR_DEG * RAD_PER_DEG,
        canard_rad: 0.0,
        cg_station_m: X_CG_FT * M_PER_FT,
        deformation: &Rigid,
        forebody: &fb,
        engine_exit: Some(o.exit),
        wall: &wall,
        // steady only: at q = 0 piston theory adds nothing, and its Mach >= 4 validity check
        // trips on the plume (exit Mach 3.95 here)
        piston: PistonTheory::Off,
        piston_reference_m_s: None,
    };
    let mut ao = AeroOutputs::default();
    aero.evaluate(&ai, &mut ao).unwrap();
    let along_wind = o.fx_n_per_m * alpha.cos() - o.fz_n_per_m * alpha.sin();
    let lbf = N_PER_LBF / M_PER_FT;
    eprintln!(
        "aero forebody: thrust {:.0} lbf/ft, engine force along V {:.0} lbf/ft, aero drag {:.0} \
         lbf/ft, regime {:?}",
        o.thrust_n_per_m / lbf,
        along_wind / lbf,
        ao.drag_n_per_m / lbf,
        o.regime
    );
    let ratio = along_wind / ao.drag_n_per_m;
    assert!(ratio > 0.5 && ratio < 2.0, "engine/drag = {ratio}");
}

/// The cowl-shock turning option (`"inlet_turning": "cowl_shock"`): mass still conserved; the
/// stream enters the diffuser slower and at higher pressure than with Doman's (2007) loss-free
/// turning; and the total axial force of the rigid engine equals the stream-thrust balance from
/// the inlet face to the nozzle exit, mdot_e V_e + (p_e - p_inf) A_e - S_2 cos(tau), whichever
/// way the turning is modelled (control-volume identity).
#[test]
fn analytic_cowl_shock_option() {
    let mut doc = parse(DEFAULT_VEHICLE_JSON).unwrap();
    doc["engine"]["inlet_turning"] = serde_json::json!("cowl_shock");
    let shock = Engine::from_config(&doc).unwrap();
    let inp = inputs(trim_freestream(), TRIM_ALPHA_DEG, TRIM_PHI);
    let o = shock.evaluate(&inp).unwrap();
    let m = engine().evaluate(&inp).unwrap();
    assert!(o.combustor_entry.mach < m.combustor_entry.mach);
    assert!(o.combustor_entry.p_pa > m.combustor_entry.p_pa);
    let out = o.exit.rho_kg_m3 * o.exit.v_m_s * o.exit_area_m;
    assert!((out / o.exit_mass_flow_kg_s - 1.0).abs() < CONSERVATION_TOL);
    let fb = &inp.forebody;
    let s2 = o.captured_mass_flow_kg_s * fb.at_inlet.v_m_s
        + (fb.at_inlet.p_pa - fb.freestream.p_pa) * o.captured_mass_flow_kg_s
            / (fb.at_inlet.rho_kg_m3 * fb.at_inlet.v_m_s);
    let tau = TAU_1L_DEG * RAD_PER_DEG;
    let cv = o.exit_mass_flow_kg_s * o.exit.v_m_s
        + (o.exit.p_pa - fb.freestream.p_pa) * o.exit_area_m
        - s2 * tau.cos();
    assert!(
        (o.fx_n_per_m / cv - 1.0).abs() < CONSERVATION_TOL,
        "{} vs {cv}",
        o.fx_n_per_m
    );
    eprintln!(
        "cowl shock: thrust {:.0} vs {:.0} lbf/ft (momentum turning), combustor entry M {:.3}",
        o.thrust_n_per_m / (N_PER_LBF / M_PER_FT),
        m.thrust_n_per_m / (N_PER_LBF / M_PER_FT),
        o.combustor_entry.mach
    );
}

/// Golden values of the trim evaluation, generated on purpose with this model at commit time
/// (rigid straight-wedge forebody of this file, shipped configuration). They catch unintended
/// changes; update them deliberately when the physics changes.
#[test]
fn regress_trim_outputs() {
    /// Platform differences of libm powf/atan are far below this.
    const GOLDEN_TOL: f64 = 1e-9;
    let (_, _, o) = trim();
    let golden = [
        (o.thrust_n_per_m, 2.8853608469e4),
        (o.fx_n_per_m, 3.1359655945e4),
        (o.fz_n_per_m, 4.7818234441e4),
        (o.moment_nm_per_m, -5.3991822683e4),
        (o.captured_mass_flow_kg_s, 1.9917865936e2),
        (o.exit.p_pa, 6.6460164610e3),
        (o.exit.mach, 3.9516620703),
        (o.exit_area_m, 3.2889634697),
    ];
    for (i, (got, want)) in golden.into_iter().enumerate() {
        assert!(
            (got / want - 1.0).abs() < GOLDEN_TOL,
            "golden {i}: {got} vs {want}"
        );
    }
}
