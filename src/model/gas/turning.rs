//! A supersonic stream turned through a small or large angle: a weak oblique shock when it turns
//! into itself (compression), a Prandtl-Meyer expansion otherwise, with cheap forms for the small
//! turns that a bent, panelled outline produces between panels.
//!
//! **Small turns.** With `beta = sqrt(M1^2 - 1)` and `f = M1^4 / beta^3`, the turn is small when
//! `eps = |theta| f <= SERIES_MAX_EPS` (for `M1 >> 1`, `f ~ M1`: the hypersonic similarity
//! parameter `M1 theta`; near `M1 = 1`, `f ~ 1 / beta^3`, the transonic one), `M1 >= 3` and
//! `gamma` in `[1.1, 5/3]`.
//!
//! * Expansion: a simple wave obeys the autonomous equations (theta positive for compression)
//!   `d beta / d theta = -(gamma + (g-1)/2 beta^2 + (g+1)/2 / beta^2)` (from
//!   `d nu / d M`, NACA 1135 eq. 171) and `d ln p / d theta = gamma M^2 / beta`. Their Taylor
//!   coefficients to order [`ORDER`] are generated from `beta1` by power-series arithmetic
//!   (recurrences below); `T2/T1 = X1 / X2` with `X = 1 + (g-1)/2 M^2` is exact given `beta2`.
//! * Compression: the shock relations depend on the shock only through
//!   `w = M1^2 sin^2(beta_s) - 1`, and the theta-beta-M relation (NACA 1135 eq. 139) becomes
//!   `tan(theta) = G(w) = 2 w sqrt((beta^2 - w) / (1 + w)) / ((g+1) M1^2 - 2 w)`. `w` is solved
//!   by Newton's method from its third-order series and the ratios follow exactly
//!   (`p2/p1 = 1 + 2 g w / (g+1)`, NACA 1135 eqs. 128-130; `M2` from the conserved total
//!   temperature): no cubic, no trigonometry but one `tan`, and full precision down to
//!   `theta = 1e-12` (where the cubic's double root needs polishing).
//!
//! **Error bound of the expansion series** (`ORDER` = N = 6). Because the equations are
//! autonomous, the (N+1)-th derivative of `p(theta)/p1` at an intermediate turn `xi` is
//! `(N+1)! (p(xi)/p1) c_(N+1)(beta(xi))`, with `c_k(b)` the k-th series coefficient started from
//! `b`; the same holds for `beta(theta)`. With the constants below (bounds of
//! `|c_7| / f^7`, `|beta_7| / (beta f^7)`, `|d ln f / d theta| / f` and `|d ln beta / d theta| / f`
//! over `M >= 0.95 * 3` and the gamma band; each ratio tends to a finite limit as `M -> infinity`,
//! and the test `analytic_series_constants_bound_the_coefficients` scans them), Lagrange's
//! remainder gives for the relative errors of `p2/p1` and of `beta2`
//!
//! `err <= SERIES_C exp((2 gamma + KAPPA_BETA) e) e^7`, with `e = eps / (1 - KAPPA_F eps)`,
//!
//! since along the turn `f` grows at most like `f1 / (1 - KAPPA_F f1 xi)`, `p` and `beta` change
//! by at most the exponential factor, and `gamma M^2 / beta <= gamma f`. At
//! `eps = SERIES_MAX_EPS` this is below [`SERIES_TOL`] (1e-13); the test
//! `analytic_expansion_series_within_bound` checks the bound against the exact solver.

use crate::model::error::ModelResult;
use crate::model::gas::isentropic::{pressure_ratio_between, temperature_ratio_between};
use crate::model::gas::oblique_shock;
use crate::model::gas::prandtl_meyer::expand;

/// The state behind a turn, as ratios to the state ahead of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turned {
    /// Static pressure ratio p2/p1 (-).
    pub p2_p1: f64,
    /// Static temperature ratio T2/T1 (-).
    pub t2_t1: f64,
    /// Downstream Mach number (-).
    pub m2: f64,
}

