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
//!   coefficients to an order N of 2 to [`ORDER`] (the lowest whose error bound, below, meets
//!   [`SERIES_TOL`] at the turn's `eps`: [`series_order`]) are generated from `beta1` by
//!   power-series arithmetic (recurrences below); `T2/T1 = X1 / X2` with
//!   `X = 1 + (g-1)/2 M^2` is exact given `beta2`.
//! * Compression: the shock relations depend on the shock only through
//!   `w = M1^2 sin^2(beta_s) - 1`, and the theta-beta-M relation (NACA 1135 eq. 139) becomes
//!   `tan(theta) = G(w) = 2 w sqrt((beta^2 - w) / (1 + w)) / ((g+1) M1^2 - 2 w)`. `w` is solved
//!   by Newton's method from its third-order series and the ratios follow exactly
//!   (`p2/p1 = 1 + 2 g w / (g+1)`, NACA 1135 eqs. 128-130; `M2` from the conserved total
//!   temperature): no cubic, no trigonometry but one `tan`, and full precision down to
//!   `theta = 1e-12` (where the cubic's double root needs polishing).
//!
//! **Error bound of the expansion series** (order N). Because the equations are
//! autonomous, the (N+1)-th derivative of `p(theta)/p1` at an intermediate turn `xi` is
//! `(N+1)! (p(xi)/p1) c_(N+1)(beta(xi))`, with `c_k(b)` the k-th series coefficient started from
//! `b`; the same holds for `beta(theta)`. With the constants below (bounds `C_N` of
//! `|c_(N+1)| / f^(N+1)` and `|beta_(N+1)| / (beta f^(N+1))`, [`SERIES_C`], and of
//! `|d ln f / d theta| / f` and `|d ln beta / d theta| / f`
//! over `M >= 0.95 * 3` and the gamma band; each ratio tends to a finite limit as `M -> infinity`,
//! and the test `analytic_series_constants_bound_the_coefficients` scans them), Lagrange's
//! remainder gives for the relative errors of `p2/p1` and of `beta2`
//!
//! `err <= C_N exp((2 gamma + KAPPA_BETA) e) e^(N+1)`, with `e = eps / (1 - KAPPA_F eps)`,
//!
//! since along the turn `f` grows at most like `f1 / (1 - KAPPA_F f1 xi)`, `p` and `beta` change
//! by at most the exponential factor, and `gamma M^2 / beta <= gamma f`. Up to the largest
//! `eps` of each order in [`SERIES_ORDER_EPS`] (order 6 up to `SERIES_MAX_EPS`) this is below
//! [`SERIES_TOL`] (1e-13); the test `analytic_expansion_series_within_bound` checks the bound
//! against the exact solver.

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
    /// `sqrt(M2^2 - 1)` (-), NaN downstream of a shock that leaves the flow subsonic: what a
    /// following turn needs first, without a square root of `m2` on the march's chain.
    pub beta2: f64,
}

/// Highest order of the expansion series (the order used up to `SERIES_MAX_EPS`).
pub const ORDER: usize = 6;
/// Lower orders and the largest `eps` at which each meets [`SERIES_TOL`] (at gamma = 5/3, the
/// worst of the band; the test `analytic_series_constants_bound_the_coefficients` checks them).
pub const SERIES_ORDER_EPS: [(usize, f64); 4] = [(2, 5e-5), (3, 9e-4), (4, 6e-3), (5, 1.8e-2)];
/// Largest `eps = |theta| M^4 / beta^3` for the small-turn forms (see the module doc).
pub const SERIES_MAX_EPS: f64 = 0.035;
/// Smallest upstream Mach number for the small-turn forms.
pub const SERIES_MIN_MACH: f64 = 3.0;
/// The band of gamma over which the bound's constants were established.
pub const SERIES_GAMMA: (f64, f64) = (1.1, 5.0 / 3.0);
/// `C_N` by order N (index): bound on `|c_(N+1)(b)| / f^(N+1)` and
/// `|beta_(N+1)(b)| / (beta f^(N+1))`; the scanned suprema of the larger of the two are 0.370,
/// 6.17e-2, 8.23e-3, 1.37e-3 and 5.79e-4 for N = 2 to 6.
pub const SERIES_C: [f64; ORDER + 1] = [f64::INFINITY, f64::INFINITY, 0.5, 0.1, 0.012, 2e-3, 1e-3];
/// Bound on `|d ln f / d theta| / f` along a simple wave (scanned sup 0.335).
pub const KAPPA_F: f64 = 0.35;
/// Bound on `|d ln beta / d theta| / f` along a simple wave (scanned sup 0.458).
pub const KAPPA_BETA: f64 = 0.5;
/// What the bound guarantees at `SERIES_MAX_EPS` (relative, on p2/p1 and on beta2).
pub const SERIES_TOL: f64 = 1e-13;
/// Newton iterations allowed for the small shock (one or two from the third-order start).
const SHOCK_MAX_ITER: usize = 5;
/// Relative Newton step of `w` at which the small shock has converged. The step is Newton's on
/// the cubic `F(w) = 4 w^2 (beta^2 - w) - tan^2(theta) (1 + w) D^2` (`G(w)^2 = tan^2(theta)`
/// multiplied by its positive denominator, `D = (g+1) M1^2 - 2 w`: no square root and one
/// division a step); near the small roots `F ~ 4 beta^2 (w^2 - w*^2)`, so the relative error
/// left after a step `dw` is `(dw/w)^2 / 2` to leading order (5e-16 at this tolerance; the test
/// `analytic_small_shock_equals_cubic` checks 1e-13 against the exact weak shock). From the
/// third-order start (relative error ~ eps^3) the vehicle's small shocks take one step.
const SHOCK_STEP_TOL: f64 = 3e-8;
/// Largest |theta| of the small-turn domain: `SERIES_MAX_EPS / f(M = 3)` (f = M^4/beta^3 grows
/// with M above M = 2), 0.00978 rad.
const SMALL_TURN_MAX_RAD: f64 = 0.009_78;

