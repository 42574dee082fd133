//! Exponential time differencing (Cox and Matthews, J. Comput. Phys. 176, 2002) for the coupled
//! vehicle: dx/dt = f(x) is split as L x + N(x) with L a Jacobian of f, and the linear part is
//! integrated exactly through the matrix functions phi_k(hL) (phi1(z) = (e^z - 1)/z,
//! phi2(z) = (e^z - 1 - z)/z^2, phi3(z) = (e^z - 1 - z - z^2/2)/z^3). The structural modes and
//! the millisecond duct volume of the dynamic engine are stiff but nearly linear, so their
//! stiffness sits in L and does not bound the step; the step is set by the accuracy of the
//! slow, nonlinear rest.
//!
//! The scheme is the exponential Adams method (Beylkin, Keiser and Vozovoi, J. Comput. Phys.
//! 147, 1998; Hochbruck and Ostermann, Acta Numerica 19, 2010, sec. 2.5): N along the step is
//! the polynomial through N at the present and the previous equally spaced points, integrated
//! exactly against e^((h - s)L). With backward differences `dN = N0 - N1`, `ddN = N0 - 2 N1 + N2`
//! (`N_k = f(x_k) - L x_k`), one evaluation per step:
//!
//! * ETD3, two previous points: `x+ = x + h [phi1 f(x) + phi2 (dN + ddN/2) + phi3 ddN]`;
//! * ETD2, one previous point: `x+ = x + h [phi1 f(x) + phi2 dN]`;
//! * ETD2RK, the self-starting two-stage form where there is no usable previous point (the
//!   start, a changed input, a slow-model update, a changed step), two evaluations:
//!   `a = x + h phi1 f(x)`, `x+ = a + h phi2 [f(a) - f(x) - L (a - x)]`.
//!
//! With `phi_k(hL) hL = phi_(k-1)(hL) - I / (k-1)!`, the products with L drop out of the
//! steps: `h phi2 L dx = (phi1 - I) dx`, `h phi3 L dx = (phi2 - I/2) dx`, so ETD3 is
//! `x+ = x + dx + ddx/2 + phi1 (h f(x) - dx) + phi2 (h df - ddx) + phi3 h ddf` (`dx`, `df` the
//! combinations of x and f that form dN + ddN/2, `ddx`, `ddf` those of ddN): three
//! matrix-vector products per step, one pass over the stored phi_k (column-major: sums of
//! columns, which vectorize). L enters a step only through the phi_k.
//!
//! All are exact for linear f; ETD3 is of order 3, the others of order 2, for any L. L is the
//! finite-difference Jacobian at the point where it was last refreshed: at the start, after the
//! modes were re-solved, and when the flight condition has drifted (airspeed by 1 %, altitude
//! by 500 m) since. A discontinuity of f (an input, the TPS update) must end the history: a
//! difference across it would enter as an O(h) error.

use crate::model::dynamics::rigid_index;
use crate::model::error::{ModelError, ModelResult};

mod phi;

/// Relative airspeed change after which L is refreshed.
pub const REFRESH_AIRSPEED_REL: f64 = 0.01;
/// Relative change of a modal frequency after which L is refreshed.
pub const REFRESH_OMEGA_REL: f64 = 2e-3;
/// Altitude change (m) after which L is refreshed.
pub const REFRESH_ALTITUDE_M: f64 = 500.0;
/// Steps closer than this fraction are the same step (the difference is round-off of the
/// communication times; the state moves by the derivative times this fraction of a step).
pub const STEP_REL_TOL: f64 = 1e-12;
/// Finite-difference perturbation of entry j of the Jacobian: this fraction of max(|x_j|,
/// JACOBIAN_FLOOR). Forward differences from f(x), which the step has already: n evaluations
/// instead of the 2n of central ones; truncation O(delta), round-off about 1.4 eps |f| / delta,
/// twice that of central differences at the same delta, so delta is twice the 1e-6 those used:
/// the same round-off, and a truncation of 1e-6 of the relative curvature, which the method
/// does not need to be smaller (L need only be approximate: the remainder f - L x carries the
/// rest and the scheme's order holds for any L). Round-off in L passes into the stiff modes'
/// rates: with a floor of 1e-2 the last-bit differences of two platforms' libm made the linux64
/// and win64 runs differ by 3e-8 of eta_dot_3's range (scripts/test_wine.sh), so the floor of
/// 1 (in the state's SI unit) keeps the small states (alpha, the modal coordinates and rates,
/// pitch rate, flight-path angle) at perturbations of 2e-6; the large states (speed, altitude,
/// fuel) take 2e-6 of their value, and a state that cannot be perturbed upwards (a full tank)
/// is perturbed downwards.
const JACOBIAN_REL_STEP: f64 = 2e-6;
const JACOBIAN_FLOOR: f64 = 1.0;