/// Order of the expansion series.
pub const ORDER: usize = 6;
/// Largest `eps = |theta| M^4 / beta^3` for the small-turn forms (see the module doc).
pub const SERIES_MAX_EPS: f64 = 0.035;
/// Smallest upstream Mach number for the small-turn forms.
pub const SERIES_MIN_MACH: f64 = 3.0;
/// The band of gamma over which the bound's constants were established.
pub const SERIES_GAMMA: (f64, f64) = (1.1, 5.0 / 3.0);
/// Bound on `|c_7(b)| / f^7` and `|beta_7(b)| / (beta f^7)` (scanned sup 5.9e-4 and 4.7e-4).
pub const SERIES_C: f64 = 1e-3;
/// Bound on `|d ln f / d theta| / f` along a simple wave (scanned sup 0.335).
pub const KAPPA_F: f64 = 0.35;
/// Bound on `|d ln beta / d theta| / f` along a simple wave (scanned sup 0.458).
pub const KAPPA_BETA: f64 = 0.5;
/// What the bound guarantees at `SERIES_MAX_EPS` (relative, on p2/p1 and on beta2).
pub const SERIES_TOL: f64 = 1e-13;
/// Newton iterations allowed for the small shock (two or three from the third-order start).
const SHOCK_MAX_ITER: usize = 5;
/// Relative Newton step of `w` at which the small shock has converged (quadratic convergence:
/// the error left is of the order of the step squared, far below rounding).
const SHOCK_STEP_TOL: f64 = 1e-11;

/// The a-priori bound on the relative error of the expansion series at `eps` (see module doc);
/// infinite where it does not apply (`KAPPA_F eps >= 1`).
pub fn series_error_bound(eps: f64, gamma: f64) -> f64 {
    if KAPPA_F * eps >= 1.0 {
        return f64::INFINITY;
    }
    let e = eps / (1.0 - KAPPA_F * eps);
    SERIES_C * ((2.0 * gamma + KAPPA_BETA) * e).exp() * e.powi(ORDER as i32 + 1)
}

/// Turns the stream at Mach `m1` through `turn_rad` (positive: into the flow, a weak oblique
/// shock; negative: a Prandtl-Meyer expansion; zero: nothing). Small turns take the forms of the
/// module doc, larger ones the exact solvers, whose errors they pass on (`DetachedShock`,
/// `ExpansionLimit`, `InvalidInput`).
pub fn turn(m1: f64, turn_rad: f64, gamma: f64) -> ModelResult<Turned> {
    if turn_rad == 0.0 && m1.is_finite() && m1 >= 1.0 {
        return Ok(Turned {
            p2_p1: 1.0,
            t2_t1: 1.0,
            m2: m1,
        });
    }
    if let Some(small) = SmallTurn::new(m1, turn_rad, gamma) {
        let done = if turn_rad > 0.0 {
            small.shock()
        } else {
            Some(small.expansion())
        };
        if let Some(t) = done {
            return Ok(t);
        }
    }
    exact(m1, turn_rad, gamma)
}

/// The exact solvers: [`oblique_shock::weak`] or [`expand`] with the isentropic ratios.
pub fn exact(m1: f64, turn_rad: f64, gamma: f64) -> ModelResult<Turned> {
    if turn_rad > 0.0 {
        let s = oblique_shock::weak(m1, turn_rad, gamma)?;
        Ok(Turned {
            p2_p1: s.p2_p1,
            t2_t1: s.t2_t1,
            m2: s.m2,
        })
    } else {
        let m2 = expand(m1, -turn_rad, gamma)?;
        Ok(Turned {
            p2_p1: pressure_ratio_between(m1, m2, gamma),
            t2_t1: temperature_ratio_between(m1, m2, gamma),
            m2,
        })
    }
}

