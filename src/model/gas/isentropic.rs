//! Isentropic flow relations (NACA Report 1135, equations 43-45 and 80).
//!
//! The exponents `gamma/(gamma-1)` and `(gamma+1)/(2(gamma-1))` are half-integers for the usual
//! gammas (7/2 and 3 for air, gamma = 7/5); [`pow_exponent`] then takes integer powers and one
//! square root instead of `powf` (equal to round-off: the f64 exponent of gamma = 1.4 differs
//! from 7/2 by 1 ulp, a relative 4e-16 ln x in the result).

/// T0/T = 1 + (gamma-1)/2 M^2 (NACA 1135 eq. 43).
pub fn total_temperature_ratio(mach: f64, gamma: f64) -> f64 {
    1.0 + 0.5 * (gamma - 1.0) * mach * mach
}

/// Largest |2 e| taken by integer powers in [`pow_exponent`] (beyond it `powf` is cheaper).
const HALF_INTEGER_MAX: f64 = 16.0;
/// Relative distance of `2 e` from an integer below which `e` is taken as that half-integer
/// (a few ulps of the exponent computed from gamma; 7/5 is not a binary fraction).
const HALF_INTEGER_TOL: f64 = 1e-14;

/// `x^e` for `x > 0`: by integer powers and at most one square root when `e` is a half-integer
/// up to [`HALF_INTEGER_TOL`] (|e| <= 8), else by `powf`. Equal to `powf` to a few ulps.
pub fn pow_exponent(x: f64, e: f64) -> f64 {
    let twice = 2.0 * e;
    let n = twice.round();
    if n.abs() <= HALF_INTEGER_MAX && (twice - n).abs() <= HALF_INTEGER_TOL * n.abs().max(1.0) {
        let n = n as i32;
        let whole = x.powi(n.div_euclid(2));
        if n.rem_euclid(2) == 1 {
            whole * x.sqrt()
        } else {
            whole
        }
    } else {
        x.powf(e)
    }
}

/// p0/p = (T0/T)^(gamma/(gamma-1)) (NACA 1135 eq. 44).
pub fn total_pressure_ratio(mach: f64, gamma: f64) -> f64 {
    pow_exponent(total_temperature_ratio(mach, gamma), gamma / (gamma - 1.0))
}

/// rho0/rho = (T0/T)^(1/(gamma-1)) (NACA 1135 eq. 45).
pub fn total_density_ratio(mach: f64, gamma: f64) -> f64 {
    total_temperature_ratio(mach, gamma).powf(1.0 / (gamma - 1.0))
}

/// Area ratio A/A* of a stream tube at Mach `mach` (NACA 1135 eq. 80).
pub fn area_ratio(mach: f64, gamma: f64) -> f64 {
    let gp1 = gamma + 1.0;
    let e = gp1 / (2.0 * (gamma - 1.0));
    (1.0 / mach) * pow_exponent((2.0 / gp1) * total_temperature_ratio(mach, gamma), e)
}

/// ln(A/A*) at Mach `mach` (from [`area_ratio`]: `e ln(2 X / (g+1)) - ln M`, X = T0/T).
fn ln_area_ratio(mach: f64, gamma: f64) -> f64 {
    let gp1 = gamma + 1.0;
    let e = gp1 / (2.0 * (gamma - 1.0));
    e * ((2.0 / gp1) * total_temperature_ratio(mach, gamma)).ln() - mach.ln()
}

/// Static pressure ratio p2/p1 between two isentropically connected states at Mach m1 and m2.
pub fn pressure_ratio_between(m1: f64, m2: f64, gamma: f64) -> f64 {
    pow_exponent(
        total_temperature_ratio(m1, gamma) / total_temperature_ratio(m2, gamma),
        gamma / (gamma - 1.0),
    )
}

/// Static temperature ratio T2/T1 between two isentropically connected states.
pub fn temperature_ratio_between(m1: f64, m2: f64, gamma: f64) -> f64 {
    total_temperature_ratio(m1, gamma) / total_temperature_ratio(m2, gamma)
}

/// Which branch of the area-Mach relation to solve on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Branch {
    Subsonic,
    Supersonic,
}

/// Inverts [`area_ratio`]: the Mach number with A/A* = `ratio` (>= 1) on the given branch.
/// Returns `None` for ratio < 1 (no isentropic solution). See [`mach_from_area_ratio_near`];
/// starts at Mach 0.5 or 2.
pub fn mach_from_area_ratio(ratio: f64, gamma: f64, branch: Branch) -> Option<f64> {
    let start = match branch {
        Branch::Subsonic => 0.5,
        Branch::Supersonic => 2.0,
    };
    mach_from_area_ratio_near(ratio, gamma, branch, start)
}

