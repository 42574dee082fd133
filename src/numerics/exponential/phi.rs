//! The matrix functions of exponential integrators, phi_0(A) = e^A and
//! phi_k(A) = sum_j A^j / (j + k)!, for k = 1..3, by scaling and modified squaring (Skaflestad
//! and Wright, Appl. Numer. Math. 59, 2009): a Taylor polynomial at A / 2^s, where the norm is
//! at most 1, evaluated by the Paterson-Stockmeyer scheme (SIAM J. Comput. 2, 1973: six matrix
//! products for degree 15 instead of Horner's 15), then s doublings
//!
//! `phi_k(2X) = 2^-k [e^X phi_k(X) + sum_{j=1..k} phi_j(X) / (k - j)!]`.
//!
//! Everything is n x n: four matrix products per doubling, against the exponential of a
//! 4n x 4n block matrix (Higham, Functions of Matrices, 2008, sec. 10.7.4) that costs about 60
//! times more at n = 15.
//!
//! A is balanced first (Parlett and Reinsch, Numer. Math. 13, 1969): B = D^-1 A D with D
//! diagonal in powers of 2, so B is exact and phi_k(A) = D phi_k(B) D^-1 is exact too. The
//! vehicle's Jacobian mixes units (a modal block [[0, 1], [-omega^2, -2 zeta omega]] has
//! 1-norm about omega^2, its balanced form about omega): at a 0.01 s step this takes the
//! 1-norm of hL from 85 (7 doublings) to 1.3 (1 doubling); fewer doublings also carry less
//! round-off.

/// Largest 1-norm of the scaled matrix.
const SCALED_NORM: f64 = 1.0;
/// Degree m of the Taylor polynomial of phi_3 at the scaled matrix X (||X||_1 = theta <= 1).
/// The neglected tail sum_{j>m} X^j / (j + 3)! has norm at most
/// theta^(m+1) / (m + 4)! / (1 - theta / (m + 5)) = 8.6e-18 for m = 15, while
/// ||phi_3(X)|| >= 1/6 - sum_{j>=1} theta^j / (j + 3)! = 1/6 - (e - 8/3) = 0.115: relative
/// 7.5e-17, below the unit round-off 1.1e-16 (m = 14 would leave 1.4e-15). phi_2, phi_1 and
/// e^X follow by `phi_(k-1) = I / (k-1)! + X phi_k`, which multiplies the tail by X (norm <= 1)
/// while the function's norm grows (||phi_2|| >= 1/2 - (e - 5/2) = 0.28).
const TAYLOR_DEGREE: usize = 15;
/// The Paterson-Stockmeyer block: X^2..X^4 are formed (3 products), the polynomial is a
/// polynomial in X^4 with matrix coefficients of degree 3 (linear combinations of I, X, X^2,
/// X^3), evaluated by Horner in X^4 (TAYLOR_DEGREE / 4 = 3 products).
const PS_BLOCK: usize = 4;
/// Sweeps of the balancing before it stops (it converges in a few; this bounds the work).
const BALANCE_SWEEPS: usize = 20;

/// The results and scratch of [`phi_functions_into`]: n x n matrices, row-major. Kept between
/// calls so that a refresh inside a step allocates nothing once the buffers have grown.
#[derive(Debug, Clone, Default)]
pub struct PhiWork {
    /// e^A.
    pub e: Vec<f64>,
    pub p1: Vec<f64>,
    pub p2: Vec<f64>,
    pub p3: Vec<f64>,
    x: Vec<f64>,
    t: Vec<f64>,
    u: Vec<f64>,
    /// X^2 .. X^PS_BLOCK, one after the other.
    pow: Vec<f64>,
    /// The diagonal of the balancing D.
    d: Vec<f64>,
    /// The doublings of the last computation (s).
    pub doublings: u32,
}

/// `out = a b` (n x n, row-major), row i of `out` as the sum of the rows of `b` weighted by
/// row i of `a` (contiguous rows: the inner loop vectorizes; each entry is summed over k in
/// order, as the dot product of row and column would be).
fn mul(a: &[f64], b: &[f64], n: usize, out: &mut [f64]) {
    for (row_out, row_a) in out.chunks_exact_mut(n).zip(a.chunks_exact(n)) {
        row_out.fill(0.0);
        for (&aik, row_b) in row_a.iter().zip(b.chunks_exact(n)) {
            for (o, &bkj) in row_out.iter_mut().zip(row_b) {
                *o += aik * bkj;
            }
        }
    }
}