/// tan(theta) for |theta| <= [`SMALL_TURN_MAX_RAD`] by its Taylor series to theta^7
/// (Abramowitz and Stegun 4.3.67): the first term left out, 62 theta^9 / 2835, is below 2e-18
/// of tan(theta) there (rounding dominates).
fn tan_small(theta: f64) -> f64 {
    debug_assert!(theta.abs() <= SMALL_TURN_MAX_RAD);
    let t2 = theta * theta;
    theta * (1.0 + t2 * (1.0 / 3.0 + t2 * (2.0 / 15.0 + t2 * (17.0 / 315.0))))
}

/// The a-priori bound on the relative error of the expansion series of order `order` (2 to
/// [`ORDER`]) at `eps` (see module doc); infinite where it does not apply (`KAPPA_F eps >= 1`).
pub fn series_error_bound(eps: f64, gamma: f64, order: usize) -> f64 {
    if KAPPA_F * eps >= 1.0 {
        return f64::INFINITY;
    }
    let e = eps / (1.0 - KAPPA_F * eps);
    SERIES_C[order] * ((2.0 * gamma + KAPPA_BETA) * e).exp() * e.powi(order as i32 + 1)
}

/// The order of the expansion series at `eps`: the lowest of [`SERIES_ORDER_EPS`] that covers
/// it, else [`ORDER`].
pub fn series_order(eps: f64) -> usize {
    SERIES_ORDER_EPS
        .iter()
        .find(|&&(_, largest)| eps <= largest)
        .map_or(ORDER, |&(order, _)| order)
}

/// The constants of gamma that the small-turn forms read, computed once per gas instead of at
/// every turn (each by the expression the forms wrote out before: the same bits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurnGas {
    gamma: f64,
    /// gamma lies in the band [`SERIES_GAMMA`] of the series' error bound.
    in_band: bool,
    /// (g+1)/2 and (g-1)/2.
    h0: f64,
    h1: f64,
    /// g + 1, g - 1 and 2 (g - 1).
    gp1: f64,
    gm1: f64,
    two_gm1: f64,
    /// The polynomials in g of the small shock's third-order coefficient (`SmallTurn::shock`):
    /// 3 (g+1)^2, 24 g^2 - 24 g - 16, 54 g^2 - 36 g + 6, 48 g^2 + 24 g - 24, 15 (g+1)^2.
    w3: [f64; 5],
    /// 2 g / (g+1) (p2/p1 - 1 per w) and 2 / (g-1) (M^2 per X - 1).
    p_per_w: f64,
    u_per_x: f64,
}

impl TurnGas {
    pub fn new(gamma: f64) -> TurnGas {
        let g = gamma;
        let (gp1, gm1) = (g + 1.0, g - 1.0);
        TurnGas {
            gamma,
            in_band: g >= SERIES_GAMMA.0 && g <= SERIES_GAMMA.1,
            h0: 0.5 * gp1,
            h1: 0.5 * gm1,
            gp1,
            gm1,
            two_gm1: 2.0 * gm1,
            w3: [
                3.0 * gp1 * gp1,
                24.0 * g * g - 24.0 * g - 16.0,
                54.0 * g * g - 36.0 * g + 6.0,
                48.0 * g * g + 24.0 * g - 24.0,
                15.0 * gp1 * gp1,
            ],
            p_per_w: 2.0 * g / gp1,
            u_per_x: 2.0 / gm1,
        }
    }

    /// The ratio of specific heats.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
}

