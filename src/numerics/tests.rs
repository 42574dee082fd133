//! The integrators on problems with known solutions: a stiff damped oscillator (linear, exact
//! through its matrix exponential) and the logistic equation (nonlinear, closed form), each
//! method's order of convergence by step halving.

use super::dormand_prince::{dp45_trial, DpWork};
use super::runge_kutta::RungeKutta;
use super::stepping::{self, Ladder, OdeState, Work};
use super::NumericsError;

/// Undamped frequency (rad/s) and damping ratio of the oscillator: omega h = 2.5 at h = 0.05 s,
/// where classical RK4 (stable to |h lambda| = 2.8 on the imaginary axis) barely holds.
const OMEGA: f64 = 50.0;
const ZETA: f64 = 0.05;

/// x'' + 2 zeta omega x' + omega^2 x = 0 as a first-order system.
fn oscillator(_: f64, x: &[f64], dx: &mut [f64]) -> Result<(), NumericsError> {
    dx[0] = x[1];
    dx[1] = -OMEGA * OMEGA * x[0] - 2.0 * ZETA * OMEGA * x[1];
    Ok(())
}

/// The oscillator's exact solution from x(0) = 1, x'(0) = 0 (underdamped: e^(-zeta omega t)
/// (cos(wd t) + zeta omega / wd sin(wd t)), wd = omega sqrt(1 - zeta^2)).
fn oscillator_exact(t: f64) -> [f64; 2] {
    let wd = OMEGA * (1.0 - ZETA * ZETA).sqrt();
    let s = ZETA * OMEGA;
    let e = (-s * t).exp();
    let (sn, cs) = (wd * t).sin_cos();
    [e * (cs + s / wd * sn), -e * (OMEGA * OMEGA / wd) * sn]
}

/// y' = y (1 - y), with y(t) = 1 / (1 + (1/y0 - 1) e^-t).
fn logistic(_: f64, x: &[f64], dx: &mut [f64]) -> Result<(), NumericsError> {
    dx[0] = x[0] * (1.0 - x[0]);
    Ok(())
}

const Y0: f64 = 0.1;
const T_END: f64 = 2.0;

fn logistic_exact(t: f64) -> f64 {
    1.0 / (1.0 + (1.0 / Y0 - 1.0) * (-t).exp())
}

fn start(x: &[f64]) -> OdeState {
    OdeState {
        x: x.to_vec(),
        ..OdeState::default()
    }
}

/// The observed order from the errors at n and 2n steps.
fn order(coarse: f64, fine: f64) -> f64 {
    (coarse / fine).log2()
}

/// Exponential steps are exact for a linear system, at any step (module doc of
/// [`super::exponential`]): the fixed and the error-controlled steps match the matrix
/// exponential's solution at omega h = 2.5 after 40 steps to 1e-8 of the initial amplitude.
/// What is left is L's round-off: the forward-difference Jacobian of a linear f is exact but
/// for eps |f| / delta, about 1e-7 of L here, a remainder N the Adams part integrates.
#[test]
fn analytic_exponential_steps_are_exact_for_a_linear_system() {
    let (h, t_end) = (0.05, 2.0);
    let want = oscillator_exact(t_end);
    for adaptive in [false, true] {
        let mut s = start(&[1.0, 0.0]);
        let mut work = Work::default();
        work.error_scales = vec![1.0, OMEGA];
        let r = if adaptive {
            let ladder = Ladder::new(h, 4.0 * h);
            stepping::adaptive_exponential_steps(
                1e-6,
                ladder,
                t_end,
                &mut s,
                None,
                &mut work,
                &mut oscillator,
            )
        } else {
            stepping::exponential_steps(h, t_end, &mut s, None, &mut work, &mut oscillator)
        };
        r.expect("steps");
        assert_eq!(s.t_s, t_end);
        assert!(
            (s.x[0] - want[0]).abs() < 1e-8,
            "{adaptive}: {} against {}",
            s.x[0],
            want[0]
        );
        assert!(
            (s.x[1] - want[1]).abs() < 1e-8 * OMEGA,
            "{adaptive}: {} against {}",
            s.x[1],
            want[1]
        );
    }
}

/// Classical RK4 at the same steps has an error of the solution's own size on that
/// oscillator (h lambda = -0.125 +- 2.50i, near the edge of its stability region, 2.83 on the
/// imaginary axis): its amplification |R(h lambda)| = 0.26 per step against the exact
/// e^(-zeta omega h) = 0.88 damps the oscillation out; the error exceeds half the exact
/// amplitude e^(-zeta omega t). What the exponential steps avoid.
#[test]
fn analytic_runge_kutta_is_inaccurate_on_the_stiff_oscillator() {
    let (h, t_end) = (0.05, 2.0);
    let mut s = start(&[1.0, 0.0]);
    let mut work = Work::default();
    stepping::runge_kutta_steps(
        RungeKutta::Classical4,
        h,
        t_end,
        &mut s,
        None,
        &mut work,
        &mut oscillator,
    )
    .expect("steps");
    let want = oscillator_exact(t_end);
    let amplitude = (-ZETA * OMEGA * t_end).exp();
    assert!(
        (s.x[0] - want[0]).abs() > 0.5 * amplitude,
        "{} against {}",
        s.x[0],
        want[0]
    );
}

