//! Prandtl-Meyer expansion of a calorically perfect gas (NACA Report 1135, eq. 171).

use crate::model::error::{require_finite, ModelError, ModelResult};
use crate::model::gas::isentropic::total_temperature_ratio;
use crate::model::gas::normal_shock::require_gamma;

/// Prandtl-Meyer function nu(M) (rad) for M >= 1 (NACA 1135 eq. 171):
/// nu = sqrt((g+1)/(g-1)) atan(sqrt((g-1)/(g+1) (M^2-1))) - atan(sqrt(M^2-1)).
/// Returns 0 for M <= 1 (and NaN for non-finite input).
pub fn nu(mach: f64, gamma: f64) -> f64 {
    let k = ((gamma + 1.0) / (gamma - 1.0)).sqrt();
    let beta = (mach * mach - 1.0).max(0.0).sqrt();
    k * (beta / k).atan() - beta.atan()
}

/// The vacuum limit nu(M -> infinity) = (pi/2) (sqrt((g+1)/(g-1)) - 1) (rad).
pub fn nu_max(gamma: f64) -> f64 {
    std::f64::consts::FRAC_PI_2 * (((gamma + 1.0) / (gamma - 1.0)).sqrt() - 1.0)
}

/// Tolerance of the inverse: relative Newton step of beta at which it stops, after taking the
/// step. Newton converges quadratically here with `e_(k+1) <= C e_k^2`, C below 2 (see the test
/// `analytic_inverse_converges_quadratically`), so the error left after a step `s` is about
/// `C s^2`: 2e-18 at this tolerance, below the rounding of nu itself (this saves the extra
/// iteration that a tolerance at rounding level would take to confirm convergence).
const INVERSE_REL_TOL: f64 = 1e-9;
/// A Newton step this small (relative) that is no smaller than the one before is round-off.
const ROUND_OFF_STEP: f64 = 1e-11;
/// Iteration cap of the safeguarded Newton inverse (it converges in 2-6 from the start).
const INVERSE_MAX_ITER: usize = 100;

/// Inverse of [`nu`]: the Mach number (>= 1) whose Prandtl-Meyer angle is `nu_rad`.
/// `InvalidInput` for a negative or non-finite angle, `ExpansionLimit` at or beyond nu_max.
///
/// Solved by Newton's method on beta = sqrt(M^2 - 1) (in which nu is smooth at M = 1:
/// d nu / d beta = beta^2 / ((1 + beta^2)(1 + beta^2 (g-1)/(g+1)))), kept inside a bracket that
/// shrinks with every step (bisection when a Newton step would leave it).
pub fn mach_from_nu(nu_rad: f64, gamma: f64) -> ModelResult<f64> {
    require_finite(nu_rad, "Prandtl-Meyer angle")?;
    require_gamma(gamma)?;
    if nu_rad < 0.0 {
        return Err(ModelError::InvalidInput(format!(
            "Prandtl-Meyer angle must be >= 0, got {nu_rad} rad"
        )));
    }
    let numax = nu_max(gamma);
    if nu_rad >= numax {
        return Err(ModelError::ExpansionLimit {
            mach: f64::INFINITY,
            turn_rad: nu_rad,
        });
    }
    if nu_rad == 0.0 {
        return Ok(1.0);
    }
    let kk = (gamma - 1.0) / (gamma + 1.0);
    // Start: small-angle nu ~ (2/(g+1)) beta^3 / 3 near M = 1 (the leading term of
    // d nu / d beta), large-angle from the vacuum limit nu_max - nu ~ (1 + 1/sqrt(kk)) / beta;
    // take the one that suits.
    let start = if nu_rad < 0.3 {
        (1.5 * (gamma + 1.0) * nu_rad).cbrt()
    } else {
        (1.0 + 1.0 / kk.sqrt()) / (numax - nu_rad)
    };
    invert(nu_rad, gamma, start)
}

