//! Turbulent flat-plate skin friction and convective heating by Eckert's reference-temperature
//! method (Bolender 2009, eqs. 19-24, with the standard Eckert and Sutherland constants, which the available copy of its text lost).
//!
//! Used by the aerodynamics (viscous drag) and by the thermal model (heat flux as a function of
//! the wall temperature). The boundary layer is taken turbulent from the leading edge of each
//! surface, as Bolender 2009 does "to impart conservativeness".
//!
//! Reference state: T* = T_e [1 + 0.032 M_e^2 + 0.58 (T_w/T_e - 1)] (Eckert), at the edge
//! pressure: rho* = p_e / (R T*), mu* = Sutherland(T*) (Bolender 2009, eq. 24, converted exactly to SI).
//! Skin friction c_f* = 0.0592 / Re*^(1/5), Re* = rho* u_e x / mu*, with `x` the running length
//! from the surface's leading edge. **`cf` is referred to the reference density and the edge
//! velocity**: tau_w = c_f* (1/2) rho* u_e^2 (not to the freestream as in Bolender 2009, eq. 19).
//! Heating by the Colburn-Reynolds analogy St* = (c_f*/2) Pr^(-2/3), h = St* rho* u_e c_p,
//! q = h (T_aw - T_w), with the turbulent recovery factor r = Pr^(1/3) and
//! T_aw = T_e (1 + r (gamma - 1)/2 M_e^2).

use crate::model::constants::{
    KG_PER_SLUG, K_PER_DEG_R, M_PER_FT, SUTHERLAND_COEFF_BOLENDER_SLUG_FT_S,
    SUTHERLAND_S_BOLENDER_DEG_R,
};
use crate::model::error::{require_finite, ModelError, ModelResult};
use crate::model::flow::FlowState;

/// Gas properties the boundary layer needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayerProps {
    /// Prandtl number (-).
    pub prandtl: f64,
    /// Ratio of specific heats (-).
    pub gamma: f64,
    /// Specific gas constant (J/(kg K)).
    pub r_gas: f64,
}

/// Boundary-layer quantities at one station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayerPoint {
    /// Eckert reference temperature T* (K).
    pub t_ref_k: f64,
    /// Local skin-friction coefficient c_f* referred to rho* and u_e (-).
    pub cf: f64,
    /// Wall shear stress (Pa), acting on the wall in the direction of the edge flow.
    pub tau_w_pa: f64,
    /// Adiabatic-wall (recovery) temperature (K).
    pub t_recovery_k: f64,
    /// Convective heat-transfer coefficient h (W/(m^2 K)), referred to T_aw - T_w.
    pub h_w_m2k: f64,
    /// Convective heat flux into the wall (W/m^2), positive when the gas heats the wall.
    pub q_conv_w_m2: f64,
}

/// Eckert's constant on M_e^2 in the reference temperature.
const ECKERT_MACH_COEFF: f64 = 0.032;
/// Eckert's constant on the wall-temperature term.
const ECKERT_WALL_COEFF: f64 = 0.58;
/// Turbulent flat-plate skin-friction constant (Bolender 2009, eq. 21).
const CF_TURBULENT_COEFF: f64 = 0.0592;

/// Dynamic viscosity (Pa s) by the Sutherland law of Bolender 2009, eq. 24,
/// mu = 2.27e-8 T^1.5 / (T + 198.6) slug/(ft s) with T in degR, converted exactly to SI.
/// Valid to about 3400 degR (1890 K) according to Bolender 2009.
pub fn viscosity_sutherland_seed(t_k: f64) -> f64 {
    let t_r = t_k / K_PER_DEG_R;
    let slug_per_ft_s_to_pa_s = KG_PER_SLUG / M_PER_FT;
    // T^1.5 as T sqrt(T): one square root instead of a power (equal to round-off).
    SUTHERLAND_COEFF_BOLENDER_SLUG_FT_S * slug_per_ft_s_to_pa_s * (t_r * t_r.sqrt())
        / (t_r + SUTHERLAND_S_BOLENDER_DEG_R)
}

