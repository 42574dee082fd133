//! The exponential steps on scalar problems with known solutions.

use super::*;
use crate::numerics::NumericsError;

/// A test problem of three states, x = (1, 0, y) with f = (0, 0, lambda y + g(t)): the
/// first two are constant (the airspeed entry does not move, so L is never refreshed), and
/// N = f - L x = g(t) for L = diag(0, 0, lambda). The history holds the exact solution `y`
/// at the times `ts` (newest first); returns the state, with x and f at `ts[0]`.
fn history_of(
    lambda: f64,
    y: impl Fn(f64) -> f64,
    g: impl Fn(f64) -> f64,
    ts: &[f64],
) -> (EtdState, Vec<f64>, Vec<f64>) {
    let point = |t: f64| (vec![1.0, 0.0, y(t)], vec![0.0, 0.0, lambda * y(t) + g(t)]);
    let mut st = EtdState {
        l: vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, lambda],
        x_ref: vec![1.0, 0.0, 0.0],
        ..Default::default()
    };
    for k in (1..ts.len()).rev() {
        let (x, f) = point(ts[k]);
        st.push_history(&x, &f, ts[k - 1] - ts[k]);
    }
    let (x, f) = point(ts[0]);
    (st, x, f)
}

/// One step of length `h` from the end of the history: the new y.
fn step_y(st: &mut EtdState, x: &[f64], f: &[f64], h: f64) -> f64 {
    let mut cache = PhiCache::default();
    let mut out = vec![0.0; 3];
    let mut no_eval = |_: f64, _: &[f64], _: &mut [f64]| -> Result<(), NumericsError> {
        panic!("a step with history evaluates nothing")
    };
    step(
        st,
        &mut cache,
        Spacing::Any,
        0.0,
        h,
        x,
        f,
        &mut out,
        &mut no_eval,
    )
    .expect("step");
    out[2]
}

/// The phi cache follows L by its tag: a state whose L was overwritten through `l_mut`
/// (as a restore does) steps with its own L even with a cache that holds another L for the
/// same step, to the bit of a step with a fresh cache; the tag does not enter equality.
#[test]
fn analytic_phi_cache_follows_an_overwritten_l() {
    let (y, g) = (|t: f64| 0.3 + 0.1 * t, |_: f64| 0.1);
    let ts = [0.5, 0.49, 0.48];
    let (mut a, x, f) = history_of(-0.7, y, g, &ts);
    let l = a.l().to_vec();
    *a.l_mut() = l; // a tag of its own, shared by the clone until it changes L
    let mut b = a.clone();
    assert_eq!(a, b);
    b.l_mut()[8] = -200.0;
    let mut out = vec![0.0; 3];
    let mut no_eval = |_: f64, _: &[f64], _: &mut [f64]| -> Result<(), NumericsError> {
        panic!("a step with history evaluates nothing")
    };
    let mut stepped = |st: &EtdState, cache: &mut PhiCache| {
        let mut st = st.clone();
        step(
            &mut st,
            cache,
            Spacing::Any,
            0.0,
            0.01,
            &x,
            &f,
            &mut out,
            &mut no_eval,
        )
        .expect("step");
        out[2]
    };
    let mut shared = PhiCache::default();
    let from_a = stepped(&a, &mut shared);
    let from_b = stepped(&b, &mut shared);
    let fresh_b = stepped(&b, &mut PhiCache::default());
    assert_eq!(from_b.to_bits(), fresh_b.to_bits());
    assert_ne!(from_a.to_bits(), from_b.to_bits());
    assert_eq!(stepped(&a, &mut shared).to_bits(), from_a.to_bits());
}