/// d nu / d beta with beta = sqrt(M^2 - 1): differentiating
/// nu = k atan(beta / k) - atan(beta), k^2 = (g+1)/(g-1), gives
/// 1 / (1 + beta^2 / k^2) - 1 / (1 + beta^2) = (2 / (g+1)) beta^2 / ((1 + beta^2)(1 + beta^2 / k^2)).
fn dnu_dbeta(b: f64, gamma: f64) -> f64 {
    let kk = (gamma - 1.0) / (gamma + 1.0);
    (1.0 - kk) * b * b / ((1.0 + b * b) * (1.0 + kk * b * b))
}

/// Safeguarded Newton solution of nu(beta) = nu_rad from `start` (0 < nu_rad < nu_max checked by
/// the caller).
fn invert(nu_rad: f64, gamma: f64, start: f64) -> ModelResult<f64> {
    invert_observed(nu_rad, gamma, start, |_| ())
}

/// [`invert`], handing every iterate beta_k (before its Newton step) to `observe` (the tests
/// measure the order of convergence with it; in production it is a no-op that inlines away).
fn invert_observed(
    nu_rad: f64,
    gamma: f64,
    start: f64,
    mut observe: impl FnMut(f64),
) -> ModelResult<f64> {
    let k = ((gamma + 1.0) / (gamma - 1.0)).sqrt();
    // nu as a function of beta = sqrt(M^2 - 1)
    let f = |b: f64| k * (b / k).atan() - b.atan() - nu_rad;
    let mut b = start;
    let (mut lo, mut hi) = (0.0_f64, f64::INFINITY);
    let mut last_step = f64::INFINITY;
    for _ in 0..INVERSE_MAX_ITER {
        observe(b);
        let fb = f(b);
        if fb == 0.0 {
            return Ok((1.0 + b * b).sqrt());
        }
        if fb > 0.0 {
            hi = hi.min(b);
        } else {
            lo = lo.max(b);
        }
        let mut next = b - fb / dnu_dbeta(b, gamma);
        let step = (next - b).abs();
        // Converged, or at the round-off floor of nu (near M = 1, where nu is a difference of
        // nearly equal arctangents, the steps stop shrinking at about 1e-13 relative).
        if step <= INVERSE_REL_TOL * next || (step >= last_step && step <= ROUND_OFF_STEP * next) {
            return Ok((1.0 + next * next).sqrt());
        }
        last_step = step;
        if !(next > lo && next < hi) {
            next = if hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                2.0 * b.max(1.0)
            };
        }
        b = next;
    }
    Err(ModelError::NoConvergence(format!(
        "Prandtl-Meyer inverse at nu = {nu_rad} rad"
    )))
}

/// Order of the series of `z = 1 / beta` along the wave from the upstream state in [`expand`].
const WAVE_SERIES_ORDER: usize = 5;
/// Order of the series of a correction in [`expand`] (its step is small: see the tests).
const WAVE_CORRECTION_ORDER: usize = 5;
/// Largest first-order step `|dz| / z` of the series in [`expand`] (start or correction): beyond
/// it (large turns, or Mach numbers near 1 where z changes fast) the safeguarded Newton inverse
/// takes over. Below 1 it keeps the start inside the vacuum limit (see [`expand_counted`]).
const WAVE_START_MAX_STEP: f64 = 0.8;
/// Largest first-order step `|dz| / z` of a correction that may end the iteration (a larger one
/// is taken, and followed by another correction).
const WAVE_CORRECTION_MAX_STEP: f64 = 1e-3;
/// A correction has converged when its last series term is below this times z: with the terms
/// falling by the ratio `|dz| / z` (at most [`WAVE_CORRECTION_MAX_STEP`]), the terms left out
/// are smaller still, far below the rounding of z.
const WAVE_SERIES_TOL: f64 = 1e-17;
/// Corrections (each one evaluation of nu, two arctangents) before [`expand`] falls back to the
/// Newton inverse; one suffices at the turns the vehicle makes (see the tests).
const WAVE_MAX_CORRECTIONS: usize = 3;
/// Smallest upstream beta for the series path (M1 = sqrt(2)); below, the Newton inverse.
const WAVE_MIN_BETA: f64 = 1.0;