/// The integrator's own dynamic state: the linear part and the previous point (saved with the
/// FMU state, so a restored run continues bit for bit).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EtdState {
    /// L, row-major n x n (empty before the first step).
    pub l: Vec<f64>,
    /// The state at which L was computed.
    pub x_ref: Vec<f64>,
    /// L must be recomputed before the next step (the modes were re-solved).
    pub stale: bool,
    /// The previous point (empty when there is none usable) and the last step's length.
    pub x_prev: Vec<f64>,
    pub f_prev: Vec<f64>,
    pub h_prev: f64,
    /// The point before the previous one, one step `h_prev` earlier (empty when there is none
    /// usable).
    pub x_prev2: Vec<f64>,
    pub f_prev2: Vec<f64>,
    /// The modal frequencies (rad/s) L was last marked stale for (set by the caller; see
    /// [`EtdState::modes_resolved`]).
    pub omega_ref: Vec<f64>,
}

/// phi1(hL), phi2(hL) and phi3(hL) for one step size and one L (derived from the state, so not
/// saved), stored column-major: they are computed as the phi functions of (hL)^T, which are
/// their transposes.
#[derive(Debug, Clone, Default)]
pub struct PhiCache {
    h: f64,
    l: Vec<f64>,
    /// phi_1..phi_3 of (hL)^T (and the workspace).
    phi: phi::PhiWork,
    /// Scratch vectors of one step.
    a: Vec<f64>,
    fa: Vec<f64>,
    v1: Vec<f64>,
    v2: Vec<f64>,
    v3: Vec<f64>,
    acc: Vec<f64>,
    xp: Vec<f64>,
    fp: Vec<f64>,
    /// (h L)^T.
    hl_t: Vec<f64>,
}

impl EtdState {
    /// Marks L for refresh (the modes changed).
    pub fn invalidate(&mut self) {
        self.stale = true;
    }

    /// The modes were re-solved, with frequencies `omegas`: the history ends (f changed under
    /// it), and L is marked for refresh once some frequency has moved by more than
    /// [`REFRESH_OMEGA_REL`] since the frequencies L was last refreshed for (or the count
    /// changed). A fuel-burning flight re-solves every few seconds with frequency changes of
    /// about 2e-4; L only needs to be near the Jacobian (the remainder f - L x carries the
    /// rest), so refreshing at every re-solution cost n evaluations for nothing.
    pub fn modes_resolved(&mut self, omegas: impl ExactSizeIterator<Item = f64> + Clone) {
        self.forget_history();
        let moved = omegas.len() != self.omega_ref.len()
            || omegas.clone().zip(&self.omega_ref).any(|(w, w0)| {
                // NaN counts as moved
                let near = (w - w0).abs() <= REFRESH_OMEGA_REL * w0.abs();
                !near
            });
        if moved {
            self.invalidate();
            self.omega_ref.clear();
            self.omega_ref.extend(omegas);
        }
    }

    /// Forgets the previous point (the next step starts with ETD2RK). The last step length
    /// stays: a next step equal to it up to round-off takes it exactly ([`Self::step_for`]),
    /// so the cached phi functions stay valid.
    pub fn forget_history(&mut self) {
        self.x_prev.clear();
        self.f_prev.clear();
        self.x_prev2.clear();
        self.f_prev2.clear();
    }

    /// Moves the history onto new inputs: f at the previous points gains the jump
    /// `f_new - f_old` that the inputs made at the present point (f there with the new and with
    /// the history's inputs). The shifted values differ from f at the previous points with the
    /// new inputs by O(h |du|) (the change of df/du along the last two steps), which enters a
    /// step as O(h^2 |du|): the order of the restart it replaces, without its second
    /// evaluation.
    pub fn shift_history(&mut self, f_new: &[f64], f_old: &[f64]) {
        for f in [&mut self.f_prev, &mut self.f_prev2] {
            if f.len() == f_new.len() && f.len() == f_old.len() {
                for ((v, n), o) in f.iter_mut().zip(f_new).zip(f_old) {
                    *v += n - o;
                }
            }
        }
    }

    /// Whether a previous point is kept.
    pub fn has_history(&self) -> bool {
        !self.x_prev.is_empty()
    }

    /// The step to take for a requested step `h`: the previous step when `h` differs from it
    /// by round-off only (communication points summed in floating point), so that the history
    /// and the cached matrix functions stay usable.
    pub fn step_for(&self, h: f64) -> f64 {
        if (h - self.h_prev).abs() <= STEP_REL_TOL * h {
            self.h_prev
        } else {
            h
        }
    }

