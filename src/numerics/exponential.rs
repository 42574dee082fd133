//! Exponential time differencing (Cox and Matthews, J. Comput. Phys. 176, 2002): dx/dt = f(x)
//! is split as L x + N(x) with L a Jacobian of f, and the linear part is
//! integrated exactly through the matrix functions phi_k(hL) (phi1(z) = (e^z - 1)/z,
//! phi2(z) = (e^z - 1 - z)/z^2, phi3(z) = (e^z - 1 - z - z^2/2)/z^3). Stiff but nearly linear
//! parts of f (a flexible vehicle's structural modes, a fast duct volume) have their stiffness in
//! L, where it does not bound the step; the step is set by the accuracy of the slow, nonlinear
//! rest.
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
//! At unequal spacings (the error-controlled steps, [`Spacing::Any`]) the polynomial is the
//! one through N at 0, -h1 and -(h1 + h2) (Newton's divided differences): `h N'(0)` and
//! `h^2 N''(0)` take the place of `dN + ddN/2` and `ddN` (`adams_weights`; at equal spacings
//! the weights are exactly the backward differences', so the results are the same to the bit),
//! and `x+ = x + h [phi1 f(x) + phi2 h N'(0) + phi3 h^2 N''(0)]`. The next term, the cubic
//! through a third previous point, is the error estimate ([`EtdState::error_estimate`]).
//!
//! All are exact for linear f; ETD3 is of order 3, the others of order 2, for any L. L is the
//! finite-difference Jacobian at the point where it was last refreshed: at the start, after the
//! caller marked it stale (the stiff frequencies moved), and when the right-hand side says the
//! state has drifted from that point ([`super::RightHandSide::linearization_drifted`]). A
//! discontinuity of f (an input, a slow-model update) must end the history: a difference across
//! it would enter as an O(h) error.

use super::RightHandSide;

mod phi;
mod phi_cache;

/// Relative change of a modal frequency after which L is refreshed.
pub const REFRESH_OMEGA_REL: f64 = 2e-3;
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

/// Longest step, as a multiple of the previous spacing, that the error-controlled steps take
/// with the history (a level change doubles the step; a communication step shorter than the
/// level's step shortens one; a longer ratio restarts).
pub const MAX_STEP_RATIO: f64 = 2.5;

/// Which previous points a step may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    /// Only points at the step's own spacing (the fixed-step method: its results do not depend
    /// on earlier step lengths).
    Equal,
    /// Points at any spacing up to [`MAX_STEP_RATIO`] shorter (the error-controlled method).
    Any,
}

/// The error estimate of a step of length h in the weighted norm: `c p(h)` with
/// `p(h) = int_0^h s (s + a) (s + b) ds` (see [`EtdState::error_estimate`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorPolynomial {
    /// Weighted norm of the third divided difference of N (1/s^4: N is a rate, divided by three
    /// time spans; the weights make it per unit of tolerance times scale).
    pub c: f64,
    /// Time back to the previous point and to the one before it (s).
    pub a: f64,
    pub b: f64,
}

impl ErrorPolynomial {
    /// The estimate for a step of length `h` (s).
    pub fn at(&self, h: f64) -> f64 {
        let (a, b) = (self.a, self.b);
        self.c * h * h * (h * h / 4.0 + (a + b) * h / 3.0 + a * b / 2.0)
    }
}

/// The Adams polynomial through N at 0, -r1 h, -(r1 + r2) h as weights of N_0, N_1, N_2:
/// `h N'(0) ~ sum alpha_k N_k` and `h^2 N''(0) ~ sum beta_k N_k` (Newton's divided differences;
/// for r1 = r2 = 1 exactly (1.5, -2, 0.5) and (1, -2, 1), the backward differences).
fn adams_weights(r1: f64, r2: f64) -> ([f64; 3], [f64; 3]) {
    let s = r1 + r2;
    let d = [1.0 / (r1 * s), -(1.0 / r1 + 1.0 / r2) / s, 1.0 / (r2 * s)];
    (
        [1.0 / r1 + r1 * d[0], -1.0 / r1 + r1 * d[1], r1 * d[2]],
        [2.0 * d[0], 2.0 * d[1], 2.0 * d[2]],
    )
}