/// Start of [`inv_fifth_root`]: the bits of `x^(-1/5)` from those of `x` read as a (scaled,
/// offset) base-2 logarithm, `bits(y) = C - bits(x) / 5`, with `C` chosen for the smallest
/// largest relative error, 3.14e-2 (scanned over the five binades `[1, 32)`, where the error
/// repeats: see the tests; `(6/5) bits(1)` gives 0 to 7.3e-2).
const INV_FIFTH_ROOT_MAGIC: u64 = 0x4CB8_A8F5_C28F_5C26;
/// Taylor coefficients of `(1 - r)^(-1/5)`, `a_n = a_(n-1) (n - 4/5) / n`: 1, 1/5, 3/25, 11/125,
/// 44/625.
const FIFTH_ROOT_SERIES: [f64; 5] = [1.0, 0.2, 0.12, 0.088, 0.0704];

/// One refinement of `y ~ x^(-1/5)`: `y <- y (1 - r)^(-1/5)` with `r = 1 - x y^5`, the series
/// truncated after `r^Q` (relative error left about `a_(Q+1) |r|^(Q+1)`, `|r| ~ 5 e`).
#[inline(always)]
fn fifth_root_step<const Q: usize>(x: f64, y: f64) -> f64 {
    let y2 = y * y;
    let r = 1.0 - x * (y2 * y2 * y);
    let mut p = FIFTH_ROOT_SERIES[Q];
    for k in (1..Q).rev() {
        p = FIFTH_ROOT_SERIES[k] + r * p;
    }
    y + y * r * p
}

/// `x^(-1/5)` for `x > 0`, to 1 ulp, without `powf`: from the logarithmic start above (error
/// below 3.2e-2, |r| below 0.17), a step truncated after r^3 (error left about 5e-5) and one
/// after r^4 (below 1e-19: rounding). Zero, subnormal and non-finite `x` take `powf`.
pub fn inv_fifth_root(x: f64) -> f64 {
    if !(x.is_normal() && x > 0.0) {
        return x.powf(-0.2);
    }
    let y = f64::from_bits(INV_FIFTH_ROOT_MAGIC - x.to_bits() / 5);
    fifth_root_step::<4>(x, fifth_root_step::<3>(x, y))
}

/// Eckert reference temperature T* (K) for edge temperature `t_e_k`, edge Mach `m_e` and wall
/// temperature `t_wall_k`.
pub fn reference_temperature(t_e_k: f64, m_e: f64, t_wall_k: f64) -> f64 {
    t_e_k * (1.0 + ECKERT_MACH_COEFF * m_e * m_e + ECKERT_WALL_COEFF * (t_wall_k / t_e_k - 1.0))
}

/// Eckert reference state of the edge `edge` over a wall at `t_wall_k`: (T* (K), rho* (kg/m^3),
/// mu* (Pa s), |u_e| (m/s)), the inputs checked ([`check_inputs`]).
#[inline]
fn reference_state(
    edge: &FlowState,
    run_length_m: f64,
    t_wall_k: f64,
    props: &BoundaryLayerProps,
) -> ModelResult<(f64, f64, f64, f64)> {
    check_inputs(edge, run_length_m, t_wall_k)?;
    let t_ref =
        checked_reference_temperature(reference_temperature(edge.t_k, edge.mach, t_wall_k))?;
    let rho_ref = edge.p_pa / (props.r_gas * t_ref);
    Ok((
        t_ref,
        rho_ref,
        viscosity_sutherland_seed(t_ref),
        edge.v_m_s.abs(),
    ))
}