/// The unequally spaced Adams polynomial is exact for a quadratic N, stiff or not: with
/// g = q0 + q1 t + q2 t^2 the exact y is the polynomial particular solution, and one step
/// after spacings of 0.02, 0.01, 0.04 s (a level up, a level down) matches it to round-off
/// (relative 1e-12), and the error estimate (the third divided difference) is round-off.
#[test]
fn analytic_unequal_spacing_is_exact_for_quadratic_n() {
    let (q0, q1, q2) = (0.3, -1.2, 2.5);
    for lambda in [-0.7, -200.0] {
        let p2 = -q2 / lambda;
        let p1 = (2.0 * p2 - q1) / lambda;
        let p0 = (p1 - q0) / lambda;
        let y = |t: f64| p0 + p1 * t + p2 * t * t;
        let g = |t: f64| q0 + q1 * t + q2 * t * t;
        let ts = [0.5, 0.48, 0.47, 0.43];
        for h in [0.01, 0.02, 0.04] {
            let (mut st, x, f) = history_of(lambda, y, g, &ts);
            let e = st.error_estimate(&x, &f, &[0.0, 0.0, 1.0], &mut PhiCache::default());
            let e = e.expect("three previous points").at(h);
            let got = step_y(&mut st, &x, &f, h);
            let want = y(ts[0] + h);
            assert!(
                ((got - want) / want).abs() < 1e-12,
                "lambda {lambda}, h {h}: {got} against {want}"
            );
            assert!(e < 1e-9 * want.abs(), "estimate {e:e}");
        }
    }
}

/// The error estimate tracks the true local error of a step: g = sin(omega t), y the exact
/// periodic solution, history at equal spacings and after a level change (spacings h/2)
/// and a level drop (spacings 2h); the estimate (the next Adams term) matches the error of
/// the step from the exact history to within 25 % for omega h <= 0.1 (the neglected terms
/// are of relative order omega h and lambda h), and both grow as h^4 (a factor 16 per
/// level, within 20 %).
#[test]
fn analytic_error_estimate_tracks_the_local_error() {
    let (lambda, omega) = (-0.5f64, 2.0f64);
    let d = lambda * lambda + omega * omega;
    let y = |t: f64| (-lambda * (omega * t).sin() - omega * (omega * t).cos()) / d;
    let g = |t: f64| (omega * t).sin();
    let t0 = 1.3;
    let mut last: Option<(f64, f64)> = None;
    for h in [0.0125, 0.025, 0.05] {
        for spacing in [1.0, 0.5, 2.0] {
            let hp = spacing * h;
            let ts = [t0, t0 - hp, t0 - 2.0 * hp, t0 - 3.0 * hp];
            let (mut st, x, f) = history_of(lambda, y, g, &ts);
            let e = st.error_estimate(&x, &f, &[0.0, 0.0, 1.0], &mut PhiCache::default());
            let e = e.expect("three previous points").at(h);
            let err = (step_y(&mut st, &x, &f, h) - y(t0 + h)).abs();
            assert!(
                (e / err - 1.0).abs() < 0.25,
                "h {h}, spacing {hp}: estimate {e:e}, error {err:e}"
            );
            if spacing == 1.0 {
                if let Some((e0, err0)) = last {
                    for r in [e / e0, err / err0] {
                        assert!((r / 16.0 - 1.0).abs() < 0.2, "growth {r} per level");
                    }
                }
                last = Some((e, err));
            }
        }
    }
}

/// A re-solution always ends the history; it marks L stale only once a frequency has moved
/// by more than REFRESH_OMEGA_REL from the ones L was last refreshed for (also for a
/// changed count or a NaN), and then takes the new frequencies as the reference.
#[test]
fn analytic_mode_resolution_refreshes_l_past_the_threshold() {
    let mut st = EtdState {
        omega_ref: vec![18.0, 46.0, 91.0],
        x_prev: vec![1.0],
        f_prev: vec![1.0],
        ..Default::default()
    };
    let small = [18.0 * (1.0 + 0.5 * REFRESH_OMEGA_REL), 46.0, 91.0];
    st.modes_resolved(&small);
    assert!(!st.stale && !st.has_history());
    assert_eq!(st.omega_ref, [18.0, 46.0, 91.0]);
    let large = [18.0, 46.0, 91.0 * (1.0 - 1.5 * REFRESH_OMEGA_REL)];
    st.modes_resolved(&large);
    assert!(st.stale);
    assert_eq!(st.omega_ref, large);
    for moved in [vec![18.0, 46.0], vec![f64::NAN, 46.0, 91.0]] {
        let mut st = EtdState {
            omega_ref: vec![18.0, 46.0, 91.0],
            ..Default::default()
        };
        st.modes_resolved(&moved);
        assert!(st.stale);
    }
}