/// A turn inside the small-turn domain, with the upstream quantities both forms need.
struct SmallTurn {
    theta: f64,
    gamma: f64,
    /// M1^2
    u: f64,
    /// sqrt(M1^2 - 1)
    beta: f64,
}

impl SmallTurn {
    /// `None` unless `m1`, `theta`, `gamma` lie in the small-turn domain (NaN is outside).
    fn new(m1: f64, theta: f64, gamma: f64) -> Option<SmallTurn> {
        if !(m1 >= SERIES_MIN_MACH && gamma >= SERIES_GAMMA.0 && gamma <= SERIES_GAMMA.1) {
            return None;
        }
        let u = m1 * m1;
        let beta = (u - 1.0).sqrt();
        let eps = theta.abs() * u * u / (beta * beta * beta);
        (eps <= SERIES_MAX_EPS).then_some(SmallTurn {
            theta,
            gamma,
            u,
            beta,
        })
    }

    /// `X = T0/T = (g+1)/2 + (g-1)/2 beta^2` at `beta`.
    fn x_of(&self, beta: f64) -> f64 {
        0.5 * (self.gamma + 1.0) + 0.5 * (self.gamma - 1.0) * beta * beta
    }

    /// Taylor coefficients (in theta) of beta(theta) and p(theta)/p1 along a simple wave, orders
    /// 0..=n-1, by power-series arithmetic on `beta' = -(g + h1 beta^2 + h0 / beta^2)` and
    /// `(ln p)' = g (beta + 1 / beta)`, h0 = (g+1)/2, h1 = (g-1)/2.
    fn simple_wave_series<const N: usize>(beta1: f64, gamma: f64) -> ([f64; N], [f64; N]) {
        let (h0, h1) = (0.5 * (gamma + 1.0), 0.5 * (gamma - 1.0));
        let mut b = [0.0; N]; // beta
        let mut r = [0.0; N]; // 1 / beta
        let mut p = [0.0; N]; // p / p1
        let mut q = [0.0; N]; // (ln p)'
        b[0] = beta1;
        r[0] = 1.0 / beta1;
        p[0] = 1.0;
        // Every inner loop runs over all N indices with the terms past k masked off, so that
        // its trip count is a constant and the compiler unrolls both levels into straight-line
        // code (the sums are the same, in the same order, as over 0..=k).
        for k in 0..N - 1 {
            if k > 0 {
                let mut s = 0.0;
                for i in 1..N {
                    if i <= k {
                        s += b[i] * r[k - i];
                    }
                }
                r[k] = -s * r[0];
            }
            let (mut b2, mut r2, mut pq) = (0.0, 0.0, 0.0);
            q[k] = gamma * (b[k] + r[k]);
            for i in 0..N {
                if i <= k {
                    b2 += b[i] * b[k - i];
                    r2 += r[i] * r[k - i];
                    pq += p[i] * q[k - i];
                }
            }
            let constant = if k == 0 { gamma } else { 0.0 };
            let step = 1.0 / (k + 1) as f64;
            b[k + 1] = -(constant + h1 * b2 + h0 * r2) * step;
            p[k + 1] = pq * step;
        }
        (b, p)
    }

    /// The expansion by the series of order [`ORDER`] (the error bound of the module doc).
    fn expansion(&self) -> Turned {
        let (b, p) = Self::simple_wave_series::<{ ORDER + 1 }>(self.beta, self.gamma);
        let horner = |c: &[f64]| c.iter().rev().fold(0.0, |acc, &ck| acc * self.theta + ck);
        let beta2 = horner(&b);
        Turned {
            p2_p1: horner(&p),
            t2_t1: self.x_of(self.beta) / self.x_of(beta2),
            m2: (1.0 + beta2 * beta2).sqrt(),
        }
    }