/// Which contents L has: a number no other L of this process had, given at every change, so
/// that the phi cache knows its L unchanged without comparing it (0: unknown, compared). Not
/// part of the state: every tag equals every other, so states compare by their numbers.
#[derive(Debug, Clone, Copy, Default)]
struct LTag(u64);

impl PartialEq for LTag {
    fn eq(&self, _: &LTag) -> bool {
        true
    }
}

impl LTag {
    /// A tag no L had before.
    fn fresh() -> LTag {
        static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
        LTag(NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed))
    }
}

/// The integrator's own dynamic state: the linear part and the previous point (saved with the
/// FMU state, so a restored run continues bit for bit).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EtdState {
    /// L, row-major n x n (empty before the first step); changed only through
    /// [`EtdState::l_mut`] and the refresh, which give it a new tag.
    l: Vec<f64>,
    l_tag: LTag,
    /// The state at which L was computed.
    pub x_ref: Vec<f64>,
    /// L must be recomputed before the next step (the modes were re-solved).
    pub stale: bool,
    /// The previous point (empty when there is none usable) and the last step's length.
    pub x_prev: Vec<f64>,
    pub f_prev: Vec<f64>,
    pub h_prev: f64,
    /// The point before the previous one, `h_prev2` before it (empty when there is none
    /// usable).
    pub x_prev2: Vec<f64>,
    pub f_prev2: Vec<f64>,
    pub h_prev2: f64,
    /// The point before that, `h_prev3` earlier still: with the three others it gives the
    /// third divided difference of N, the error estimate of the error-controlled steps
    /// (empty when there is none usable).
    pub x_prev3: Vec<f64>,
    pub f_prev3: Vec<f64>,
    pub h_prev3: f64,
    /// The error-controlled steps' level k (steps of about `h0 2^k`) and the steps taken at it
    /// since it last changed (see [`super::stepping`]).
    pub level: u64,
    pub level_steps: u64,
    /// The modal frequencies (rad/s) L was last marked stale for (set by the caller; see
    /// [`EtdState::modes_resolved`]).
    pub omega_ref: Vec<f64>,
}

/// The phi functions of the steps in use ([`phi_cache::PhiSlots`]) and the scratch vectors of
/// one step (derived from the state, so not saved: they change the time a step takes, never
/// its result).
#[derive(Debug, Clone, Default)]
pub struct PhiCache {
    slots: phi_cache::PhiSlots,
    a: Vec<f64>,
    fa: Vec<f64>,
    v1: Vec<f64>,
    v2: Vec<f64>,
    v3: Vec<f64>,
    acc: Vec<f64>,
    xp: Vec<f64>,
    fp: Vec<f64>,
}

impl EtdState {
    /// L, row-major n x n (empty before the first step).
    pub fn l(&self) -> &[f64] {
        &self.l
    }

    /// L to overwrite (a restore of the saved state).
    pub fn l_mut(&mut self) -> &mut Vec<f64> {
        self.l_tag = LTag::fresh();
        &mut self.l
    }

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
    pub fn modes_resolved(&mut self, omegas: &[f64]) {
        self.forget_history();
        let moved = omegas.len() != self.omega_ref.len()
            || omegas.iter().zip(&self.omega_ref).any(|(w, w0)| {
                // NaN counts as moved
                let near = (w - w0).abs() <= REFRESH_OMEGA_REL * w0.abs();
                !near
            });
        if moved {
            self.invalidate();
            self.omega_ref.clear();
            self.omega_ref.extend_from_slice(omegas);
        }
    }

    /// The six vectors of the previous points (state and f, newest first).
    fn history_buffers(&mut self) -> [&mut Vec<f64>; 6] {
        [
            &mut self.x_prev,
            &mut self.f_prev,
            &mut self.x_prev2,
            &mut self.f_prev2,
            &mut self.x_prev3,
            &mut self.f_prev3,
        ]
    }

    /// Forgets the previous points (the next step starts with ETD2RK). The last step lengths
    /// and the level stay: a next step equal to one up to round-off takes it exactly
    /// ([`Self::step_for`]), so the cached phi functions stay valid.
    pub fn forget_history(&mut self) {
        for v in self.history_buffers() {
            v.clear();
        }
    }