/// Iteration cap of the area-Mach inverse (4-6 Newton steps from a start on the branch, up to
/// 12 near sonic exits; the bisection fallback halves a bracket of ln M at most 60 times to
/// 1e-13).
const AREA_INVERSE_MAX_ITER: usize = 200;
/// Largest Newton step in ln M (a factor e^0.5 = 1.65 in M per step).
const AREA_INVERSE_MAX_STEP: f64 = 0.5;

/// [`mach_from_area_ratio`] from the start `start` (a Mach number on the branch, e.g. the
/// entry Mach number of an area change; one off the branch is replaced by 0.5 or 2).
///
/// Newton's method on `ln(A/A*)` as a function of `y = ln M`, in which it is nearly linear on
/// both branches (slope `(M^2 - 1)/X`, X = 1 + (g-1)/2 M^2, tending to -1 as M -> 0 and to
/// 2/(g-1) as M -> infinity), so that a few steps converge from any start; the step is limited to
/// [`AREA_INVERSE_MAX_STEP`], kept inside a bracket (bisection when it would leave it) and
/// taken as `M (1 + s/2) / (1 - s/2)` (= `M e^s` to third order in the step, which keeps
/// Newton's quadratic convergence). Converges to 1e-13 relative.
pub fn mach_from_area_ratio_near(
    ratio: f64,
    gamma: f64,
    branch: Branch,
    start: f64,
) -> Option<f64> {
    area_inverse_observed(ratio, gamma, branch, start, |_| ())
}