    /// The weak shock from the normal-Mach excess `w`, solved by Newton's method on
    /// `G(w) = tan(theta)` from its third-order series (coefficients from reverting G, NACA 1135
    /// eq. 139). `None` if Newton does not settle (the caller then uses the exact solver).
    fn shock(&self) -> Option<Turned> {
        let (g, u, b) = (self.gamma, self.u, self.beta);
        let (gp1, b2) = (g + 1.0, b * b);
        let th = self.theta;
        let w1 = u * gp1 / (2.0 * b);
        let w2 = u * gp1 * (gp1 * b2 * b2 + 2.0 * (g - 1.0) * b2 + gp1) / (8.0 * b2 * b2);
        let w3 = u
            * gp1
            * (3.0 * gp1 * gp1 * b2.powi(4)
                + (24.0 * g * g - 24.0 * g - 16.0) * b2.powi(3)
                + (54.0 * g * g - 36.0 * g + 6.0) * b2 * b2
                + (48.0 * g * g + 24.0 * g - 24.0) * b2
                + 15.0 * gp1 * gp1)
            / (192.0 * b2.powi(3) * b);
        let mut w = th * (w1 + th * (w2 + th * w3));
        let t = th.tan();
        let mut converged = false;
        for _ in 0..SHOCK_MAX_ITER {
            let den = gp1 * u - 2.0 * w;
            let gw = 2.0 * w * ((b2 - w) / (1.0 + w)).sqrt() / den;
            // G'/G = 1/w - 1/(2 (beta^2 - w)) - 1/(2 (1 + w)) + 2/D
            let dlog = 1.0 / w - 0.5 / (b2 - w) - 0.5 / (1.0 + w) + 2.0 / den;
            let dw = (1.0 - t / gw) / dlog;
            w -= dw;
            if dw.abs() <= SHOCK_STEP_TOL * w {
                converged = true;
                break;
            }
        }
        if !(converged && w > 0.0) {
            return None;
        }
        let p2_p1 = 1.0 + 2.0 * g * w / gp1;
        let rho2_rho1 = gp1 * (1.0 + w) / (gp1 + (g - 1.0) * w);
        let t2_t1 = p2_p1 / rho2_rho1;
        // Total temperature is conserved: X2 = X1 T1/T2, M2^2 = 2 (X2 - 1) / (g - 1).
        let x2 = self.x_of(b) / t2_t1;
        Some(Turned {
            p2_p1,
            t2_t1,
            m2: (2.0 * (x2 - 1.0) / (g - 1.0)).sqrt(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::error::ModelError;

    /// The gammas and upstream Mach numbers the tests scan: the band's ends and air, and Mach
    /// numbers from 5 % below the series' lowest (a compression slows the stream) to 1e4.
    const GAMMAS: [f64; 6] = [1.1, 1.2, 1.3, 1.4, 1.5, 5.0 / 3.0];

    fn machs(n: usize) -> impl Iterator<Item = f64> {
        let (lo, hi) = (0.95 * SERIES_MIN_MACH, 1e4_f64);
        (0..n).map(move |i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
    }

    /// f = M^4 / beta^3 of the module doc.
    fn f_of(beta: f64) -> f64 {
        let u = 1.0 + beta * beta;
        u * u / (beta * beta * beta)
    }

    /// The constants of the error bound bound what they claim to over the domain: the 7th
    /// coefficients of p/p1 and of beta against f^7, and the growth rates of f and of beta along
    /// a simple wave against f.
    #[test]
    fn analytic_series_constants_bound_the_coefficients() {
        for &g in &GAMMAS {
            for m in machs(3000) {
                let b = (m * m - 1.0_f64).sqrt();
                let (bs, ps) = SmallTurn::simple_wave_series::<{ ORDER + 2 }>(b, g);
                let f = f_of(b);
                let f7 = f.powi(ORDER as i32 + 1);
                assert!(ps[ORDER + 1].abs() <= SERIES_C * f7, "g {g} M {m}");
                assert!(bs[ORDER + 1].abs() <= SERIES_C * b * f7, "g {g} M {m}");
                // beta' and d ln f / d beta = (beta^2 - 3) / (beta (1 + beta^2))
                let db = bs[1];
                let dlnf = (b * b - 3.0) / (b * (1.0 + b * b));
                assert!((dlnf * db).abs() <= KAPPA_F * f, "g {g} M {m}");
                assert!((db / b).abs() <= KAPPA_BETA * f, "g {g} M {m}");
            }
        }
        // The bound meets its promise at the threshold.
        assert!(series_error_bound(SERIES_MAX_EPS, SERIES_GAMMA.1) <= SERIES_TOL);
    }

    /// The series' first coefficients are the classical second-order (Busemann) theory:
    /// p/p1 = 1 + g M^2/beta theta + g M^2 ((g+1) M^4 - 4 beta^2) / (4 beta^4) theta^2.
    #[test]
    fn analytic_series_starts_as_busemann() {
        let (g, m) = (1.4, 8.0_f64);
        let (u, b) = (m * m, (m * m - 1.0_f64).sqrt());
        let (_, p) = SmallTurn::simple_wave_series::<3>(b, g);
        let c1 = g * u / b;
        let c2 = g * u * ((g + 1.0) * u * u - 4.0 * b * b) / (4.0 * b.powi(4));
        assert!((p[1] / c1 - 1.0).abs() < 1e-14 && (p[2] / c2 - 1.0).abs() < 1e-14);
    }

    /// Round-off of the exact solver's p2/p1 and M2 and of the series' own arithmetic: the
    /// Newton inverse leaves up to about 1.5e-14 on beta (more at high Mach), which
    /// p2/p1 = (X1/X2)^(g/(g-1)) amplifies by 2 g/(g-1) (22 at gamma = 1.1).
    fn exact_rounding(g: f64) -> f64 {
        3e-14 * g / (g - 1.0)
    }

    /// The expansion series against the exact Prandtl-Meyer solution, inside the bound, over the
    /// domain: at the threshold (where the bound is 1e-13) and beyond it up to eps = 0.5 (where
    /// the errors, up to 1e-6, are far above rounding and so test the bound itself).
    #[test]
    fn analytic_expansion_series_within_bound() {
        for &g in &GAMMAS {
            // Up to M = 50: beyond it the reference's own rounding (X1/X2 to a high power)
            // grows past the bound; the coefficient scan above covers M to 1e4.
            for m in machs(400).filter(|&m| (SERIES_MIN_MACH..=50.0).contains(&m)) {
                let b = (m * m - 1.0_f64).sqrt();
                for &eps in &[1e-6, 1e-3, 0.01, SERIES_MAX_EPS, 0.1, 0.2, 0.5] {
                    let theta = -eps / f_of(b);
                    let turn = SmallTurn {
                        theta,
                        gamma: g,
                        u: m * m,
                        beta: b,
                    };
                    let s = turn.expansion();
                    let e = exact(m, theta, g).unwrap();
                    let bound = series_error_bound(eps, g) + exact_rounding(g);
                    let dp = (s.p2_p1 / e.p2_p1 - 1.0).abs();
                    let b2 = (s.m2 * s.m2 - 1.0).sqrt();
                    let b2_exact = (e.m2 * e.m2 - 1.0).sqrt();
                    let dbeta = (b2 / b2_exact - 1.0).abs();
                    assert!(dp <= bound, "g {g} M {m} eps {eps}: p {dp:e} > {bound:e}");
                    assert!(dbeta <= bound, "g {g} M {m} eps {eps}: beta {dbeta:e}");
                    // T2/T1 = X1/X2 follows beta2 to twice its relative error.
                    assert!((s.t2_t1 / e.t2_t1 - 1.0).abs() <= 2.0 * bound);
                }
            }
        }
    }

    /// Relative agreement of the small-shock Newton solution with the closed-form cubic (both
    /// exact; the cubic's own rounding, polished, is about 1e-14 on p2/p1).
    const SHOCK_AGREEMENT: f64 = 1e-13;

    /// The small shock (Newton on w) equals the exact weak shock over the small-turn domain, and
    /// `turn` is continuous across the threshold to the same precision.
    #[test]
    fn analytic_small_shock_equals_cubic() {
        for &g in &GAMMAS {
            for m in machs(200).filter(|&m| (SERIES_MIN_MACH..50.0).contains(&m)) {
                let b = (m * m - 1.0_f64).sqrt();
                // (the threshold itself, less rounding, so that it falls inside)
                for &eps in &[1e-4, 1e-3, 0.01, SERIES_MAX_EPS * (1.0 - 1e-12)] {
                    let theta = eps / f_of(b);
                    let s = SmallTurn::new(m, theta, g).unwrap().shock().unwrap();
                    let e = exact(m, theta, g).unwrap();
                    // p2/p1 - 1 is the physical increment: compare it, not p2/p1.
                    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
                    let tol = SHOCK_AGREEMENT / eps.min(1.0);
                    assert!(
                        rel(s.p2_p1 - 1.0, e.p2_p1 - 1.0) < tol,
                        "g {g} M {m} eps {eps}"
                    );
                    assert!(
                        rel(s.t2_t1, e.t2_t1) < SHOCK_AGREEMENT,
                        "g {g} M {m} eps {eps}"
                    );
                    assert!(rel(s.m2, e.m2) < SHOCK_AGREEMENT, "g {g} M {m} eps {eps}");
                }
                for sign in [1.0, -1.0] {
                    let edge = sign * SERIES_MAX_EPS / f_of(b);
                    let inside = turn(m, edge, g).unwrap();
                    let outside = turn(m, edge * (1.0 + 1e-12), g).unwrap();
                    assert!((inside.p2_p1 / outside.p2_p1 - 1.0).abs() < 2e-13, "M {m}");
                    assert!((inside.m2 / outside.m2 - 1.0).abs() < 2e-13, "M {m}");
                }
            }
        }
    }

    /// Tiny compressions (1e-12 rad, as a nearly straight bent outline gives) keep the linear
    /// pressure rise g M^2 theta / beta to the second-order term (the closed-form cubic needs
    /// its polish for this).
    #[test]
    fn analytic_tiny_compression_linear() {
        let (g, m) = (1.4, 8.0_f64);
        let slope = g * m * m / (m * m - 1.0_f64).sqrt();
        for &d in &[1e-12, 1e-9, 1e-6] {
            let t = turn(m, d, g).unwrap();
            let ratio = (t.p2_p1 - 1.0) / d / slope;
            // The second-order coefficient / the first is about 4.8 at M = 8 (Busemann); p2/p1
            // itself is stored to half an ulp of 1, which (p2/p1 - 1) / d magnifies.
            let representation = f64::EPSILON / (slope * d);
            assert!(
                (ratio - 1.0).abs() < 6.0 * d + representation,
                "{d}: {ratio}"
            );
        }
    }

    /// Outside the domain the exact solvers answer, with their errors.
    #[test]
    fn analytic_large_turns_and_errors_are_the_exact_solvers() {
        assert_eq!(turn(8.0, 0.2, 1.4).unwrap(), exact(8.0, 0.2, 1.4).unwrap());
        assert_eq!(
            turn(2.0, -0.001, 1.4).unwrap(),
            exact(2.0, -0.001, 1.4).unwrap()
        );
        assert_eq!(turn(8.0, 0.0, 1.4).unwrap().m2, 8.0);
        assert!(matches!(
            turn(2.0, 1.0, 1.4),
            Err(ModelError::DetachedShock { .. })
        ));
        assert!(turn(0.8, -0.001, 1.4).is_err());
        assert!(turn(f64::NAN, 0.001, 1.4).is_err());
        assert!(turn(8.0, f64::NAN, 1.4).is_err());
    }
}