/// Taylor polynomial of order `N` of `z = 1 / beta` along a simple wave, at `nu0 + s` from
/// `z0 = z(nu0)`. From `d beta / d nu = 1 / (d nu / d beta)` (see [`dnu_dbeta`]),
/// `dz / dnu = -(h1 + g z^2 + h0 z^4)` with `h0 = (g+1)/2`, `h1 = (g-1)/2`: a polynomial, so the
/// scaled coefficients `c_k = z^(k)(nu0) s^k / k!` follow by power-series arithmetic,
/// `(k+1) c_(k+1) = -s (h1 [k = 0] + g S_k + h0 Q_k)` with `S = z^2`, `Q = S^2` (in z, nu is
/// nearly linear at high Mach: `nu_max - nu ~ (k^2 - 1) z`). Returns the sum, `|c_1|` (the
/// first-order step) and `|c_N|` (the last term, the size of what is left out).
#[inline(always)]
fn wave_series<const N: usize>(z0: f64, s: f64, gamma: f64) -> (f64, f64, f64) {
    let (h0, h1) = (0.5 * (gamma + 1.0), 0.5 * (gamma - 1.0));
    let mut c = [0.0; WAVE_SERIES_ORDER + 1];
    let mut sq = [0.0; WAVE_SERIES_ORDER + 1];
    debug_assert!(N <= WAVE_SERIES_ORDER);
    c[0] = z0;
    // Every inner loop runs over a constant range with the terms past k masked off, so that the
    // compiler unrolls both levels into straight-line code; the Cauchy products of the squares
    // take the symmetric halves, doubled, and the middle term.
    for k in 0..N {
        let mut half = 0.0;
        for i in 0..N {
            if 2 * i < k {
                half += c[i] * c[k - i];
            }
        }
        sq[k] = 2.0 * half + if k % 2 == 0 { c[k / 2] * c[k / 2] } else { 0.0 };
        let mut half = 0.0;
        for i in 0..N {
            if 2 * i < k {
                half += sq[i] * sq[k - i];
            }
        }
        let quart = 2.0 * half
            + if k % 2 == 0 {
                sq[k / 2] * sq[k / 2]
            } else {
                0.0
            };
        let constant = if k == 0 { h1 } else { 0.0 };
        c[k + 1] = -s * (constant + gamma * sq[k] + h0 * quart) * WAVE_RECIPROCALS[k];
    }
    let mut sum = c[N];
    for k in (0..N).rev() {
        sum += c[k];
    }
    (sum, c[1].abs(), c[N].abs())
}

/// `1 / (k + 1)` for the series recurrence of [`wave_series`].
const WAVE_RECIPROCALS: [f64; WAVE_SERIES_ORDER] =
    [1.0, 1.0 / 2.0, 1.0 / 3.0, 1.0 / 4.0, 1.0 / 5.0];

/// Expansion through `turn_rad` >= 0 from Mach m1 (>= 1): the downstream Mach number.
/// `ExpansionLimit` when nu(m1) + turn reaches the vacuum limit.
///
/// From `beta1 = sqrt(M1^2 - 1) >= 1` and turns well inside the vacuum limit, by series in
/// `z = 1 / beta` (`wave_series`): a start from `z1` over the turn, then corrections from the
/// start over the residual `nu(beta) - nu(beta1) - turn`, which the identity
/// `atan a - atan b = atan((a - b) / (1 + a b))` (a, b > 0) gives from the difference
/// `beta - beta1` without evaluating nu(M1). One correction reaches rounding at the vehicle's
/// turns (two arctangents in all). Otherwise, and if a correction does not converge, the
/// safeguarded Newton inverse of `nu(M1) + turn`. Equal to the Newton route to rounding.
pub fn expand(m1: f64, turn_rad: f64, gamma: f64) -> ModelResult<f64> {
    // one test on the happy path (finite, supersonic, a positive turn, gamma above 1)
    let usual = (1.0..f64::INFINITY).contains(&m1)
        && turn_rad > 0.0
        && turn_rad < f64::INFINITY
        && gamma > 1.0
        && gamma < f64::INFINITY;
    if usual {
        expand_counted(m1, turn_rad, gamma).0
    } else {
        expand_checked(m1, turn_rad, gamma)
    }
}