    /// Forgets the history and returns the error-controlled steps to level 0 (the shortest
    /// step): f or the state jumped (an input, the gains, a new trim), so that the solution's
    /// past says nothing about the step it needs now.
    pub fn restart(&mut self) {
        self.forget_history();
        self.drop_to_level_0();
    }

    /// Returns the error-controlled steps to level 0, keeping the history.
    pub fn drop_to_level_0(&mut self) {
        self.level = 0;
        self.level_steps = 0;
    }

    /// Moves the history onto new inputs: f at the previous points gains the jump
    /// `f_new - f_old` that the inputs made at the present point (f there with the new and with
    /// the history's inputs). The shifted values differ from f at the previous points with the
    /// new inputs by O(h |du|) (the change of df/du along the last two steps), which enters a
    /// step as O(h^2 |du|): the order of the restart it replaces, without its second
    /// evaluation.
    pub fn shift_history(&mut self, f_new: &[f64], f_old: &[f64]) {
        for f in [&mut self.f_prev, &mut self.f_prev2, &mut self.f_prev3] {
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

    /// The step to take for a requested step `h`: a previous spacing when `h` differs from it
    /// by round-off only (communication points summed in floating point), so that the history
    /// and the cached matrix functions stay usable (from saved values only, so that a restored
    /// run takes the same steps).
    pub fn step_for(&self, h: f64) -> f64 {
        [self.h_prev, self.h_prev2, self.h_prev3]
            .into_iter()
            .find(|p| (h - p).abs() <= STEP_REL_TOL * h)
            .unwrap_or(h)
    }

    /// How many previous points a step of length `h` from a state of length `n` can use.
    /// `Spacing::Equal`: only points at the spacing `h` (the fixed-step method); `Spacing::Any`:
    /// points at spacings down to `h / MAX_STEP_RATIO` (the error-controlled method; a longer
    /// step extrapolates the polynomial further than it is accurate).
    fn usable_history(&self, h: f64, n: usize, spacing: Spacing) -> usize {
        let held = |x: &Vec<f64>, f: &Vec<f64>| x.len() == n && f.len() == n;
        let near = |a: f64, b: f64| match spacing {
            Spacing::Equal => a == b,
            // a spacing that is not a positive finite time (a corrupted saved state) is unusable
            Spacing::Any => a.is_finite() && a > 0.0 && a * MAX_STEP_RATIO >= b,
        };
        if !held(&self.x_prev, &self.f_prev) || !near(self.h_prev, h) {
            0
        } else if !held(&self.x_prev2, &self.f_prev2) || !near(self.h_prev2, self.h_prev) {
            1
        } else {
            2
        }
    }

    /// Shifts the history by one step: `x` (with `fx`) becomes the previous point, `h` before
    /// the new present point.
    fn push_history(&mut self, x: &[f64], fx: &[f64], h: f64) {
        // All six buffers at full size from the first step on: the swaps below then never
        // meet a vector that has to grow (no allocation in later steps).
        for v in self.history_buffers() {
            v.reserve(x.len().saturating_sub(v.len()));
        }
        std::mem::swap(&mut self.x_prev2, &mut self.x_prev3);
        std::mem::swap(&mut self.f_prev2, &mut self.f_prev3);
        std::mem::swap(&mut self.x_prev, &mut self.x_prev2);
        std::mem::swap(&mut self.f_prev, &mut self.f_prev2);
        self.h_prev3 = self.h_prev2;
        self.h_prev2 = self.h_prev;
        self.x_prev.clear();
        self.x_prev.extend_from_slice(x);
        self.f_prev.clear();
        self.f_prev.extend_from_slice(fx);
        self.h_prev = h;
    }

    /// The error-estimate of a step of length `h` from `x` (with `fx`), in the weighted norm
    /// `max_i |e_i| inv_w_i`, as the polynomial `E p(h)` of the step: the next term of the
    /// Adams polynomial, the cubic through N at the present and the three previous points,
    /// integrated over the step (with phi_k(hL) ~ 1/k!, which over-estimates the stiff
    /// components that e^(hL) damps): `e = c int_0^h s (s + a) (s + b) ds`, c the third
    /// divided difference of N, a = `h_prev`, b = `h_prev + h_prev2`. For equal spacings
    /// `e = 3/8 h dddN`, the error constant of the third-order Adams-Bashforth method
    /// (Hairer, Norsett and Wanner, Solving ODEs I, sec. III.1). None without three previous
    /// points.
    pub fn error_estimate(
        &self,
        x: &[f64],
        fx: &[f64],
        inv_w: &[f64],
        scratch: &mut PhiCache,
    ) -> Option<ErrorPolynomial> {
        let n = x.len();
        let held = [
            (&self.x_prev, &self.f_prev),
            (&self.x_prev2, &self.f_prev2),
            (&self.x_prev3, &self.f_prev3),
        ]
        .iter()
        .all(|(x, f)| x.len() == n && f.len() == n);
        let (h1, h2, h3) = (self.h_prev, self.h_prev2, self.h_prev3);
        let spaced = [h1, h2, h3].iter().all(|h| h.is_finite() && *h > 0.0);
        if !held || !spaced || self.l.len() != n * n || inv_w.len() != n {
            return None;
        }
        // Newton's divided differences at t = 0, -h1, -(h1 + h2), -(h1 + h2 + h3): the weights
        // of N_0..N_3 in N[0, 1, 2, 3].
        let (d01, d12, d23) = (1.0 / h1, 1.0 / h2, 1.0 / h3);
        let (s02, s13, s03) = (h1 + h2, h2 + h3, h1 + h2 + h3);
        let dd012 = [d01 / s02, -(d01 + d12) / s02, d12 / s02, 0.0];
        let dd123 = [0.0, d12 / s13, -(d12 + d23) / s13, d23 / s13];
        let w: [f64; 4] = std::array::from_fn(|k| (dd012[k] - dd123[k]) / s03);
        let (dx, df) = (&mut scratch.v1, &mut scratch.v2);
        dx.resize(n, 0.0);
        df.resize(n, 0.0);
        let pts = [
            (x, fx),
            (&self.x_prev[..], &self.f_prev[..]),
            (&self.x_prev2[..], &self.f_prev2[..]),
            (&self.x_prev3[..], &self.f_prev3[..]),
        ];
        for i in 0..n {
            dx[i] = pts.iter().zip(&w).map(|((x, _), w)| w * x[i]).sum();
            df[i] = pts.iter().zip(&w).map(|((_, f), w)| w * f[i]).sum();
        }
        // c = DD(f) - L DD(x), weighted
        let mut norm = 0.0f64;
        for (i, row) in self.l.chunks_exact(n).enumerate() {
            let lx: f64 = row.iter().zip(dx.iter()).map(|(l, v)| l * v).sum();
            let e = ((df[i] - lx) * inv_w[i]).abs();
            norm = if e.is_nan() {
                f64::INFINITY
            } else {
                norm.max(e)
            };
        }
        Some(ErrorPolynomial {
            c: norm,
            a: h1,
            b: h1 + h2,
        })
    }

    /// Whether L must be recomputed at `x`: marked stale, sized for another state, or drifted
    /// from `x_ref` as far as the right-hand side says matters.
    fn needs_refresh(&self, x: &[f64], f: &impl RightHandSide) -> bool {
        if self.stale || self.l.len() != x.len() * x.len() || self.x_ref.len() != x.len() {
            return true;
        }
        f.linearization_drifted(x, &self.x_ref)
    }

    /// Recomputes L at `x` (with `fx` = f(t, x)) by forward differences of `f` at the time `t`.
    fn refresh<R: RightHandSide>(
        &mut self,
        t: f64,
        x: &[f64],
        fx: &[f64],
        f: &mut R,
        cache: &mut PhiCache,
    ) {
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
                f.derivative(t, &cache.xp, &mut cache.fp).is_ok()
            });
            cache.xp[j] = xj;
            for (i, f0) in fx.iter().enumerate() {
                self.l[i * n + j] = signed.map_or(0.0, |d| (cache.fp[i] - f0) / d);
            }
        }
        self.l_tag = LTag::fresh();
        self.x_ref.clear();
        self.x_ref.extend_from_slice(x);
        self.stale = false;
    }
}

