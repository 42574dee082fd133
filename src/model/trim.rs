//! A damped Newton solver for square nonlinear systems with a finite-difference Jacobian, used to
//! trim the vehicle (angle of attack, elevator, equivalence ratio and static modal deflections for
//! steady level flight). Plain numerics: the vehicle supplies the residual function.
//!
//! With [`NewtonOptions::broyden`] the Jacobian is differenced once and then corrected after each
//! accepted step by Broyden's rank-one update (Dennis and Schnabel, Numerical Methods for
//! Unconstrained Optimization and Nonlinear Equations, 8.1, in the variables divided by their
//! scales), one residual evaluation per step instead of 2n + 1; it is differenced afresh when a
//! step fails to cut the residual by `BROYDEN_MIN_REDUCTION`. A solve can start from the Jacobian
//! a nearby problem's solve ended with ([`solve_from`]): a sequence of slowly changing problems
//! (the trim iterated with the wall's thermal state) then differences only when that Jacobian
//! stops serving.

use crate::model::error::{ModelError, ModelResult};
use nalgebra::{DMatrix, DVector};

/// Solver settings.
#[derive(Debug, Clone, Copy)]
pub struct NewtonOptions {
    /// Converged when the largest scaled residual is below this.
    pub tolerance: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Relative finite-difference perturbation (times the unknown's scale).
    pub fd_step: f64,
    /// Broyden updates of the Jacobian between finite-difference ones (see the module doc).
    pub broyden: bool,
    /// One-sided (forward) differences from the residual already known at `x`: n evaluations
    /// per Jacobian instead of 2n, with a truncation error of order `fd_step` relative instead
    /// of its square, which only slows a Newton iteration by that factor per step.
    pub forward_differences: bool,
}

/// A Broyden step must leave at most this fraction of the residual, else the Jacobian is
/// differenced again: a step that still cuts the residual by a tenth keeps the updated
/// Jacobian, which the next updates go on correcting, as re-differencing costs n evaluations
/// (the vehicle's trims at Mach 6-10, 22-30 km and flight-path angles 0 and 2 deg: 438
/// evaluations in all with 0.9, 494 with 0.5).
const BROYDEN_MIN_REDUCTION: f64 = 0.9;

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            tolerance: 1e-10,
            max_iterations: 60,
            fd_step: 1e-6,
            broyden: false,
            forward_differences: false,
        }
    }
}

/// Result of a converged solve.
#[derive(Debug, Clone)]
pub struct NewtonSolution {
    pub x: Vec<f64>,
    /// Largest scaled residual at `x`.
    pub residual: f64,
    pub iterations: usize,
    /// The Jacobian the solve ended with (differenced and Broyden-updated, in the unknowns' own
    /// units), if it formed one or was given one: the start of a nearby problem's solve.
    pub jacobian: Option<DMatrix<f64>>,
}

fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Solves `f(x) = 0` for square systems from `x0`. `scale[i]` is the typical size of unknown `i`
/// (finite-difference steps and step limits use it). `f` writes already-scaled residuals.
/// A backtracking line search on the residual norm keeps the iteration inside the region where
/// `f` is defined (a step that makes `f` fail is halved).
pub fn solve(
    f: impl FnMut(&[f64], &mut [f64]) -> ModelResult<()>,
    x0: &[f64],
    scale: &[f64],
    opts: &NewtonOptions,
) -> ModelResult<NewtonSolution> {
    solve_from(f, x0, scale, opts, None)
}