/// The inputs of the boundary-layer laws checked: a finite edge state, running length and wall
/// temperature, and positive edge p and T, wall T and running length (one test on the happy
/// path, the message built only for bad input).
#[inline(always)]
fn check_inputs(edge: &FlowState, run_length_m: f64, t_wall_k: f64) -> ModelResult<()> {
    // 0 v is 0 for finite v and NaN otherwise, so the sum is 0 exactly when all are finite
    let finite = [
        edge.p_pa,
        edge.t_k,
        edge.mach,
        edge.v_m_s,
        run_length_m,
        t_wall_k,
    ]
    .iter()
    .fold(0.0, |acc, &v| acc + 0.0 * v)
        == 0.0;
    let positive = (edge.p_pa > 0.0) & (edge.t_k > 0.0) & (t_wall_k > 0.0) & (run_length_m > 0.0);
    if finite & positive {
        Ok(())
    } else {
        Err(reference_state_error(edge, run_length_m, t_wall_k))
    }
}

/// The Eckert reference temperature `t_ref` (K), refused when it is not positive.
#[inline(always)]
fn checked_reference_temperature(t_ref: f64) -> ModelResult<f64> {
    if t_ref <= 0.0 {
        return Err(ModelError::InvalidInput(format!(
            "Eckert reference temperature is not positive ({t_ref} K)"
        )));
    }
    Ok(t_ref)
}

/// Why [`check_inputs`] rejected its inputs: the first non-finite one by name, else the
/// non-positive ones.
#[cold]
fn reference_state_error(edge: &FlowState, run_length_m: f64, t_wall_k: f64) -> ModelError {
    for (v, what) in [
        (edge.p_pa, "edge pressure"),
        (edge.t_k, "edge temperature"),
        (edge.mach, "edge Mach"),
        (edge.v_m_s, "edge velocity"),
        (run_length_m, "boundary-layer running length"),
        (t_wall_k, "wall temperature"),
    ] {
        if let Err(e) = require_finite(v, what) {
            return e;
        }
    }
    ModelError::InvalidInput(format!(
        "boundary layer needs positive edge p ({}) and T ({}), wall T ({t_wall_k}) and \
         running length ({run_length_m})",
        edge.p_pa, edge.t_k
    ))
}

/// Turbulent flat plate at running length `run_length_m` (> 0) from the surface's leading edge,
/// under the edge state `edge`, with wall temperature `t_wall_k` (> 0).
pub fn turbulent_flat_plate(
    edge: &FlowState,
    run_length_m: f64,
    t_wall_k: f64,
    props: &BoundaryLayerProps,
) -> ModelResult<BoundaryLayerPoint> {
    let (t_ref, rho_ref, mu_ref, u_e) = reference_state(edge, run_length_m, t_wall_k, props)?;
    let re_ref = rho_ref * u_e * run_length_m / mu_ref;
    // u_e = 0 gives no friction and no convection (Re* = 0; the limit of tau and h is 0).
    let cf = if re_ref > 0.0 {
        CF_TURBULENT_COEFF * inv_fifth_root(re_ref)
    } else {
        0.0
    };
    let tau_w = 0.5 * cf * rho_ref * u_e * u_e;
    let recovery = props.prandtl.cbrt();
    let t_aw = edge.t_k * (1.0 + recovery * 0.5 * (props.gamma - 1.0) * edge.mach * edge.mach);
    let cp = props.gamma * props.r_gas / (props.gamma - 1.0);
    let stanton = 0.5 * cf * props.prandtl.powf(-2.0 / 3.0);
    let h = stanton * rho_ref * u_e * cp;
    Ok(BoundaryLayerPoint {
        t_ref_k: t_ref,
        cf,
        tau_w_pa: tau_w,
        t_recovery_k: t_aw,
        h_w_m2k: h,
        q_conv_w_m2: h * (t_aw - t_wall_k),
    })
}

