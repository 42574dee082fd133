//! Unit tests of the turning of a supersonic stream: the series and the exact solutions
//! against each other over the band of gammas and Mach numbers.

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

/// The constants of the error bound bound what they claim to over the domain: the
/// (N+1)-th coefficients of p/p1 and of beta against f^(N+1) for each order N, and the
/// growth rates of f and of beta along a simple wave against f.
#[test]
fn analytic_series_constants_bound_the_coefficients() {
    for &g in &GAMMAS {
        for m in machs(3000) {
            let b = (m * m - 1.0_f64).sqrt();
            let (bs, ps) = SmallTurn::simple_wave_series::<{ ORDER + 2 }>(b, &TurnGas::new(g));
            let f = f_of(b);
            for n in 2..=ORDER {
                let fn1 = f.powi(n as i32 + 1);
                assert!(ps[n + 1].abs() <= SERIES_C[n] * fn1, "g {g} M {m} N {n}");
                assert!(
                    bs[n + 1].abs() <= SERIES_C[n] * b * fn1,
                    "g {g} M {m} N {n}"
                );
            }
            // beta' and d ln f / d beta = (beta^2 - 3) / (beta (1 + beta^2))
            let db = bs[1];
            let dlnf = (b * b - 3.0) / (b * (1.0 + b * b));
            assert!((dlnf * db).abs() <= KAPPA_F * f, "g {g} M {m}");
            assert!((db / b).abs() <= KAPPA_BETA * f, "g {g} M {m}");
        }
    }
    // The bound meets its promise at each order's threshold, and the orders rise with eps.
    assert!(series_error_bound(SERIES_MAX_EPS, SERIES_GAMMA.1, ORDER) <= SERIES_TOL);
    let mut last = (1, 0.0);
    for &(n, largest) in &SERIES_ORDER_EPS {
        assert!(
            series_error_bound(largest, SERIES_GAMMA.1, n) <= SERIES_TOL,
            "N {n}"
        );
        assert!(n > last.0 && largest > last.1 && largest < SERIES_MAX_EPS);
        assert_eq!(
            (series_order(largest), series_order(largest * 1.001)),
            (n, n + 1)
        );
        last = (n, largest);
    }
}

/// The series' first coefficients are the classical second-order (Busemann) theory:
/// p/p1 = 1 + g M^2/beta theta + g M^2 ((g+1) M^4 - 4 beta^2) / (4 beta^4) theta^2.
#[test]
fn analytic_series_starts_as_busemann() {
    let (g, m) = (1.4, 8.0_f64);
    let (u, b) = (m * m, (m * m - 1.0_f64).sqrt());
    let (_, p) = SmallTurn::simple_wave_series::<3>(b, &TurnGas::new(g));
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
            let thresholds = SERIES_ORDER_EPS.iter().map(|&(_, largest)| largest);
            let beyond = [1e-6, 1e-3, 0.01, SERIES_MAX_EPS, 0.1, 0.2, 0.5];
            for eps in thresholds.chain(beyond) {
                let (theta, turn) = expansion_turn(m, eps, g);
                let s = turn.expansion();
                let e = exact(m, theta, g).unwrap();
                let bound = series_error_bound(eps, g, series_order(eps)) + exact_rounding(g);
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

/// The expansion at Mach `m` whose small-turn parameter is `eps` (its turn, negative, and
/// the small turn), bypassing the domain check of `SmallTurn::new`.
fn expansion_turn(m: f64, eps: f64, gamma: f64) -> (f64, SmallTurn) {
    let beta = (m * m - 1.0_f64).sqrt();
    let theta = -eps / f_of(beta);
    let turn = SmallTurn {
        theta,
        eps,
        gas: TurnGas::new(gamma),
        u: m * m,
        beta,
    };
    (theta, turn)
}

/// The small-turn domain lies inside the range of the tan series (its largest turn is at
/// M = 3), where the series equals `tan` to rounding (2 ulps).
#[test]
fn analytic_tan_series_covers_the_domain() {
    let b3 = (SERIES_MIN_MACH * SERIES_MIN_MACH - 1.0_f64).sqrt();
    let largest = SERIES_MAX_EPS / f_of(b3);
    assert!(largest <= SMALL_TURN_MAX_RAD && largest > 0.999 * SMALL_TURN_MAX_RAD);
    assert!(SmallTurn::new(
        SERIES_MIN_MACH,
        beta_of(SERIES_MIN_MACH),
        1.001 * largest,
        1.4
    )
    .is_none());
    for m in machs(500).filter(|&m| m >= SERIES_MIN_MACH) {
        let b = (m * m - 1.0_f64).sqrt();
        assert!(SERIES_MAX_EPS / f_of(b) <= SMALL_TURN_MAX_RAD, "M {m}");
    }
    for i in 0..=10_000 {
        let th = SMALL_TURN_MAX_RAD * (i as f64 / 10_000.0).powi(3);
        let (a, e) = (tan_small(th), th.tan());
        assert!((a - e).abs() <= 2.0 * f64::EPSILON * e, "{th}: {a} {e}");
        assert_eq!(tan_small(-th), -a);
    }
}

/// Each lower order against the exact solution at and beyond its threshold (up to 100
/// times, where its errors are far above rounding and so test its constant).
#[test]
fn analytic_lower_orders_within_bound() {
    for &g in &GAMMAS {
        for m in machs(100).filter(|&m| (SERIES_MIN_MACH..=50.0).contains(&m)) {
            for &(n, largest) in &SERIES_ORDER_EPS {
                for eps in [largest, 10.0 * largest, 100.0 * largest] {
                    let (theta, turn) = expansion_turn(m, eps, g);
                    let s = turn.expansion_order(n);
                    let e = exact(m, theta, g).unwrap();
                    let bound = series_error_bound(eps, g, n) + exact_rounding(g);
                    let dp = (s.p2_p1 / e.p2_p1 - 1.0).abs();
                    assert!(
                        dp <= bound,
                        "g {g} M {m} N {n} eps {eps}: {dp:e} > {bound:e}"
                    );
                }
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
                let s = SmallTurn::new(m, beta_of(m), theta, g)
                    .unwrap()
                    .shock()
                    .unwrap();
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

/// `beta2` is `sqrt(M2^2 - 1)` of the turned stream to rounding, for small and large turns
/// both ways (analytic: the definition), so a march may carry it instead of taking the
/// root of M2 again.
#[test]
fn analytic_beta2_is_that_of_m2() {
    // a few ulps: beta2 and m2 come from the same u2 or beta2 by one root or square each
    const ROUND_OFF: f64 = 8.0 * f64::EPSILON;
    for m in [3.0, 4.5, 8.0, 15.0] {
        for d in [-0.3, -0.05, -3e-3, -1e-5, 1e-5, 3e-3, 0.05, 0.2] {
            let t = turn(m, d, 1.4).unwrap();
            let want = beta_of(t.m2);
            assert!((t.beta2 / want - 1.0).abs() < ROUND_OFF, "M {m} turn {d}");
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
