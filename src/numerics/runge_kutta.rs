//! The classical explicit Runge-Kutta methods at fixed steps (Hairer, Norsett and Wanner,
//! Solving ODEs I, sec. II.1): the explicit midpoint rule (order 2) and the classical
//! fourth-order method.

use super::RightHandSide;

/// Fixed-step explicit Runge-Kutta methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RungeKutta {
    /// Explicit midpoint rule, order 2.
    Midpoint,
    /// Classical fourth-order method.
    Classical4,
}

impl RungeKutta {
    /// The method of the given order (2 or 4).
    pub fn of_order(order: i32) -> Option<RungeKutta> {
        match order {
            2 => Some(RungeKutta::Midpoint),
            4 => Some(RungeKutta::Classical4),
            _ => None,
        }
    }
}

/// Work arrays of the Runge-Kutta steps, allocated once per state size.
#[derive(Debug, Clone, Default)]
pub struct RkWork {
    k: [Vec<f64>; 4],
    tmp: Vec<f64>,
}

impl RkWork {
    fn ensure(&mut self, n: usize) {
        for k in &mut self.k {
            k.resize(n, 0.0);
        }
        self.tmp.resize(n, 0.0);
    }
}

/// Advances `x` by one step `h` of the method. `first`, when
/// given, is dx/dt at (t, x) already computed by the caller (it saves the first evaluation).
pub fn rk_step<R: RightHandSide>(
    method: RungeKutta,
    t: f64,
    h: f64,
    x: &mut [f64],
    work: &mut RkWork,
    first: Option<&[f64]>,
    f: &mut R,
) -> Result<(), R::Error> {
    let n = x.len();
    work.ensure(n);
    let RkWork { k, tmp } = work;
    match method {
        RungeKutta::Midpoint => {
            first_stage(first, t, x, &mut k[0], f)?;
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k[0][i];
            }
            f.derivative(t + 0.5 * h, tmp, &mut k[1])?;
            for i in 0..n {
                x[i] += h * k[1][i];
            }
        }
        RungeKutta::Classical4 => {
            let [k1, k2, k3, k4] = k;
            first_stage(first, t, x, k1, f)?;
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k1[i];
            }
            f.derivative(t + 0.5 * h, tmp, k2)?;
            for i in 0..n {
                tmp[i] = x[i] + 0.5 * h * k2[i];
            }
            f.derivative(t + 0.5 * h, tmp, k3)?;
            for i in 0..n {
                tmp[i] = x[i] + h * k3[i];
            }
            f.derivative(t + h, tmp, k4)?;
            for i in 0..n {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
    }
    Ok(())
}

/// The first stage dx/dt at (t, x): the caller's value when it gave one, else evaluated.
fn first_stage<R: RightHandSide>(
    first: Option<&[f64]>,
    t: f64,
    x: &[f64],
    out: &mut [f64],
    f: &mut R,
) -> Result<(), R::Error> {
    match first {
        Some(d) if d.len() == out.len() => {
            out.copy_from_slice(d);
            Ok(())
        }
        _ => f.derivative(t, x, out),
    }
}

/// Splits the interval of length `h` into the fewest equal sub-steps no longer than `h_max`.
pub fn substeps(h: f64, h_max: f64) -> usize {
    ((h / h_max) * (1.0 - 1e-12)).ceil().max(1.0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::NumericsError;

    /// Step halving on dx/dt = -x: global error ratio 2^p for order p (analytic solution e^-t).
    #[test]
    fn analytic_integrator_order_by_step_halving() {
        let run = |m: RungeKutta, n: usize| {
            let mut x = vec![1.0];
            let mut w = RkWork::default();
            let h = 1.0 / n as f64;
            let mut f = |_: f64, x: &[f64], dx: &mut [f64]| {
                dx[0] = -x[0];
                Ok::<(), NumericsError>(())
            };
            for i in 0..n {
                rk_step(m, i as f64 * h, h, &mut x, &mut w, None, &mut f).unwrap();
            }
            (x[0] - (-1.0f64).exp()).abs()
        };
        for (m, p) in [(RungeKutta::Midpoint, 2.0), (RungeKutta::Classical4, 4.0)] {
            let ratio = run(m, 20) / run(m, 40);
            let order = ratio.log2();
            assert!((order - p).abs() < 0.1, "{m:?}: observed order {order}");
        }
    }

    /// The fewest equal sub-steps no longer than h_max: 0.01 / 0.005 is 2, one part in 1e10
    /// more is 3, a shorter interval is 1 (counted by hand).
    #[test]
    fn analytic_substeps_land_on_the_interval() {
        assert_eq!(substeps(0.01, 0.005), 2);
        assert_eq!(substeps(0.010000000001, 0.005), 3);
        assert_eq!(substeps(0.001, 0.005), 1);
        assert_eq!(substeps(1.0, 0.005), 200);
    }
}