/// Global order by step halving on the logistic equation over 2 s (closed-form solution):
/// midpoint 2, RK4 4, fixed exponential Adams 3 (ETD3 after one ETD2RK start, whose local
/// error O(h^3) keeps the global order 3), each within 0.25.
#[test]
fn analytic_orders_of_convergence_on_the_logistic_equation() {
    let want = logistic_exact(T_END);
    type Run =
        fn(f64, &mut OdeState, &mut Work) -> Result<(), stepping::StepFailure<NumericsError>>;
    let runs: [(&str, Run, f64); 3] = [
        (
            "midpoint",
            |h, s, w| {
                stepping::runge_kutta_steps(
                    RungeKutta::Midpoint,
                    h,
                    T_END,
                    s,
                    None,
                    w,
                    &mut logistic,
                )
            },
            2.0,
        ),
        (
            "rk4",
            |h, s, w| {
                stepping::runge_kutta_steps(
                    RungeKutta::Classical4,
                    h,
                    T_END,
                    s,
                    None,
                    w,
                    &mut logistic,
                )
            },
            4.0,
        ),
        (
            "etd",
            |h, s, w| stepping::exponential_steps(h, T_END, s, None, w, &mut logistic),
            3.0,
        ),
    ];
    for (name, run, p) in runs {
        let error = |n: usize| {
            let mut s = start(&[Y0]);
            run(T_END / n as f64, &mut s, &mut Work::default()).expect("steps");
            (s.x[0] - want).abs()
        };
        let got = order(error(20), error(40));
        assert!(
            (got - p).abs() < 0.25,
            "{name}: observed order {got}, expected {p}"
        );
    }
}

/// Dormand-Prince 5(4) at fixed steps is of global order 5 on the logistic equation (within
/// 0.3), and the error-controlled steps meet their tolerance: the global error at tolerance
/// 1e-6 and 1e-9 below 10 tolerances, and smaller at the smaller one.
#[test]
fn analytic_dormand_prince_order_and_tolerance() {
    let want = logistic_exact(T_END);
    let fixed = |n: usize| {
        let h = T_END / n as f64;
        let (mut x, mut next, mut w) = (vec![Y0], vec![0.0], DpWork::default());
        for i in 0..n {
            dp45_trial(
                i as f64 * h,
                h,
                &x,
                &mut next,
                1.0,
                1.0,
                &mut w,
                &mut logistic,
            )
            .expect("trial");
            x.copy_from_slice(&next);
        }
        (x[0] - want).abs()
    };
    let got = order(fixed(10), fixed(20));
    assert!((got - 5.0).abs() < 0.3, "observed order {got}");
    let controlled = |tol: f64| {
        let mut s = start(&[Y0]);
        s.adaptive_h_s = 0.1;
        stepping::dormand_prince_steps(
            tol,
            0.5,
            T_END,
            &mut s,
            &mut Work::default(),
            &mut logistic,
        )
        .expect("steps");
        assert_eq!(s.t_s, T_END);
        (s.x[0] - want).abs()
    };
    let (e6, e9) = (controlled(1e-6), controlled(1e-9));
    assert!(e6 < 1e-5 && e9 < 1e-8 && e9 < e6, "errors {e6:e}, {e9:e}");
}

/// A state that becomes non-finite ends the step with the integrator's own error, the state
/// at the last good sub-step: y' = y^2 from y(0) = 1 blows up at t = 1.
#[test]
fn analytic_blow_up_is_reported_at_the_last_good_step() {
    let mut blow_up = |_: f64, x: &[f64], dx: &mut [f64]| {
        dx[0] = x[0] * x[0] * x[0].abs().powi(300);
        Ok::<(), NumericsError>(())
    };
    let mut s = start(&[2.0]);
    let e = stepping::runge_kutta_steps(
        RungeKutta::Classical4,
        0.1,
        1.0,
        &mut s,
        None,
        &mut Work::default(),
        &mut blow_up,
    )
    .expect_err("overflows");
    assert_eq!(e.error, NumericsError::NonFinite { entry: 0 });
    assert_eq!(s.t_s, e.t_last_good_s);
    assert!(s.x[0].is_finite());
}