/// The wall shear of [`turbulent_flat_plate`] times the running length to the 1/5,
/// `tau_w x^(1/5)` (Pa m^(1/5)), which does not depend on `x` (c_f* ~ Re*^(-1/5)): what a
/// panel's mean shear needs, without the Prandtl-number terms of the heating.
///
/// The same law with the reference state substituted, so that one evaluation has a single
/// chain of one fifth root (the square root runs beside it) and no division: with
/// rho* = p/(R T*), mu* = beta T*^(3/2) / (T* + S) (Bolender's (2009) Sutherland law in kelvin:
/// beta = 2.27e-8 slug/(ft s degR^(1/2)) over sqrt(5/9), S = 198.6 degR times 5/9) and
/// Re*/x = rho* u / mu*,
///
/// `tau_w x^(1/5) = [c (R beta)^(1/5) / (2 R)] p u^2 (p u (T* + S))^(-1/5) / sqrt(T*)`,
///
/// and T* = T_e (1 + 0.032 M_e^2 - 0.58) + 0.58 T_w (Eckert's formula multiplied out).
/// Equal to [`turbulent_flat_plate`]'s `tau_w x^(1/5)` to round-off (test
/// `analytic_wall_shear_law_equals_the_flat_plate`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallShearLaw {
    /// c (R beta)^(1/5) / (2 R) (SI).
    factor: f64,
    /// Sutherland's constant (K).
    sutherland_s_k: f64,
}

impl WallShearLaw {
    pub fn new(props: &BoundaryLayerProps) -> WallShearLaw {
        let slug_per_ft_s_to_pa_s = KG_PER_SLUG / M_PER_FT;
        let beta = SUTHERLAND_COEFF_BOLENDER_SLUG_FT_S * slug_per_ft_s_to_pa_s / K_PER_DEG_R.sqrt();
        WallShearLaw {
            factor: 0.5 * CF_TURBULENT_COEFF * (props.r_gas * beta).powf(0.2) / props.r_gas,
            sutherland_s_k: SUTHERLAND_S_BOLENDER_DEG_R * K_PER_DEG_R,
        }
    }