/// Turns the stream at Mach `m1` through `turn_rad` (positive: into the flow, a weak oblique
/// shock; negative: a Prandtl-Meyer expansion; zero: nothing). Small turns take the forms of the
/// module doc, larger ones the exact solvers, whose errors they pass on (`DetachedShock`,
/// `ExpansionLimit`, `InvalidInput`).
pub fn turn(m1: f64, turn_rad: f64, gamma: f64) -> ModelResult<Turned> {
    turn_from(m1, beta_of(m1), turn_rad, &TurnGas::new(gamma))
}

/// [`turn`] with `beta1 = sqrt(M1^2 - 1)` given (a march carries it from the turn before, as
/// [`Turned::beta2`]), in the gas `gas`.
pub fn turn_from(m1: f64, beta1: f64, turn_rad: f64, gas: &TurnGas) -> ModelResult<Turned> {
    if turn_rad == 0.0 && m1.is_finite() && m1 >= 1.0 {
        return Ok(Turned {
            p2_p1: 1.0,
            t2_t1: 1.0,
            m2: m1,
            beta2: beta1,
        });
    }
    if let Some(small) = SmallTurn::of(m1, beta1, turn_rad, gas) {
        let done = if turn_rad > 0.0 {
            small.shock()
        } else {
            Some(small.expansion())
        };
        if let Some(t) = done {
            return Ok(t);
        }
    }
    exact(m1, turn_rad, gas.gamma)
}

/// `sqrt(M^2 - 1)`, NaN below Mach 1.
pub fn beta_of(mach: f64) -> f64 {
    (mach * mach - 1.0).sqrt()
}

/// The exact solvers: [`oblique_shock::weak`] or [`expand`] with the isentropic ratios.
pub fn exact(m1: f64, turn_rad: f64, gamma: f64) -> ModelResult<Turned> {
    if turn_rad > 0.0 {
        let s = oblique_shock::weak(m1, turn_rad, gamma)?;
        Ok(Turned {
            p2_p1: s.p2_p1,
            t2_t1: s.t2_t1,
            m2: s.m2,
            beta2: beta_of(s.m2),
        })
    } else {
        let m2 = expand(m1, -turn_rad, gamma)?;
        Ok(Turned {
            p2_p1: pressure_ratio_between(m1, m2, gamma),
            t2_t1: temperature_ratio_between(m1, m2, gamma),
            m2,
            beta2: beta_of(m2),
        })
    }
}

/// A turn inside the small-turn domain, with the upstream quantities both forms need.
struct SmallTurn {
    theta: f64,
    /// |theta| M1^4 / beta^3
    eps: f64,
    gas: TurnGas,
    /// M1^2
    u: f64,
    /// sqrt(M1^2 - 1)
    beta: f64,
}

impl SmallTurn {
    /// `None` unless `m1`, `theta`, `gamma` lie in the small-turn domain (NaN is outside);
    /// `beta1 = sqrt(M1^2 - 1)`.
    #[cfg(test)]
    fn new(m1: f64, beta1: f64, theta: f64, gamma: f64) -> Option<SmallTurn> {
        SmallTurn::of(m1, beta1, theta, &TurnGas::new(gamma))
    }

    /// [`SmallTurn::new`] in the gas `gas`.
    #[inline(always)]
    fn of(m1: f64, beta1: f64, theta: f64, gas: &TurnGas) -> Option<SmallTurn> {
        if !(m1 >= SERIES_MIN_MACH && gas.in_band) {
            return None;
        }
        let beta = beta1;
        let u = 1.0 + beta * beta;
        let eps = theta.abs() * u * u / (beta * beta * beta);
        (eps <= SERIES_MAX_EPS).then_some(SmallTurn {
            theta,
            eps,
            gas: *gas,
            u,
            beta,
        })
    }

    /// `X = T0/T = (g+1)/2 + (g-1)/2 beta^2` at `beta`.
    fn x_of(&self, beta: f64) -> f64 {
        self.gas.h0 + self.gas.h1 * beta * beta
    }