/// Balances `m` in place (n x n, row-major): m <- D^-1 m D with D = diag(`d`) in powers of 2,
/// chosen so that each row and column (off the diagonal) have about the same 1-norm (the
/// radix-2 iteration of Parlett and Reinsch, as in EISPACK's balanc, without permutations).
fn balance(m: &mut [f64], n: usize, d: &mut [f64]) {
    d.fill(1.0);
    for _ in 0..BALANCE_SWEEPS {
        let mut changed = false;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in (0..n).filter(|&j| j != i) {
                c += m[j * n + i].abs();
                r += m[i * n + j].abs();
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let total = c + r;
            let mut f = 1.0;
            while c < r / 2.0 {
                f *= 2.0;
                c *= 4.0;
            }
            while c >= r * 2.0 {
                f /= 2.0;
                c /= 4.0;
            }
            if (c + r) / f < 0.95 * total {
                changed = true;
                d[i] *= f;
                for j in 0..n {
                    m[i * n + j] /= f;
                    m[j * n + i] *= f;
                }
            }
        }
        if !changed {
            break;
        }
    }
}

/// `out (+)= B_i = sum_t c_(i P + t) X^t`, t = 0..PS_BLOCK-1 (X^0 = I, X^1 = `x`, the higher
/// powers in `pow`), c_j = 1 / (j + 3)! up to TAYLOR_DEGREE and 0 above; `fresh` overwrites.
fn add_block(out: &mut [f64], i: usize, x: &[f64], pow: &[f64], n: usize, fresh: bool) {
    let inv_fact = |k: usize| 1.0 / (1..=k).map(|v| v as f64).product::<f64>();
    let nn = n * n;
    if fresh {
        out.fill(0.0);
    }
    for t in 0..PS_BLOCK {
        let j = i * PS_BLOCK + t;
        if j > TAYLOR_DEGREE {
            break;
        }
        let c = inv_fact(j + 3);
        match t {
            0 => add_identity(out, n, c),
            1 => out.iter_mut().zip(x).for_each(|(o, v)| *o += c * v),
            _ => {
                let p = &pow[(t - 2) * nn..(t - 1) * nn];
                out.iter_mut().zip(p).for_each(|(o, v)| *o += c * v);
            }
        }
    }
}

/// `m += c I`.
fn add_identity(m: &mut [f64], n: usize, c: f64) {
    for i in 0..n {
        m[i * n + i] += c;
    }
}