/// [`expand`] with its inputs checked one by one: the errors, and the zero turn.
#[cold]
fn expand_checked(m1: f64, turn_rad: f64, gamma: f64) -> ModelResult<f64> {
    require_finite(m1, "expansion upstream Mach")?;
    require_finite(turn_rad, "expansion turn angle")?;
    if m1 < 1.0 {
        return Err(ModelError::InvalidInput(format!(
            "Prandtl-Meyer expansion needs a supersonic upstream Mach number, got {m1}"
        )));
    }
    if turn_rad < 0.0 {
        return Err(ModelError::InvalidInput(format!(
            "expansion turn must be >= 0 (compressions are shocks), got {turn_rad} rad"
        )));
    }
    if turn_rad == 0.0 {
        return Ok(m1);
    }
    require_gamma(gamma)?;
    expand_counted(m1, turn_rad, gamma).0
}

/// [`expand`] past its input checks, with the number of corrections the series path took
/// (`WAVE_MAX_CORRECTIONS + 1` when the Newton inverse answered; the tests read it).
fn expand_counted(m1: f64, turn_rad: f64, gamma: f64) -> (ModelResult<f64>, usize) {
    let b1 = (m1 * m1 - 1.0).sqrt();
    if b1 >= WAVE_MIN_BETA {
        let z1 = 1.0 / b1;
        // |dz/dnu| <= h1 + g z1^2 + h0 z1^4 as z falls, so a first-order step below z1 keeps
        // the turn inside the vacuum limit (nu_max - nu(M1) >= z1 / |dz/dnu|(z1)).
        let (mut z, first, _) = wave_series::<WAVE_SERIES_ORDER>(z1, turn_rad, gamma);
        if first <= WAVE_START_MAX_STEP * z1 {
            let k = ((gamma + 1.0) / (gamma - 1.0)).sqrt();
            for round in 1..=WAVE_MAX_CORRECTIONS {
                if !(z > 0.0 && z < f64::INFINITY) {
                    break;
                }
                let b = 1.0 / z;
                let (d, bb1) = (b - b1, b * b1);
                let residual =
                    k * (k * d / (k * k + bb1)).atan() - (d / (1.0 + bb1)).atan() - turn_rad;
                let (next, first, last) = wave_series::<WAVE_CORRECTION_ORDER>(z, -residual, gamma);
                if first.is_nan() || first > WAVE_START_MAX_STEP * z {
                    break;
                }
                let converged =
                    first <= WAVE_CORRECTION_MAX_STEP * z && last <= WAVE_SERIES_TOL * z;
                z = next;
                if converged && z > 0.0 {
                    return (Ok((1.0 + z * z).sqrt() / z), round);
                }
            }
        }
    }
    let fallback = WAVE_MAX_CORRECTIONS + 1;
    let target = nu(m1, gamma) + turn_rad;
    if target >= nu_max(gamma) {
        return (
            Err(ModelError::ExpansionLimit { mach: m1, turn_rad }),
            fallback,
        );
    }
    // Start from the upstream state, one Newton step ahead: a few iterations for small turns.
    let slope = dnu_dbeta(b1, gamma);
    if b1 > 0.1 && slope > 0.0 {
        return (invert(target, gamma, b1 + turn_rad / slope), fallback);
    }
    let m2 = match mach_from_nu(target, gamma) {
        Err(ModelError::ExpansionLimit { .. }) => {
            Err(ModelError::ExpansionLimit { mach: m1, turn_rad })
        }
        other => other,
    };
    (m2, fallback)
}