/// [`solve`] from the Jacobian `jacobian0` (n x n, e.g. a nearby problem's
/// [`NewtonSolution::jacobian`]) instead of a differenced one, when [`NewtonOptions::broyden`]
/// is on: it is Broyden-updated as a differenced one would be, and differenced afresh when a
/// step it gives fails to cut the residual by `BROYDEN_MIN_REDUCTION`. Ignored otherwise, or
/// when its size is not n x n.
pub fn solve_from(
    mut f: impl FnMut(&[f64], &mut [f64]) -> ModelResult<()>,
    x0: &[f64],
    scale: &[f64],
    opts: &NewtonOptions,
    jacobian0: Option<&DMatrix<f64>>,
) -> ModelResult<NewtonSolution> {
    let n = x0.len();
    let mut x = x0.to_vec();
    let mut r = vec![0.0; n];
    f(&x, &mut r)?;
    let mut rn = norm_inf(&r);
    let given = jacobian0.filter(|j| opts.broyden && j.shape() == (n, n));
    let mut jac = given
        .cloned()
        .unwrap_or_else(|| DMatrix::<f64>::zeros(n, n));
    // Whether `jac` holds a Jacobian, and whether it was differenced at the present `x`.
    let (mut have_jac, mut fresh) = (given.is_some(), false);
    for it in 0..opts.max_iterations {
        if rn < opts.tolerance {
            return Ok(NewtonSolution {
                x,
                residual: rn,
                iterations: it,
                jacobian: have_jac.then_some(jac),
            });
        }
        if !(opts.broyden && have_jac) {
            difference(&mut f, &x, &r, scale, opts, &mut jac)?;
            (have_jac, fresh) = (true, true);
        }
        let rhs = DVector::from_column_slice(&r);
        let Some(dx) = jac.clone().lu().solve(&(-rhs)) else {
            if opts.broyden && !fresh {
                have_jac = false; // an updated Jacobian went singular: difference it
                continue;
            }
            return Err(ModelError::NoConvergence(format!(
                "trim Jacobian is singular at iteration {it}"
            )));
        };
        let mut lambda = 1.0;
        let mut accepted = None;
        for _ in 0..30 {
            let xt: Vec<f64> = x
                .iter()
                .zip(dx.iter())
                .map(|(a, d)| a + lambda * d)
                .collect();
            let mut rt = vec![0.0; n];
            if f(&xt, &mut rt).is_ok() {
                let rtn = norm_inf(&rt);
                if rtn < rn || rtn < opts.tolerance {
                    accepted = Some((xt, rt, rtn));
                    break;
                }
            }
            lambda *= 0.5;
        }
        let Some((xt, rt, rtn)) = accepted else {
            if opts.broyden && !fresh {
                have_jac = false;
                continue;
            }
            return Err(ModelError::NoConvergence(format!(
                "trim line search failed at iteration {it} with residual {rn:.3e}"
            )));
        };
        if opts.broyden {
            if rtn > BROYDEN_MIN_REDUCTION * rn {
                have_jac = false;
            } else {
                broyden_update(&mut jac, &x, &xt, &r, &rt, scale);
            }
            fresh = false;
        }
        x = xt;
        r = rt;
        rn = rtn;
    }
    if rn < opts.tolerance {
        Ok(NewtonSolution {
            x,
            residual: rn,
            iterations: opts.max_iterations,
            jacobian: have_jac.then_some(jac),
        })
    } else {
        Err(ModelError::NoConvergence(format!(
            "trim did not converge in {} iterations (residual {rn:.3e})",
            opts.max_iterations
        )))
    }
}

/// The Jacobian of `f` at `x` (where the residual is `r`) by central or, with
/// [`NewtonOptions::forward_differences`], forward differences into `jac`.
fn difference(
    f: &mut impl FnMut(&[f64], &mut [f64]) -> ModelResult<()>,
    x: &[f64],
    r: &[f64],
    scale: &[f64],
    opts: &NewtonOptions,
    jac: &mut DMatrix<f64>,
) -> ModelResult<()> {
    let n = x.len();
    let mut rp = vec![0.0; n];
    let mut rm = vec![0.0; n];
    let mut xt = x.to_vec();
    for j in 0..n {
        let h = opts.fd_step * scale[j];
        xt[j] = x[j] + h;
        f(&xt, &mut rp)?;
        let width = if opts.forward_differences {
            rm.copy_from_slice(r);
            xt[j] - x[j] // the step as represented
        } else {
            xt[j] = x[j] - h;
            f(&xt, &mut rm)?;
            2.0 * h
        };
        xt[j] = x[j];
        for i in 0..n {
            jac[(i, j)] = (rp[i] - rm[i]) / width;
        }
    }
    Ok(())
}