/// e^A, phi_1(A), phi_2(A), phi_3(A) of the n x n row-major `a` into `w`; false (results
/// undefined) when `a` is not finite.
pub fn phi_functions_into(a: &[f64], n: usize, w: &mut PhiWork) -> bool {
    let nn = n * n;
    for v in [
        &mut w.e, &mut w.p1, &mut w.p2, &mut w.p3, &mut w.x, &mut w.t, &mut w.u,
    ] {
        v.resize(nn, 0.0);
    }
    w.d.resize(n, 1.0);
    if !a.iter().all(|v| v.is_finite()) {
        return false;
    }
    w.x.copy_from_slice(a);
    balance(&mut w.x, n, &mut w.d);
    let norm = (0..n)
        .map(|j| (0..n).map(|i| w.x[i * n + j].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if !norm.is_finite() {
        return false;
    }
    let s = if norm > SCALED_NORM {
        (norm / SCALED_NORM).log2().ceil() as i32
    } else {
        0
    };
    w.doublings = s as u32;
    let scale = 0.5f64.powi(s);
    for x in w.x.iter_mut() {
        *x *= scale;
    }
    // phi_3's polynomial sum_j X^j / (j + 3)! by Paterson-Stockmeyer, then
    // phi_k = I / k! + X phi_{k+1} down to phi_0 = e^X.
    w.pow.resize((PS_BLOCK - 1) * nn, 0.0);
    for t in 0..PS_BLOCK - 1 {
        let (done, rest) = w.pow.split_at_mut(t * nn);
        let prev = if t == 0 { &w.x } else { &done[(t - 1) * nn..] };
        mul(&w.x, prev, n, &mut rest[..nn]);
    }
    let blocks = TAYLOR_DEGREE / PS_BLOCK;
    add_block(&mut w.p3, blocks, &w.x, &w.pow, n, true);
    let top = &w.pow[(PS_BLOCK - 2) * nn..];
    for i in (0..blocks).rev() {
        mul(&w.p3, top, n, &mut w.t);
        add_block(&mut w.t, i, &w.x, &w.pow, n, false);
        std::mem::swap(&mut w.p3, &mut w.t);
    }
    mul(&w.x, &w.p3, n, &mut w.p2);
    add_identity(&mut w.p2, n, 0.5);
    mul(&w.x, &w.p2, n, &mut w.p1);
    add_identity(&mut w.p1, n, 1.0);
    mul(&w.x, &w.p1, n, &mut w.e);
    add_identity(&mut w.e, n, 1.0);
    for _ in 0..s {
        // phi_3 <- (e phi_3 + phi_1 / 2 + phi_2 + phi_3) / 8
        mul(&w.e, &w.p3, n, &mut w.t);
        for k in 0..nn {
            w.t[k] = (w.t[k] + w.p1[k] * 0.5 + w.p2[k] + w.p3[k]) * 0.125;
        }
        std::mem::swap(&mut w.p3, &mut w.t);
        // phi_2 <- (e phi_2 + phi_1 + phi_2) / 4
        mul(&w.e, &w.p2, n, &mut w.t);
        for k in 0..nn {
            w.t[k] = (w.t[k] + w.p1[k] + w.p2[k]) * 0.25;
        }
        std::mem::swap(&mut w.p2, &mut w.t);
        // phi_1 <- (e phi_1 + phi_1) / 2
        mul(&w.e, &w.p1, n, &mut w.t);
        for k in 0..nn {
            w.t[k] = (w.t[k] + w.p1[k]) * 0.5;
        }
        std::mem::swap(&mut w.p1, &mut w.t);
        // e <- e e
        mul(&w.e, &w.e, n, &mut w.u);
        std::mem::swap(&mut w.e, &mut w.u);
    }
    // phi_k(A) = D phi_k(B) D^-1 (powers of 2: exact)
    for p in [&mut w.e, &mut w.p1, &mut w.p2, &mut w.p3] {
        for (row, di) in p.chunks_exact_mut(n).zip(&w.d) {
            for (v, dj) in row.iter_mut().zip(&w.d) {
                *v *= di / dj;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// [e^A, phi_1(A), phi_2(A), phi_3(A)] as matrices (all NaN when A is not finite).
    fn phi_functions(a: &DMatrix<f64>) -> [DMatrix<f64>; 4] {
        let n = a.nrows();
        let row_major: Vec<f64> = (0..n * n).map(|k| a[(k / n, k % n)]).collect();
        let mut w = PhiWork::default();
        if !phi_functions_into(&row_major, n, &mut w) {
            return std::array::from_fn(|_| DMatrix::from_element(n, n, f64::NAN));
        }
        [&w.e, &w.p1, &w.p2, &w.p3].map(|m| DMatrix::from_row_slice(n, n, m))
    }

    /// The scalar functions in closed form (z away from 0, where they lose no digits).
    fn closed(z: f64) -> [f64; 4] {
        let e = z.exp();
        [
            e,
            (e - 1.0) / z,
            (e - 1.0 - z) / (z * z),
            (e - 1.0 - z - z * z / 2.0) / (z * z * z),
        ]
    }

    /// 1 x 1 against the closed forms, from the decaying stiff range to growth (relative 1e-12:
    /// round-off of the doublings, about s * 1e-16 with s up to 10, and of the closed forms).
    #[test]
    fn analytic_scalar_functions() {
        for z in [-300.0, -20.0, -1.5, 0.7, 3.0] {
            let got = phi_functions(&DMatrix::from_element(1, 1, z));
            for (k, want) in closed(z).iter().enumerate() {
                assert!(got[k].nrows() == 1);
                let g = got[k][(0, 0)];
                assert!(
                    ((g - want) / want).abs() < 1e-12,
                    "phi_{k}({z}) = {g}, closed form {want}"
                );
            }
        }
    }

    /// A non-normal matrix with a stiff block: the first block row of the exponential of the
    /// 4n x 4n block matrix [[A, I, 0, 0], [0, 0, I, 0], [0, 0, 0, I], 0] (nalgebra's Pade
    /// scaling and squaring) is [e^A, phi_1, phi_2, phi_3]; agreement to 1e-11 of the largest
    /// entry (two independent evaluations, each to round-off times the condition).
    #[test]
    fn analytic_block_exponential_agrees() {
        let n = 5;
        let bad = phi_functions(&DMatrix::from_element(2, 2, f64::INFINITY));
        assert!(bad.iter().all(|p| p.iter().all(|v| v.is_nan())));
        let mut a = DMatrix::<f64>::zeros(n, n);
        for i in 0..n {
            for j in 0..n {
                a[(i, j)] = ((i * 7 + j * 3) % 11) as f64 * 0.3 - 1.5;
            }
        }
        a[(4, 4)] = -80.0; // a millisecond state at a 10 ms step
        a[(3, 4)] = 40.0;
        let mut m = DMatrix::<f64>::zeros(4 * n, 4 * n);
        for i in 0..n {
            for j in 0..n {
                m[(i, j)] = a[(i, j)];
            }
            for b in 0..3 {
                m[(b * n + i, (b + 1) * n + i)] = 1.0;
            }
        }
        let block = m.exp();
        let got = phi_functions(&a);
        for (k, g) in got.iter().enumerate() {
            let want = block.view((0, k * n), (n, n));
            let scale = want.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            let diff = (g - want).iter().fold(0.0f64, |s, v| s.max(v.abs()));
            assert!(
                diff < 1e-11 * scale,
                "phi_{k}: difference {diff:e} of {scale:e}"
            );
        }
    }

    /// The balancing: h M with M a modal block [[0, 1], [-omega^2, -2 zeta omega]] at
    /// omega = 200 rad/s coupled to a slow state, h = 0.01 s (1-norm 400), and A = D h M D^-1
    /// with D = diag(1e4, 1, 1e-3) (mixed units, not powers of 2; 1-norm 100: 7 doublings
    /// unbalanced). Balanced, the norm comes near omega h = 2: at most 2 doublings. phi_k(A) matches
    /// D phi_k(hM) D^-1 entry by entry to 1e-13 of d_i / d_j times the largest entry of
    /// phi_k(hM) (the similarity is exact in theory; this is round-off of a few doublings).
    #[test]
    fn analytic_badly_scaled_matrix_is_balanced() {
        let (w, zeta, h) = (200.0, 0.02, 0.01);
        let m = DMatrix::from_row_slice(
            3,
            3,
            &[
                0.0,
                h,
                0.0,
                -w * w * h,
                -2.0 * zeta * w * h,
                0.3 * h,
                0.0,
                50.0 * h,
                -0.1 * h,
            ],
        );
        let d = [1e4, 1.0, 1e-3];
        let a = DMatrix::from_fn(3, 3, |i, j| d[i] * m[(i, j)] / d[j]);
        let row_major: Vec<f64> = (0..9).map(|k| a[(k / 3, k % 3)]).collect();
        let mut work = PhiWork::default();
        assert!(phi_functions_into(&row_major, 3, &mut work));
        assert!(work.doublings <= 2, "{} doublings", work.doublings);
        let got = [&work.e, &work.p1, &work.p2, &work.p3].map(|p| DMatrix::from_row_slice(3, 3, p));
        for (k, (g, want)) in got.iter().zip(phi_functions(&m)).enumerate() {
            let scale = want.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for i in 0..3 {
                for j in 0..3 {
                    let diff = (g[(i, j)] - d[i] * want[(i, j)] / d[j]).abs();
                    assert!(
                        diff < 1e-13 * scale * d[i] / d[j],
                        "phi_{k}[{i}][{j}]: {} against {}",
                        g[(i, j)],
                        d[i] * want[(i, j)] / d[j]
                    );
                }
            }
        }
    }
}