/// out = sum_k P_k v_k, each P_k column-major n x n: one pass over the columns j, adding
/// sum_k P_k[:, j] v_k[j] to `out` (contiguous columns: the inner loop vectorizes), two columns
/// at a time (the sums in the same order, with half the passes over `out`). Not inlined: as a
/// function of its own, `out` cannot overlap the matrices.
#[inline(never)]
fn sum_products<const K: usize>(out: &mut [f64], p: [&[f64]; K], v: [&[f64]; K]) {
    let n = out.len();
    out.fill(0.0);
    let column = |k: usize, j: usize| &p[k][j * n..(j + 1) * n];
    let mut j = 0;
    while j + 1 < n {
        let (a, b): ([&[f64]; K], [&[f64]; K]) = (
            std::array::from_fn(|k| column(k, j)),
            std::array::from_fn(|k| column(k, j + 1)),
        );
        let (wa, wb): ([f64; K], [f64; K]) = (
            std::array::from_fn(|k| v[k][j]),
            std::array::from_fn(|k| v[k][j + 1]),
        );
        for (i, o) in out.iter_mut().enumerate() {
            let mut s = *o;
            for k in 0..K {
                s += a[k][i] * wa[k];
            }
            for k in 0..K {
                s += b[k][i] * wb[k];
            }
            *o = s;
        }
        j += 2;
    }
    if j < n {
        let a: [&[f64]; K] = std::array::from_fn(|k| column(k, j));
        let wa: [f64; K] = std::array::from_fn(|k| v[k][j]);
        for (i, o) in out.iter_mut().enumerate() {
            let mut s = *o;
            for k in 0..K {
                s += a[k][i] * wa[k];
            }
            *o = s;
        }
    }
}