    /// `tau_w x^(1/5)` (Pa m^(1/5)) under the edge state `edge` over a wall at `t_wall_k`; the
    /// inputs checked as [`turbulent_flat_plate`] checks them ([`check_inputs`], with a unit
    /// running length).
    #[inline(always)]
    pub fn times_run_fifth(&self, edge: &FlowState, t_wall_k: f64) -> ModelResult<f64> {
        check_inputs(edge, 1.0, t_wall_k)?;
        let t_ref = checked_reference_temperature(
            edge.t_k * (1.0 + ECKERT_MACH_COEFF * edge.mach * edge.mach - ECKERT_WALL_COEFF)
                + ECKERT_WALL_COEFF * t_wall_k,
        )?;
        let u = edge.v_m_s.abs();
        let pu = edge.p_pa * u;
        // u = 0: no friction (the limit of tau_w as Re* -> 0)
        Ok(if pu > 0.0 {
            self.factor * pu * u * inv_fifth_root(pu * (t_ref + self.sutherland_s_k)) / t_ref.sqrt()
        } else {
            0.0
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::constants::{GAMMA_AIR, R_AIR, SUTHERLAND_BETA_US76, SUTHERLAND_S_US76_K};

    const AIR: BoundaryLayerProps = BoundaryLayerProps {
        prandtl: 0.71,
        gamma: GAMMA_AIR,
        r_gas: R_AIR,
    };

    /// Bolender's (2009) Sutherland law is the US76 one in English units: 2.27e-8 slug/(ft s degR^0.5)
    /// converts to 1.4582e-6 kg/(m s K^0.5) and 198.6 degR to 110.33 K (US76: 1.458e-6, 110.4).
    /// The 0.1 % tolerance is the rounding of Bolender's (2009) 3-figure coefficient.
    #[test]
    fn ref_seed_sutherland_matches_us76() {
        const ROUNDING_TOL: f64 = 1e-3;
        for &t in &[200.0, 300.0, 1000.0, 1800.0] {
            let us76 = SUTHERLAND_BETA_US76 * f64::powf(t, 1.5) / (t + SUTHERLAND_S_US76_K);
            assert!(
                (viscosity_sutherland_seed(t) / us76 - 1.0).abs() < ROUNDING_TOL,
                "T {t}"
            );
        }
    }

    /// Eckert's formula: T* = Te at Me = 0 and Tw = Te; each term as written.
    #[test]
    fn analytic_reference_temperature_terms() {
        assert_eq!(reference_temperature(300.0, 0.0, 300.0), 300.0);
        let t = reference_temperature(200.0, 5.0, 1000.0);
        assert!((t - 200.0 * (1.0 + 0.032 * 25.0 + 0.58 * 4.0)).abs() < 1e-12);
    }

    /// An adiabatic wall (T_w = T_aw) receives no heat; a colder wall is heated.
    #[test]
    fn analytic_adiabatic_wall_no_heat() {
        let edge = FlowState::air(2000.0, 230.0, 6.0);
        let taw = turbulent_flat_plate(&edge, 5.0, 1000.0, &AIR)
            .unwrap()
            .t_recovery_k;
        let bl = turbulent_flat_plate(&edge, 5.0, taw, &AIR).unwrap();
        assert!(bl.q_conv_w_m2.abs() < 1e-9 * bl.h_w_m2k * taw);
        assert!(
            turbulent_flat_plate(&edge, 5.0, 1000.0, &AIR)
                .unwrap()
                .q_conv_w_m2
                > 0.0
        );
    }

    /// At fixed edge and wall states, c_f falls as x^(-1/5) (Re* is linear in x).
    #[test]
    fn analytic_cf_power_law_in_running_length() {
        let edge = FlowState::air(2000.0, 230.0, 6.0);
        let a = turbulent_flat_plate(&edge, 1.0, 1389.0, &AIR).unwrap();
        let b = turbulent_flat_plate(&edge, 32.0, 1389.0, &AIR).unwrap();
        assert!((a.cf / b.cf - 2.0).abs() < 1e-12); // 32^(1/5) = 2
                                                    // Reynolds analogy: h / (rho* u_e cp) = cf/2 Pr^(-2/3), tau = cf/2 rho* u_e^2
        let st_over_cf =
            a.h_w_m2k / (a.tau_w_pa / edge.v_m_s) / (1004.68 * 0.71_f64.powf(-2.0 / 3.0));
        assert!((st_over_cf - 1.0).abs() < 1e-3); // cp = 3.5 R = 1004.69 J/(kg K)
    }

    #[test]
    fn contract_bad_input_rejected() {
        let edge = FlowState::air(2000.0, 230.0, 6.0);
        assert!(turbulent_flat_plate(&edge, 0.0, 1000.0, &AIR).is_err());
        assert!(turbulent_flat_plate(&edge, 1.0, -1.0, &AIR).is_err());
        assert!(turbulent_flat_plate(&edge, f64::NAN, 1000.0, &AIR).is_err());
        // the message names the first bad input
        let message = |e: ModelResult<BoundaryLayerPoint>| e.unwrap_err().to_string();
        let bad_edge = FlowState {
            mach: f64::INFINITY,
            ..edge
        };
        assert!(
            message(turbulent_flat_plate(&bad_edge, f64::NAN, 1000.0, &AIR))
                .contains("edge Mach is not finite")
        );
        assert!(message(turbulent_flat_plate(&edge, f64::NAN, 1000.0, &AIR))
            .contains("boundary-layer running length is not finite"));
        assert!(message(turbulent_flat_plate(&edge, 1.0, -1.0, &AIR)).contains("wall T (-1)"));
        let law = WallShearLaw::new(&AIR);
        assert!(law.times_run_fifth(&edge, f64::NAN).is_err());
        assert!(message(
            law.times_run_fifth(&bad_edge, 1000.0)
                .map(|_| unreachable_point())
        )
        .contains("edge Mach is not finite"));
        assert!(message(
            law.times_run_fifth(&edge, -1.0)
                .map(|_| unreachable_point())
        )
        .contains("wall T (-1)"));
    }

    /// A point for the message checks above, which only read errors.
    fn unreachable_point() -> BoundaryLayerPoint {
        BoundaryLayerPoint {
            t_ref_k: 0.0,
            cf: 0.0,
            tau_w_pa: 0.0,
            t_recovery_k: 0.0,
            h_w_m2k: 0.0,
            q_conv_w_m2: 0.0,
        }
    }

    /// The substituted shear law equals the flat plate's `tau_w x^(1/5)` (Eckert, Sutherland
    /// and the 1/5 power law as written) to round-off over the edge states of the vehicle and
    /// beyond: Mach 1.5-12, T_e 150-2500 K, p_e 10 Pa-1 MPa, T_w 200-2500 K, running length
    /// 0.3-30 m; and is 0 at zero edge velocity.
    #[test]
    fn analytic_wall_shear_law_equals_the_flat_plate() {
        // a few ulps from each of the two forms' dozen roundings
        const ROUND_OFF: f64 = 4e-15;
        let law = WallShearLaw::new(&AIR);
        for &m in &[1.5, 3.0, 6.0, 8.0, 12.0] {
            for &t in &[150.0, 230.0, 900.0, 2500.0] {
                for &p in &[10.0, 2.0e3, 1.0e6] {
                    for &tw in &[200.0, 700.0, 1400.0, 2500.0] {
                        for &x in &[0.3, 4.0, 30.0] {
                            let edge = FlowState::air(p, t, m);
                            let plate = turbulent_flat_plate(&edge, x, tw, &AIR).unwrap();
                            let want = plate.tau_w_pa * x.powf(0.2);
                            let got = law.times_run_fifth(&edge, tw).unwrap();
                            assert!(
                                (got / want - 1.0).abs() < ROUND_OFF,
                                "M {m} T {t} p {p} Tw {tw} x {x}: {got} {want}"
                            );
                        }
                    }
                }
            }
        }
        let still = FlowState::air(2.0e3, 230.0, 0.0);
        assert_eq!(law.times_run_fifth(&still, 700.0).unwrap(), 0.0);
    }

    /// The fifth root equals `powf(-0.2)` to 2 ulps over 60 decades (10^7 points through all
    /// the mantissas of 5 binades, where the start's error repeats, and decades beyond), up to
    /// the difference of the exponents: `powf` takes -0.2 rounded to f64, -(1/5)(1 + 5.6e-17),
    /// which moves x^(-1/5) by 1.1e-17 ln x (7.7e-16 at x = 1e-30).
    #[test]
    fn analytic_inv_fifth_root_equals_powf() {
        const ULPS: f64 = 2.0 * f64::EPSILON;
        const EXPONENT_OFFSET: f64 = 1.12e-17;
        let check = |x: f64| {
            let (a, b) = (inv_fifth_root(x), x.powf(-0.2));
            let tol = ULPS + EXPONENT_OFFSET * x.ln().abs();
            assert!((a / b - 1.0).abs() <= tol, "x {x}: {a} {b}");
        };
        let n = 10_000_000;
        for i in 0..n {
            check(1.0 + 31.0 * i as f64 / n as f64); // 1 to 32: five binades
        }
        for i in 0..6000 {
            check(1e-30 * 1.023_293_f64.powi(i)); // 1e-30 to 1e30
        }
        assert_eq!(inv_fifth_root(32.0), 0.5);
        assert!(inv_fifth_root(0.0).is_infinite() && inv_fifth_root(f64::NAN).is_nan());
    }

    /// The fifth root is exactly scale-invariant, `f(x 2^(5k)) = f(x) 2^(-k)` bit for bit,
    /// from 2^-1020 to 2^1020: the start's bits shift by exactly `k` binades (integer division
    /// of `bits(x) + 5 k 2^52` by 5) and every later operation scales exactly (no intermediate
    /// leaves the normal range), so the five binades scanned above cover every exponent.
    #[test]
    fn analytic_inv_fifth_root_scale_invariant() {
        let n = 20_000;
        for i in 0..n {
            let x = 1.0 + 31.0 * (i as f64 + 0.5) / n as f64;
            let y = inv_fifth_root(x);
            for k in -204..=203 {
                let scaled = inv_fifth_root(x * 2.0_f64.powi(5 * k));
                assert_eq!(
                    scaled.to_bits(),
                    (y * 2.0_f64.powi(-k)).to_bits(),
                    "x {x} k {k}"
                );
            }
        }
    }
}