/// d nu / dM (rad per unit Mach) = sqrt(M^2 - 1) / (M (1 + (g-1)/2 M^2)).
pub fn dnu_dmach(mach: f64, gamma: f64) -> f64 {
    (mach * mach - 1.0).max(0.0).sqrt() / (mach * total_temperature_ratio(mach, gamma))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// NACA 1135 Table I prints nu to 0.01 deg for gamma = 1.4.
    const TABLE_TOL_DEG: f64 = 0.006;

    /// NACA 1135 Table I (gamma = 1.4): nu(2) = 26.380 deg, nu(3) = 49.757 deg,
    /// nu(5) = 76.920 deg; nu_max = 130.454 deg.
    #[test]
    fn ref_naca1135_table1_nu() {
        for &(m, deg) in &[(2.0, 26.3798), (3.0, 49.7573), (5.0, 76.9202)] {
            assert!(
                (nu(m, 1.4).to_degrees() - deg).abs() < TABLE_TOL_DEG,
                "M {m}"
            );
        }
        assert!((nu_max(1.4).to_degrees() - 130.4541).abs() < 1e-3);
    }

    /// Inverse round trip to near machine precision from M = 1.0001 to M = 50.
    #[test]
    fn analytic_inverse_round_trip() {
        for &m in &[1.0001, 1.01, 1.3, 2.0, 4.0, 8.0, 20.0, 50.0] {
            let back = mach_from_nu(nu(m, 1.4), 1.4).unwrap();
            assert!((back / m - 1.0).abs() < 1e-11, "{m} -> {back}");
        }
        assert_eq!(mach_from_nu(0.0, 1.4).unwrap(), 1.0);
    }

    /// Expansion is additive in the turn angle and stops at the vacuum limit.
    #[test]
    fn analytic_expansion_additive_and_limited() {
        let a = expand(expand(3.0, 0.1, 1.4).unwrap(), 0.15, 1.4).unwrap();
        let b = expand(3.0, 0.25, 1.4).unwrap();
        assert!((a / b - 1.0).abs() < 1e-12);
        assert_eq!(expand(3.0, 0.0, 1.4).unwrap(), 3.0);
        assert!(matches!(
            expand(3.0, 1.8, 1.4),
            Err(ModelError::ExpansionLimit { .. })
        ));
        assert!(matches!(
            expand(3.0, -0.1, 1.4),
            Err(ModelError::InvalidInput(_))
        ));
        assert!(matches!(
            mach_from_nu(-0.1, 1.4),
            Err(ModelError::InvalidInput(_))
        ));
    }

    /// Newton's method with the exact derivative converges quadratically: once the relative error
    /// e_k of beta is below 1e-2, e_(k+1) <= C e_k^2. For Newton, C ~ |beta f''/(2 f')|, which
    /// tends to 1 at both ends (f' ~ beta^2 near M = 1, ~ 1/beta^2 at large M) and is below 2
    /// in between; QUADRATIC_C = 4 leaves a margin. A derivative wrong by a constant factor
    /// (e.g. 6/5, which converged with ratio 1/6) fails this at e_k < 1/24. Pairs whose next
    /// error is at round-off level (below ROUND_OFF) carry no information and are skipped.
    #[test]
    fn analytic_inverse_converges_quadratically() {
        const QUADRATIC_C: f64 = 4.0;
        const ASYMPTOTIC: f64 = 1e-2;
        const ROUND_OFF: f64 = 1e-13;
        const MAX_ITERATIONS: usize = 7;
        for &gamma in &[1.4, 1.3, 1.67] {
            for &m in &[1.001, 1.05, 1.3, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0, 50.0] {
                let exact_b = (m * m - 1.0_f64).sqrt();
                let target = nu(m, gamma);
                // The two entry points' starts: mach_from_nu's, and expand's from an upstream
                // Mach number 1 + (m - 1) / 1.5 (used there when its beta exceeds 0.1).
                let kk = (gamma - 1.0) / (gamma + 1.0);
                let start_nu = if target < 0.3 {
                    (1.5 * (gamma + 1.0) * target).cbrt()
                } else {
                    (1.0 + 1.0 / kk.sqrt()) / (nu_max(gamma) - target)
                };
                let m1 = 1.0 + (m - 1.0) / 1.5;
                let b1 = (m1 * m1 - 1.0_f64).sqrt();
                let start_expand = b1 + (target - nu(m1, gamma)) / dnu_dbeta(b1, gamma);
                let starts = if b1 > 0.1 {
                    vec![start_nu, start_expand]
                } else {
                    vec![start_nu]
                };
                for start in starts {
                    let mut errors = Vec::new();
                    let back = invert_observed(target, gamma, start, |b| {
                        errors.push((b / exact_b - 1.0).abs())
                    })
                    .unwrap();
                    // to rounding, which nu's flattening (nu' ~ 1/beta^2) magnifies like M
                    let rounding = 2e-15 * m;
                    assert!(
                        ((back / m) - 1.0).abs() < rounding,
                        "g {gamma} M {m}: {back}"
                    );
                    assert!(
                        errors.len() <= MAX_ITERATIONS,
                        "g {gamma} M {m}: {} iterations",
                        errors.len()
                    );
                    for pair in errors.windows(2) {
                        if pair[0] < ASYMPTOTIC && pair[1] > ROUND_OFF {
                            assert!(
                                pair[1] <= QUADRATIC_C * pair[0] * pair[0],
                                "g {gamma} M {m}: {errors:?}"
                            );
                        }
                    }
                }
            }
        }
    }

    /// The series path of `expand` equals the Newton inverse of nu(M1) + turn (the safeguarded
    /// route, tested above) to rounding, which nu's flattening magnifies like M2 (as above),
    /// over Mach 1.5 to 50, turns from 1e-9 rad to 0.8 rad and three gammas; and it takes the
    /// series path, with one correction, over the vehicle's large expansions (gamma = 1.4,
    /// Mach 4 to 8, turns up to 0.35 rad: the aft body and the elevator's lee side).
    #[test]
    fn analytic_expansion_series_equals_newton() {
        let mut series_taken = 0;
        for &gamma in &[1.4, 1.3, 5.0 / 3.0] {
            for &m1 in &[1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 12.0, 20.0, 50.0] {
                for &turn in &[1e-9, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.35, 0.5, 0.8] {
                    let target = nu(m1, gamma) + turn;
                    if target >= nu_max(gamma) {
                        continue;
                    }
                    let newton = mach_from_nu(target, gamma).unwrap();
                    let (m2, corrections) = expand_counted(m1, turn, gamma);
                    let m2 = m2.unwrap();
                    let what =
                        format!("g {gamma} M {m1} turn {turn}: {m2} {newton} ({corrections})");
                    assert!((m2 / newton - 1.0).abs() < 4e-15 * newton, "{what}");
                    if corrections <= WAVE_MAX_CORRECTIONS {
                        series_taken += 1;
                    }
                    if gamma == 1.4 && (4.0..=8.0).contains(&m1) && turn <= 0.35 {
                        assert_eq!(corrections, 1, "{what}");
                    }
                }
            }
        }
        // most of the grid goes the series way (the rest: large turns at low Mach)
        assert!(series_taken > 200, "{series_taken}");
    }

    /// The series path reports the vacuum limit like the Newton route (through its fallback)
    /// and keeps the small-beta domain to Newton.
    #[test]
    fn analytic_expansion_series_limits() {
        // nu_max - nu(4) = 1.4232 rad at gamma = 1.4
        let room = nu_max(1.4) - nu(4.0, 1.4);
        assert!(expand(4.0, room * (1.0 - 1e-6), 1.4).is_ok());
        assert!(matches!(
            expand(4.0, room * (1.0 + 1e-9), 1.4),
            Err(ModelError::ExpansionLimit { .. })
        ));
        let (m2, corrections) = expand_counted(1.2, 0.01, 1.4);
        assert_eq!(corrections, WAVE_MAX_CORRECTIONS + 1);
        assert!(
            (m2.unwrap() / mach_from_nu(nu(1.2, 1.4) + 0.01, 1.4).unwrap() - 1.0).abs() < 1e-14
        );
    }

    /// The analytic derivative matches a central difference of nu.
    #[test]
    fn analytic_derivative_matches_difference() {
        let h = 1e-6;
        for &m in &[1.5, 3.0, 8.0] {
            let fd = (nu(m + h, 1.4) - nu(m - h, 1.4)) / (2.0 * h);
            assert!((fd / dnu_dmach(m, 1.4) - 1.0).abs() < 1e-7);
            // and d nu / d beta, the Newton slope, against a difference in beta
            let b = (m * m - 1.0_f64).sqrt();
            let nu_b = |b: f64| nu((1.0 + b * b).sqrt(), 1.4);
            let fd_b = (nu_b(b + h) - nu_b(b - h)) / (2.0 * h);
            assert!((fd_b / dnu_dbeta(b, 1.4) - 1.0).abs() < 1e-7, "M {m}");
        }
    }
}
