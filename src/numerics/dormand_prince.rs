//! The embedded Dormand-Prince 5(4) pair (Dormand and Prince, J. Comp. Appl. Math. 6, 1980):
//! one trial step with its error estimate, and the step-size controller.

use super::RightHandSide;

/// Work arrays of the embedded Dormand-Prince 5(4) pair, allocated once per state size.
#[derive(Debug, Clone, Default)]
pub struct DpWork {
    k: [Vec<f64>; 7],
    tmp: Vec<f64>,
}

/// Dormand-Prince 5(4) tableau (Dormand and Prince, J. Comp. Appl. Math. 6, 1980; Hairer,
/// Norsett and Wanner, Solving ODEs I, table 5.2): nodes, stage weights, 5th-order weights and
/// the difference of the 5th- and 4th-order weights (the error estimate).
const DP_C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
const DP_E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];

/// One trial step of the Dormand-Prince 5(4) pair: writes the 5th-order solution into `x_new`
/// and returns the error norm max_i |e_i| / (atol + rtol max(|x_i|, |x_new_i|)); a step with a
/// norm <= 1 meets the tolerance.
#[allow(clippy::too_many_arguments)]
pub fn dp45_trial<R: RightHandSide>(
    t: f64,
    h: f64,
    x: &[f64],
    x_new: &mut [f64],
    rtol: f64,
    atol: f64,
    work: &mut DpWork,
    f: &mut R,
) -> Result<f64, R::Error> {
    let n = x.len();
    for k in &mut work.k {
        k.resize(n, 0.0);
    }
    work.tmp.resize(n, 0.0);
    for s in 0..7 {
        let DpWork { k, tmp } = &mut *work;
        for (i, (out, xi)) in tmp.iter_mut().zip(x).enumerate() {
            *out = xi + (0..s).map(|j| h * DP_A[s][j] * k[j][i]).sum::<f64>();
        }
        f.derivative(t + DP_C[s] * h, tmp, &mut k[s])?;
    }
    x_new.copy_from_slice(&work.tmp); // stage 7 is evaluated at the 5th-order solution (FSAL)
    let mut norm: f64 = 0.0;
    for (i, (xi, xn)) in x.iter().zip(x_new.iter()).enumerate() {
        let e: f64 = h * (0..7).map(|s| DP_E[s] * work.k[s][i]).sum::<f64>();
        let scale = atol + rtol * xi.abs().max(xn.abs());
        norm = norm.max(e.abs() / scale);
    }
    Ok(norm)
}

/// Step-size factor after a trial with error norm `err` (order 5 controller, safety 0.9,
/// bounded to [0.2, 5]).
pub fn dp45_factor(err: f64) -> f64 {
    if err == 0.0 {
        5.0
    } else {
        (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::NumericsError;

    /// One DP5 step on dx/dt = -x over h: error against e^-h is O(h^6) (analytic), and the
    /// embedded estimate is of the 4th-order error's size.
    #[test]
    fn analytic_dp45_local_order() {
        let mut w = DpWork::default();
        let step = |h: f64, w: &mut DpWork| {
            let mut xn = vec![0.0];
            let mut f = |_: f64, x: &[f64], dx: &mut [f64]| {
                dx[0] = -x[0];
                Ok::<(), NumericsError>(())
            };
            let est = dp45_trial(0.0, h, &[1.0], &mut xn, 1.0, 0.0, w, &mut f).unwrap();
            ((xn[0] - (-h).exp()).abs(), est)
        };
        let (e1, _) = step(0.2, &mut w);
        let (e2, _) = step(0.1, &mut w);
        let order = (e1 / e2).log2();
        assert!((order - 6.0).abs() < 0.3, "local order {order}");
        let (_, est) = step(0.1, &mut w);
        assert!(est > 0.0 && est < 1e-6);
    }
}