/// [`mach_from_area_ratio_near`], handing every iterate to `observe` (the tests count the
/// iterations with it; in production it is a no-op that inlines away).
fn area_inverse_observed(
    ratio: f64,
    gamma: f64,
    branch: Branch,
    start: f64,
    mut observe: impl FnMut(f64),
) -> Option<f64> {
    if !ratio.is_finite() || ratio < 1.0 {
        return None;
    }
    if ratio == 1.0 {
        return Some(1.0);
    }
    let supersonic = branch == Branch::Supersonic;
    let (mut lo, mut hi) = if supersonic { (1.0, 1e3) } else { (1e-12, 1.0) };
    let mut m = if start > lo && start < hi {
        start
    } else if supersonic {
        2.0
    } else {
        0.5
    };
    let target = ratio.ln();
    for _ in 0..AREA_INVERSE_MAX_ITER {
        observe(m);
        let fm = ln_area_ratio(m, gamma) - target;
        // keep a bracket: ln(A/A*) falls with M subsonic, rises supersonic
        if (fm > 0.0) == supersonic {
            hi = m;
        } else {
            lo = m;
        }
        // d ln(A/A*) / d ln M = (M^2 - 1) / X
        let slope = (m * m - 1.0) / total_temperature_ratio(m, gamma);
        let s = (-fm / slope).clamp(-AREA_INVERSE_MAX_STEP, AREA_INVERSE_MAX_STEP);
        let next = m * (1.0 + 0.5 * s) / (1.0 - 0.5 * s);
        // Converged before the bracket test: a converging Newton sequence approaches from one
        // side, so its last step may land on the bracket's end (bisecting then would throw
        // the root away).
        if (next - m).abs() <= 1e-13 * m {
            return Some(next);
        }
        m = if next > lo && next < hi {
            next
        } else {
            (lo * hi).sqrt()
        };
    }
    Some(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE_TOL: f64 = 5e-4; // NACA 1135 tables are printed to 4-5 significant figures

    /// NACA 1135 Table I, gamma = 1.4: M = 2: p/p0 = 0.1278, T/T0 = 0.5556, A/A* = 1.688.
    #[test]
    fn ref_naca1135_mach2() {
        assert!((1.0 / total_pressure_ratio(2.0, 1.4) / 0.12780 - 1.0).abs() < TABLE_TOL);
        assert!((1.0 / total_temperature_ratio(2.0, 1.4) / 0.55556 - 1.0).abs() < TABLE_TOL);
        assert!((area_ratio(2.0, 1.4) / 1.6875 - 1.0).abs() < TABLE_TOL);
    }

    /// NACA 1135 Table I, gamma = 1.4: M = 0.5: A/A* = 1.3398; M = 3: A/A* = 4.2346.
    #[test]
    fn ref_naca1135_area_inverse() {
        let m = mach_from_area_ratio(1.3398, 1.4, Branch::Subsonic).unwrap();
        assert!((m - 0.5).abs() < 1e-3);
        let m = mach_from_area_ratio(4.2346, 1.4, Branch::Supersonic).unwrap();
        assert!((m - 3.0).abs() < 1e-3);
        assert!(mach_from_area_ratio(0.9, 1.4, Branch::Supersonic).is_none());
    }

    /// Round trip of the inverse to machine precision over a wide range.
    #[test]
    fn analytic_area_ratio_round_trip() {
        for &m in &[0.05, 0.3, 0.9, 1.1, 2.5, 6.0, 12.0] {
            let branch = if m < 1.0 {
                Branch::Subsonic
            } else {
                Branch::Supersonic
            };
            let back = mach_from_area_ratio(area_ratio(m, 1.4), 1.4, branch).unwrap();
            assert!((back / m - 1.0).abs() < 1e-10, "{m} -> {back}");
        }
    }

    /// The half-integer powers equal `powf` to a few ulps (powf's own error is below 1 ulp; the
    /// integer powers and the square root add at most 3 roundings) plus the effect of taking
    /// the exponent as the exact half-integer, at the exponents of the
    /// isentropic relations for gamma = 1.4 (7/2, 3, 5/2) and a non-half-integer one.
    #[test]
    fn analytic_pow_exponent_equals_powf() {
        const ULPS: f64 = 4.0 * f64::EPSILON;
        for &g in &[1.1, 1.2, 1.25, 1.3, 1.4, 5.0 / 3.0] {
            for e in [
                g / (g - 1.0),
                (g + 1.0) / (2.0 * (g - 1.0)),
                1.0 / (g - 1.0),
                -0.5,
            ] {
                for i in 0..200 {
                    let x = 0.05 * 1.04_f64.powi(i);
                    let (a, b) = (pow_exponent(x, e), x.powf(e));
                    // the exponent taken (e rounded to a half-integer) shifts the result by
                    // (e - n/2) ln x: a few ulps of e times ln x
                    let off = (e - (2.0 * e).round() / 2.0).abs();
                    let snap = if off < 1e-12 { off * x.ln().abs() } else { 0.0 };
                    assert!(
                        (a / b - 1.0).abs() <= ULPS + snap,
                        "g {g} e {e} x {x}: {a} {b}"
                    );
                    // (largest at gamma = 1.1, where gamma - 1 = 0.1 carries 1e-15 relative)
                    assert!(snap <= 5e-14, "g {g} e {e} x {x}");
                }
            }
        }
    }

    /// The inverse converges from any start on the branch (including far ones, where plain
    /// Newton in M overshoots), to 1e-13 relative, for gammas of 1.1 to 5/3.
    #[test]
    fn analytic_area_inverse_from_any_start() {
        for &g in &[1.1, 1.3, 1.4, 5.0 / 3.0] {
            for &m in &[0.01, 0.2, 0.7, 0.99, 1.01, 1.5, 3.0, 6.0, 12.0, 40.0] {
                let branch = if m < 1.0 {
                    Branch::Subsonic
                } else {
                    Branch::Supersonic
                };
                for &start in &[1e-6, 0.05, 0.5, 0.999, 1.001, 2.0, 7.0, 100.0, 999.0] {
                    let back =
                        mach_from_area_ratio_near(area_ratio(m, g), g, branch, start).unwrap();
                    assert!(
                        (back / m - 1.0).abs() < 1e-12,
                        "g {g} M {m} from {start}: {back}"
                    );
                }
            }
        }
    }

    /// From the entry Mach number, the area changes of the engine (contractions to 0.4 and
    /// expansions to 3 times the area, entry Mach 1.5 to 12) take at most 12 Newton steps (4
    /// to 6 mostly; more when the exit is nearly sonic, where the slope (M^2 - 1)/X vanishes);
    /// a converged step that lands on the end of the bracket is taken, not bisected (which
    /// cost some 30 more steps).
    #[test]
    fn analytic_area_inverse_few_steps_from_the_entry() {
        const MAX_STEPS: usize = 12;
        for &g in &[1.1, 1.4, 5.0 / 3.0] {
            for i in 0..2000 {
                let m1 = 1.5 + 10.5 * i as f64 / 2000.0;
                for &change in &[0.4, 0.6, 0.8, 0.95, 1.05, 1.5, 3.0] {
                    let ratio = change * area_ratio(m1, g);
                    if ratio <= 1.0 {
                        continue;
                    }
                    let mut steps = 0;
                    let back =
                        area_inverse_observed(ratio, g, Branch::Supersonic, m1, |_| steps += 1)
                            .unwrap();
                    assert!((area_ratio(back, g) / ratio - 1.0).abs() < 1e-12);
                    assert!(steps <= MAX_STEPS, "g {g} M {m1} x {change}: {steps} steps");
                }
            }
        }
    }
}