    /// How many previous points at the spacing `h` a step from a state of length `n` can use.
    fn usable_history(&self, h: f64, n: usize) -> usize {
        if self.h_prev != h || self.x_prev.len() != n || self.f_prev.len() != n {
            0
        } else if self.x_prev2.len() != n || self.f_prev2.len() != n {
            1
        } else {
            2
        }
    }

    /// Shifts the history by one step: `x` (with `fx`) becomes the previous point.
    fn push_history(&mut self, x: &[f64], fx: &[f64], h: f64) {
        // All four buffers at full size from the first step on: the swaps below then never
        // meet a vector that has to grow (no allocation in later steps).
        for v in [
            &mut self.x_prev,
            &mut self.f_prev,
            &mut self.x_prev2,
            &mut self.f_prev2,
        ] {
            v.reserve(x.len().saturating_sub(v.len()));
        }
        std::mem::swap(&mut self.x_prev, &mut self.x_prev2);
        std::mem::swap(&mut self.f_prev, &mut self.f_prev2);
        if self.h_prev != h {
            self.x_prev2.clear();
            self.f_prev2.clear();
        }
        self.x_prev.clear();
        self.x_prev.extend_from_slice(x);
        self.f_prev.clear();
        self.f_prev.extend_from_slice(fx);
        self.h_prev = h;
    }

    fn needs_refresh(&self, x: &[f64]) -> bool {
        if self.stale || self.l.len() != x.len() * x.len() || self.x_ref.len() != x.len() {
            return true;
        }
        let (v, v0) = (x[rigid_index::V], self.x_ref[rigid_index::V]);
        let (h, h0) = (x[rigid_index::H], self.x_ref[rigid_index::H]);
        (v - v0).abs() > REFRESH_AIRSPEED_REL * v0.abs() || (h - h0).abs() > REFRESH_ALTITUDE_M
    }

    /// Recomputes L at `x` (with `fx` = f(x)) by forward differences of `f`.
    fn refresh(
        &mut self,
        x: &[f64],
        fx: &[f64],
        f: &mut impl FnMut(&[f64], &mut [f64]) -> ModelResult<()>,
        cache: &mut PhiCache,
    ) -> ModelResult<()> {
        let n = x.len();
        self.l.resize(n * n, 0.0);
        cache.xp.clear();
        cache.xp.extend_from_slice(x);
        cache.fp.resize(n, 0.0);
        for (j, &xj) in x.iter().enumerate() {
            let delta = JACOBIAN_REL_STEP * xj.abs().max(JACOBIAN_FLOOR);
            // Backwards where the forward point leaves the model's domain (a full tank cannot
            // take more fuel); a column neither side can evaluate stays zero.
            let signed = [delta, -delta].into_iter().find(|&d| {
                cache.xp[j] = xj + d;
                f(&cache.xp, &mut cache.fp).is_ok()
            });
            cache.xp[j] = xj;
            for (i, f0) in fx.iter().enumerate() {
                self.l[i * n + j] = signed.map_or(0.0, |d| (cache.fp[i] - f0) / d);
            }
        }
        self.x_ref.clear();
        self.x_ref.extend_from_slice(x);
        self.stale = false;
        Ok(())
    }
}

impl PhiCache {
    /// phi1(hL), phi2(hL), phi3(hL), column-major ([`phi::phi_functions_into`] of (hL)^T).
    fn ensure(&mut self, h: f64, l: &[f64], n: usize) -> ModelResult<()> {
        // bitwise equality, without early exit (vectorizes; 225 entries each step)
        let same_l = self.l.len() == l.len()
            && self
                .l
                .iter()
                .zip(l)
                .fold(0, |d, (a, b)| d | (a.to_bits() ^ b.to_bits()))
                == 0;
        if self.h == h && same_l && self.phi.p1.len() == n * n {
            return Ok(());
        }
        self.hl_t.resize(n * n, 0.0);
        for (j, row) in l.chunks_exact(n).enumerate() {
            for (i, v) in row.iter().enumerate() {
                self.hl_t[i * n + j] = h * v;
            }
        }
        let w = &mut self.phi;
        let finite = phi::phi_functions_into(&self.hl_t, n, w)
            && [&w.p1, &w.p2, &w.p3]
                .iter()
                .all(|p| p.iter().all(|v| v.is_finite()));
        if !finite {
            self.l.clear(); // the functions were overwritten: no (h, L) matches them now
            return Err(ModelError::NoConvergence(
                "exponential integrator: phi functions of the Jacobian are not finite".into(),
            ));
        }
        self.h = h;
        self.l.clear();
        self.l.extend_from_slice(l);
        Ok(())
    }
}