/// One step of length `h` from `x` at the time `t` (with `fx` = f(t, x)) into `x_new`; uses the
/// previous points of `st` that `spacing` admits and updates them. `f` is evaluated once (ETD2,
/// ETD3) or twice (ETD2RK, one of them in the caller's next step).
#[allow(clippy::too_many_arguments)] // the step, its state and its scratch, kept apart for the borrows
pub fn step<R: RightHandSide>(
    st: &mut EtdState,
    cache: &mut PhiCache,
    spacing: Spacing,
    t: f64,
    h: f64,
    x: &[f64],
    fx: &[f64],
    x_new: &mut [f64],
    f: &mut R,
) -> Result<(), R::Error> {
    let n = x.len();
    if st.needs_refresh(x, f) {
        st.refresh(t, x, fx, f, cache);
    }
    let PhiCache {
        slots,
        a,
        fa,
        v1,
        v2,
        v3,
        acc,
        ..
    } = cache;
    let [phi1, phi2, phi3] = slots
        .ensure(h, &st.l, st.l_tag.0, n)
        .map_err(R::Error::from)?;
    for v in [&mut *a, &mut *fa, &mut *v1, &mut *v2, &mut *v3, &mut *acc] {
        v.resize(n, 0.0);
    }
    let (x1, f1, x2, f2) = (&st.x_prev, &st.f_prev, &st.x_prev2, &st.f_prev2);
    match st.usable_history(h, n, spacing) {
        2 => {
            // dx, df: the combination of h N'(0) (backward differences at x, in steps of h);
            // ddx, ddf: that of h^2 N''(0); x+ = x + h [phi1 f(x) + phi2 h N' + phi3 h^2 N'']
            // with the L parts taken out (module doc)
            let (wa, wb) = adams_weights(st.h_prev / h, st.h_prev2 / h);
            for i in 0..n {
                let dx = wa[0] * x[i] + wa[1] * x1[i] + wa[2] * x2[i];
                let ddx = wb[0] * x[i] + wb[1] * x1[i] + wb[2] * x2[i];
                let df = wa[0] * fx[i] + wa[1] * f1[i] + wa[2] * f2[i];
                let ddf = wb[0] * fx[i] + wb[1] * f1[i] + wb[2] * f2[i];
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
            let c = h / st.h_prev;
            for i in 0..n {
                let dx = c * (x[i] - x1[i]);
                v1[i] = h * fx[i] - dx;
                v2[i] = h * (c * (fx[i] - f1[i]));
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
            f.derivative(t + h, a, fa)?;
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
mod tests;