/// Broyden's rank-one correction of `jac` for the step from `x0` (residual `r0`) to `x1` (`r1`),
/// in the variables divided by `scale`: J += (y - J s) (s / scale^2)^T / |s / scale|^2.
fn broyden_update(
    jac: &mut DMatrix<f64>,
    x0: &[f64],
    x1: &[f64],
    r0: &[f64],
    r1: &[f64],
    scale: &[f64],
) {
    let n = x0.len();
    let s: Vec<f64> = x1.iter().zip(x0).map(|(a, b)| a - b).collect();
    let w: Vec<f64> = s.iter().zip(scale).map(|(si, c)| si / (c * c)).collect();
    let ss: f64 = s.iter().zip(&w).map(|(a, b)| a * b).sum();
    if !(ss > 0.0 && ss.is_finite()) {
        return;
    }
    for i in 0..n {
        let js: f64 = (0..n).map(|j| jac[(i, j)] * s[j]).sum();
        let resid = (r1[i] - r0[i]) - js;
        for j in 0..n {
            jac[(i, j)] += resid * w[j] / ss;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rosenbrock-type system with the known root (1, 1) (analytic).
    #[test]
    fn analytic_newton_finds_known_root() {
        let sol = solve(
            |x, r| {
                r[0] = 10.0 * (x[1] - x[0] * x[0]);
                r[1] = 1.0 - x[0];
                Ok(())
            },
            &[-1.2, 1.0],
            &[1.0, 1.0],
            &NewtonOptions::default(),
        )
        .unwrap();
        assert!((sol.x[0] - 1.0).abs() < 1e-9 && (sol.x[1] - 1.0).abs() < 1e-9);
    }

    /// Broyden's updates reach the same root (analytic: x = 0 solves
    /// exp(x_i) - 1 + 0.1 sum_j x_j = 0) with fewer residual evaluations than Newton's
    /// differenced Jacobians.
    #[test]
    fn analytic_broyden_finds_known_root_with_fewer_evaluations() {
        const ROOT_TOL: f64 = 1e-9;
        let run = |broyden| {
            let mut calls = 0;
            let sol = solve(
                |x, r| {
                    calls += 1;
                    let sum: f64 = x.iter().sum();
                    for (ri, xi) in r.iter_mut().zip(x) {
                        *ri = xi.exp() - 1.0 + 0.1 * sum;
                    }
                    Ok(())
                },
                &[0.5, -0.3, 0.4],
                &[1.0; 3],
                &NewtonOptions {
                    tolerance: 1e-12,
                    broyden,
                    ..NewtonOptions::default()
                },
            )
            .unwrap();
            assert!(sol.x.iter().all(|x| x.abs() < ROOT_TOL), "{:?}", sol.x);
            calls
        };
        let (newton, broyden) = (run(false), run(true));
        assert!(
            broyden < newton,
            "Broyden {broyden} vs Newton {newton} evaluations"
        );
    }

    /// A solve started from the Jacobian of a nearby problem's solve reaches the new root
    /// (analytic: exp(x_i) - 1 + 0.1 sum_j x_j = c is solved by x_i = y for every i, with
    /// exp(y) - 1 + 0.3 y = c) with fewer evaluations than one that differences its own; a
    /// Jacobian of the wrong size is ignored.
    #[test]
    fn analytic_carried_jacobian_solves_a_nearby_problem_with_fewer_evaluations() {
        let opts = NewtonOptions {
            tolerance: 1e-12,
            broyden: true,
            forward_differences: true,
            ..NewtonOptions::default()
        };
        fn system(
            c: f64,
            calls: &mut usize,
        ) -> impl FnMut(&[f64], &mut [f64]) -> ModelResult<()> + '_ {
            move |x, r| {
                *calls += 1;
                let sum: f64 = x.iter().sum();
                for (ri, xi) in r.iter_mut().zip(x) {
                    *ri = xi.exp() - 1.0 + 0.1 * sum - c;
                }
                Ok(())
            }
        }
        let mut calls = 0;
        let first = solve(system(0.0, &mut calls), &[0.5, -0.3, 0.4], &[1.0; 3], &opts).unwrap();
        let jac = first
            .jacobian
            .expect("a Broyden solve ends with a Jacobian");
        // the nearby problem c = 1e-3: by symmetry x_i = y with exp(y) - 1 + 0.3 y = 1e-3
        let (mut own, mut carried, mut wrong) = (0, 0, 0);
        let a = solve(system(1e-3, &mut own), &first.x, &[1.0; 3], &opts).unwrap();
        let b = solve_from(
            system(1e-3, &mut carried),
            &first.x,
            &[1.0; 3],
            &opts,
            Some(&jac),
        )
        .unwrap();
        let small = DMatrix::<f64>::identity(2, 2);
        let c = solve_from(
            system(1e-3, &mut wrong),
            &first.x,
            &[1.0; 3],
            &opts,
            Some(&small),
        )
        .unwrap();
        for s in [&a, &b, &c] {
            let y = s.x[0];
            assert!((y.exp() - 1.0 + 0.3 * y - 1e-3).abs() < 1e-11, "{:?}", s.x);
        }
        assert!(carried < own, "carried {carried} vs own {own} evaluations");
        assert_eq!(wrong, own, "a Jacobian of the wrong size is not used");
    }

    #[test]
    fn analytic_no_root_is_reported() {
        let e = solve(
            |x, r| {
                r[0] = x[0] * x[0] + 1.0;
                Ok(())
            },
            &[0.3],
            &[1.0],
            &NewtonOptions {
                max_iterations: 20,
                ..NewtonOptions::default()
            },
        );
        assert!(matches!(e, Err(ModelError::NoConvergence(_))));
    }
}