/// out = sum_k P_k v_k, each P_k column-major n x n: one pass over the columns j, adding
/// sum_k P_k[:, j] v_k[j] to `out` (contiguous columns: the inner loop vectorizes).
fn sum_products<const K: usize>(out: &mut [f64], p: [&[f64]; K], v: [&[f64]; K]) {
    let n = out.len();
    out.fill(0.0);
    for j in 0..n {
        let cols: [&[f64]; K] = std::array::from_fn(|k| &p[k][j * n..(j + 1) * n]);
        let w: [f64; K] = std::array::from_fn(|k| v[k][j]);
        for (i, o) in out.iter_mut().enumerate() {
            let mut s = *o;
            for k in 0..K {
                s += cols[k][i] * w[k];
            }
            *o = s;
        }
    }
}

/// One step of length `h` from `x` (with `fx` = f(x)) into `x_new`; uses and updates the
/// previous points of `st`. `f` is evaluated once (ETD2, ETD3) or twice (ETD2RK, one of them
/// in the caller's next step).
pub fn step(
    st: &mut EtdState,
    cache: &mut PhiCache,
    h: f64,
    x: &[f64],
    fx: &[f64],
    x_new: &mut [f64],
    f: &mut impl FnMut(&[f64], &mut [f64]) -> ModelResult<()>,
) -> ModelResult<()> {
    let n = x.len();
    if st.needs_refresh(x) {
        st.refresh(x, fx, f, cache)?;
    }
    cache.ensure(h, &st.l, n)?;
    let PhiCache {
        phi:
            phi::PhiWork {
                p1: phi1,
                p2: phi2,
                p3: phi3,
                ..
            },
        a,
        fa,
        v1,
        v2,
        v3,
        acc,
        ..
    } = cache;
    for v in [&mut *a, &mut *fa, &mut *v1, &mut *v2, &mut *v3, &mut *acc] {
        v.resize(n, 0.0);
    }
    let (x1, f1, x2, f2) = (&st.x_prev, &st.f_prev, &st.x_prev2, &st.f_prev2);
    match st.usable_history(h, n) {
        2 => {
            // dx, df: the combination of dN + ddN/2 (backward differences at x); ddx, ddf: ddN
            for i in 0..n {
                let dx = 1.5 * x[i] - 2.0 * x1[i] + 0.5 * x2[i];
                let ddx = x[i] - 2.0 * x1[i] + x2[i];
                let df = 1.5 * fx[i] - 2.0 * f1[i] + 0.5 * f2[i];
                let ddf = fx[i] - 2.0 * f1[i] + f2[i];
                v1[i] = h * fx[i] - dx;
                v2[i] = h * df - ddx;
                v3[i] = h * ddf;
                a[i] = dx + 0.5 * ddx;
            }
            sum_products(acc, [phi1, phi2, phi3], [v1, v2, v3]);
            for i in 0..n {
                x_new[i] = x[i] + (a[i] + acc[i]);
            }
        }
        1 => {
            for i in 0..n {
                let dx = x[i] - x1[i];
                v1[i] = h * fx[i] - dx;
                v2[i] = h * (fx[i] - f1[i]);
                a[i] = dx;
            }
            sum_products(acc, [phi1, phi2], [v1, v2]);
            for i in 0..n {
                x_new[i] = x[i] + (a[i] + acc[i]);
            }
        }
        _ => {
            // a = x + u, u = h phi1 f(x); x+ = a + (I - phi1) u + h phi2 (f(a) - f(x))
            for (v, fxi) in v1.iter_mut().zip(fx) {
                *v = h * fxi;
            }
            sum_products(v3, [phi1], [v1]);
            for i in 0..n {
                a[i] = x[i] + v3[i];
            }
            f(a, fa)?;
            for i in 0..n {
                v1[i] = -v3[i];
                v2[i] = h * (fa[i] - fx[i]);
            }
            sum_products(acc, [phi1, phi2], [v1, v2]);
            for i in 0..n {
                x_new[i] = a[i] + (v3[i] + acc[i]);
            }
        }
    }
    st.push_history(x, fx, h);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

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
        st.modes_resolved(small.iter().copied());
        assert!(!st.stale && !st.has_history());
        assert_eq!(st.omega_ref, [18.0, 46.0, 91.0]);
        let large = [18.0, 46.0, 91.0 * (1.0 - 1.5 * REFRESH_OMEGA_REL)];
        st.modes_resolved(large.iter().copied());
        assert!(st.stale);
        assert_eq!(st.omega_ref, large);
        for moved in [vec![18.0, 46.0], vec![f64::NAN, 46.0, 91.0]] {
            let mut st = EtdState {
                omega_ref: vec![18.0, 46.0, 91.0],
                ..Default::default()
            };
            st.modes_resolved(moved.iter().copied());
            assert!(st.stale);
        }
    }
}