    /// Taylor coefficients (in theta) of beta(theta) and p(theta)/p1 along a simple wave, orders
    /// 0..=n-1, by power-series arithmetic on `beta' = -(g + h1 beta^2 + h0 / beta^2)` and
    /// `(ln p)' = g (beta + 1 / beta)`, h0 = (g+1)/2, h1 = (g-1)/2.
    fn simple_wave_series<const N: usize>(beta1: f64, gas: &TurnGas) -> ([f64; N], [f64; N]) {
        let (gamma, h0, h1) = (gas.gamma, gas.h0, gas.h1);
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
            // squares: the symmetric halves of the Cauchy products, doubled, and the middle term
            let (mut b2, mut r2, mut pq) = (0.0, 0.0, 0.0);
            q[k] = gamma * (b[k] + r[k]);
            for i in 0..N {
                if 2 * i < k {
                    b2 += b[i] * b[k - i];
                    r2 += r[i] * r[k - i];
                }
                if i <= k {
                    pq += p[i] * q[k - i];
                }
            }
            (b2, r2) = (2.0 * b2, 2.0 * r2);
            if k % 2 == 0 {
                b2 += b[k / 2] * b[k / 2];
                r2 += r[k / 2] * r[k / 2];
            }
            let constant = if k == 0 { gamma } else { 0.0 };
            let step = 1.0 / (k + 1) as f64;
            b[k + 1] = -(constant + h1 * b2 + h0 * r2) * step;
            p[k + 1] = pq * step;
        }
        (b, p)
    }

    /// The expansion by the series of order [`series_order`] (the error bound of the module
    /// doc).
    fn expansion(&self) -> Turned {
        self.expansion_order(series_order(self.eps))
    }

    /// The expansion by the series of order `order` (2 to [`ORDER`]; higher ones take ORDER).
    fn expansion_order(&self, order: usize) -> Turned {
        match order {
            2 => self.expansion_of::<3>(),
            3 => self.expansion_of::<4>(),
            4 => self.expansion_of::<5>(),
            5 => self.expansion_of::<6>(),
            _ => self.expansion_of::<{ ORDER + 1 }>(),
        }
    }

    /// The expansion by the series with N coefficients (order N - 1).
    fn expansion_of<const N: usize>(&self) -> Turned {
        let (b, p) = Self::simple_wave_series::<N>(self.beta, &self.gas);
        let horner = |c: &[f64]| c.iter().rev().fold(0.0, |acc, &ck| acc * self.theta + ck);
        let beta2 = horner(&b);
        Turned {
            p2_p1: horner(&p),
            t2_t1: self.x_of(self.beta) / self.x_of(beta2),
            m2: (1.0 + beta2 * beta2).sqrt(),
            beta2,
        }
    }

    /// The weak shock from the normal-Mach excess `w`, solved by Newton's method on
    /// `G(w) = tan(theta)` from its third-order series (coefficients from reverting G, NACA 1135
    /// eq. 139). `None` if Newton does not settle (the caller then uses the exact solver).
    fn shock(&self) -> Option<Turned> {
        let gas = &self.gas;
        let (u, b) = (self.u, self.beta);
        let (gp1, b2) = (gas.gp1, b * b);
        let th = self.theta;
        // The series coefficients of NACA 1135 eq. 139 reverted, over powers of 1/beta^2.
        let ib = 1.0 / b;
        let ib2 = ib * ib;
        let w1 = 0.5 * u * gp1 * ib;
        let w2 = 0.125 * u * gp1 * (gp1 + (gas.two_gm1 + gp1 * ib2) * ib2);
        let c = &gas.w3;
        let w3 = u
            * gp1
            * ib
            * (1.0 / 192.0)
            * (c[0] * b2 + c[1] + (c[2] + (c[3] + c[4] * ib2) * ib2) * ib2);
        let mut w = th * (w1 + th * (w2 + th * w3));
        let t = tan_small(th);
        let t2 = t * t;
        let d0 = gp1 * u;
        let mut converged = false;
        for _ in 0..SHOCK_MAX_ITER {
            // F(w) and F'(w) of the cubic (see SHOCK_STEP_TOL)
            let den = d0 - 2.0 * w;
            let (a, c) = (b2 - w, 1.0 + w);
            let f = 4.0 * w * w * a - t2 * c * den * den;
            let df = 4.0 * w * (2.0 * a - w) - t2 * den * (den - 4.0 * c);
            let dw = f / df;
            w -= dw;
            if dw.abs() <= SHOCK_STEP_TOL * w {
                converged = true;
                break;
            }
        }
        if !(converged && w > 0.0) {
            return None;
        }
        // p2/p1 = 1 + 2 g w / (g+1); rho2/rho1 = (g+1)(1 + w) / ((g+1) + (g-1) w) (NACA 1135
        // eqs. 128-130), T2/T1 = den / num their quotient. The divisions by constants of gamma
        // do not wait for w, and X2 takes one division of its own instead of one after T2/T1:
        // a single division lies between w and the next turn's beta.
        let p2_p1 = 1.0 + w * gas.p_per_w;
        let (num, den) = (gp1 * (1.0 + w), p2_p1 * (gp1 + gas.gm1 * w));
        let t2_t1 = den / num;
        // Total temperature is conserved: X2 = X1 T1/T2, M2^2 = 2 (X2 - 1) / (g - 1).
        let x2 = self.x_of(b) * num / den;
        let u2 = (x2 - 1.0) * gas.u_per_x;
        Some(Turned {
            p2_p1,
            t2_t1,
            m2: u2.sqrt(),
            beta2: (u2 - 1.0).sqrt(),
        })
    }
}

#[cfg(test)]
mod tests;
