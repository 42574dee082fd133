//! The assumed-modes eigen-solution (Bolender 2009, eqs. 26-28), mode normalisation and tracking, and
//! fast evaluation of the retained mode shapes.
//!
//! The modal quantities the solution serves (shapes along the beam, generalized forces,
//! accelerations, deformation) are read in [`shapes`].

use super::basis::{ShapeDerivs, RIGID_SHAPES};
use super::eigen;
use crate::model::error::{ModelError, ModelResult};

mod shapes;
pub use shapes::ModalDeformation;

/// The basis evaluated where the solver needs it, prepared once per structure, laid out for
/// the loops that read it: contiguous runs of f64 that vectorize.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct BasisTables {
    /// Number of basis functions (rigid + flexible).
    pub n_basis: usize,
    /// Beam length (m).
    pub length_m: f64,
    /// Quadrature weights (m).
    pub weights_m: Vec<f64>,
    /// Basis values and curvatures (1/m^2) at the quadrature nodes, node-major:
    /// `[q * n_basis + j]` (the mass and the stiffness matrix read one each).
    value_at_nodes: Vec<f64>,
    curvature_at_nodes: Vec<f64>,
    /// Number of intervals of the uniform shape grid over [0, L].
    pub grid_intervals: usize,
    /// Basis at the grid points, basis-major and flat: value, slope and curvature of basis
    /// function `j` at point `k` are `[(j * (grid_intervals + 1) + k) * 3 + 0..3]` (a mode's grid
    /// is then a sum of contiguous runs, one per basis function); point 0 is the nose.
    grid_by_basis: Vec<f64>,
    /// Stations (m, sorted, distinct) at which every solution tabulates its interpolated shapes
    /// and slopes ([`Modes`]): the fixed stations the aerodynamics and the generalized forces
    /// read at every evaluation.
    pub stations_m: Vec<f64>,
    /// The panels (centre, length, m) whose line loads [`Modes::generalized_forces`] receives
    /// at every evaluation, in that order: every solution tabulates their Gauss weights.
    pub panels: Vec<(f64, f64)>,
}

impl BasisTables {
    /// The tables from the basis at the quadrature nodes (`at_nodes`, node-major
    /// `[q * n_basis + j]`, with the quadrature `weights_m`) and at the `grid_intervals + 1`
    /// grid points (`grid_by_basis`, basis-major and flat as kept, [`BasisTables::grid_of`]);
    /// no tabulated stations.
    pub fn new(
        n_basis: usize,
        length_m: f64,
        weights_m: Vec<f64>,
        at_nodes: &[ShapeDerivs],
        grid_intervals: usize,
        grid_by_basis: Vec<f64>,
    ) -> BasisTables {
        debug_assert_eq!(grid_by_basis.len(), 3 * n_basis * (grid_intervals + 1));
        BasisTables {
            n_basis,
            length_m,
            weights_m,
            value_at_nodes: at_nodes.iter().map(|d| d[0]).collect(),
            curvature_at_nodes: at_nodes.iter().map(|d| d[2]).collect(),
            grid_intervals,
            grid_by_basis,
            stations_m: Vec::new(),
            panels: Vec::new(),
        }
    }

    /// Value, slope and curvature of basis function `j` on the grid, flat (3 per point).
    fn grid_of(&self, j: usize) -> &[f64] {
        let len = 3 * (self.grid_intervals + 1);
        &self.grid_by_basis[j * len..(j + 1) * len]
    }
}

/// Retained flexible modes of one eigen-solution, normalised to a nose deflection of +1 and
/// tracked against the previous solution.
///
/// Sign: an untracked solution has phi_i(0) = +1. A tracked solution keeps |phi_i(0)| = 1 but
/// takes the sign that correlates positively (mass-weighted) with the previous mode, so the
/// modal coordinate never flips; phi_i(0) = -1 then means the nose amplitude of that mode
/// passed through zero since the first solution (possible only for modes localised away from
/// the nose, not for the vehicle's global bending modes).
///
/// Modal equation for the equations of motion (Bolender 2009, eq. 6, proportional damping):
/// eta_i'' = -2 zeta_i omega_i eta_i' - omega_i^2 eta_i + N_i / M_i, where eta_i (m) is the nose
/// deflection of mode i (+ down), M_i the generalized mass (kg per m of span) and N_i the
/// generalized force (N per m of span, [`Modes::generalized_forces`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Modes {
    length_m: f64,
    n_basis: usize,
    omega_rad_s: Vec<f64>,
    zeta: Vec<f64>,
    generalized_mass_kg_per_m: Vec<f64>,
    /// Basis coefficients, mode-major `[i * n_basis + j]`, scaled so phi_i(0) = 1.
    coefficients: Vec<f64>,
    /// Squared mass-weighted correlation (MAC) of each mode with the mode of the previous
    /// solution it was matched to (1 when untracked).
    tracking_mac: Vec<f64>,
    grid_intervals: usize,
    grid_step_m: f64,
    /// Shape value, slope (1/m) and curvature (1/m^2) on the grid, mode-major
    /// `[i * (grid_intervals + 1) + k]`.
    grid: Vec<ShapeDerivs>,
    /// The tabulated stations of [`BasisTables::stations_m`] (sorted) and the grid
    /// interpolation of shape and slope there, station-major `[k * modes + i]`: the same numbers
    /// the interpolation gives at those stations (to the bit), looked up instead of recomputed.
    stations_m: Vec<f64>,
    at_stations: Vec<[f64; 2]>,
    /// The panels of [`BasisTables::panels`] and each one's Gauss weight on each mode
    /// ([`Modes::panel_weight`]), panel-major `[p * modes + i]`: the same numbers to the bit.
    panels: Vec<(f64, f64)>,
    panel_weights: Vec<f64>,
}

/// Smallest |phi_i(0)| sqrt(total mass) accepted for the nose normalisation (a mode with a
/// node at the nose cannot be normalised there).
const MIN_NOSE_AMPLITUDE: f64 = 1e-6;
/// Eigenvalues below this fraction of the largest count as rigid-body (zero) modes.
const RIGID_EIGENVALUE_FRACTION: f64 = 1e-10;

/// Scratch of the eigen-solution, sized at the first solution and reused, so that a re-solution
/// inside `fmi2DoStep` allocates nothing. Contents between solutions are meaningless.
#[derive(Debug, Clone, Default)]
pub struct ModeWork {
    /// Line mass (kg/m^2) and bending stiffness (N m^2 per m of span) at the quadrature nodes.
    pub(crate) mass_q: Vec<f64>,
    pub(crate) ei_q: Vec<f64>,
    /// Mass and stiffness matrices, the Cholesky factor of the mass, the standard-form matrix
    /// and its eigenvectors (n_basis^2 each, row-major), the eigenvalues and a column (n_basis).
    m: Vec<f64>,
    k: Vec<f64>,
    l: Vec<f64>,
    a: Vec<f64>,
    v: Vec<f64>,
    lambda: Vec<f64>,
    column: Vec<f64>,
    /// Basis indices by increasing eigenvalue.
    order: Vec<usize>,
    /// Flexible candidates: coefficients (mode-major), frequency, generalized mass, whether
    /// the nose moves, and M c.
    cand_coef: Vec<f64>,
    cand_omega: Vec<f64>,
    cand_mass: Vec<f64>,
    cand_nose: Vec<bool>,
    cand_mc: Vec<f64>,
    /// The matching table (MAC, previous mode, candidate, sign) and its result.
    table: Vec<(f64, usize, usize, f64)>,
    used: Vec<bool>,
    matched: Vec<usize>,
    mac: Vec<f64>,
    sign: Vec<f64>,
}

/// Resizes `v` to `n` entries of `fill` (allocates only when it grows beyond its capacity).
fn sized<T: Clone>(v: &mut Vec<T>, n: usize, fill: T) -> &mut [T] {
    v.clear();
    v.resize(n, fill);
    v
}

/// Solves the generalized eigenproblem K x = omega^2 M x for the line mass and bending
/// stiffness in `work.mass_q` and `work.ei_q` (at the quadrature nodes); keeps `retained`
/// flexible modes in `modes`, ordered by frequency or, with `track`, matched to the modes
/// `modes` held before. On an error `modes` is unchanged.
pub(crate) fn solve_into(
    tables: &BasisTables,
    retained: usize,
    zeta: f64,
    track: bool,
    modes: &mut Modes,
    w: &mut ModeWork,
) -> ModelResult<()> {
    let nb = tables.n_basis;
    assemble(tables, w);
    sized(&mut w.l, nb * nb, 0.0);
    eigen::cholesky(&w.m, nb, &mut w.l)?;
    sized(&mut w.a, nb * nb, 0.0);
    sized(&mut w.column, nb, 0.0);
    eigen::congruence(&w.l, &w.k, nb, &mut w.a, &mut w.column);
    sized(&mut w.lambda, nb, 0.0);
    sized(&mut w.v, nb * nb, 0.0);
    eigen::symmetric_eigen(&mut w.a, nb, &mut w.lambda, &mut w.v)?;
    w.order.clear();
    w.order.extend(0..nb);
    let lambda = &w.lambda;
    w.order
        .sort_unstable_by(|&i, &j| lambda[i].total_cmp(&lambda[j]).then(i.cmp(&j)));
    let lambda_max = w.order.last().map_or(0.0, |&i| lambda[i]);
    let n_flex = nb.saturating_sub(RIGID_SHAPES);
    if let Some(&first) = w.order.get(RIGID_SHAPES) {
        let stiff = lambda[first] > RIGID_EIGENVALUE_FRACTION * lambda_max;
        if !stiff {
            return Err(ModelError::NoConvergence(
                "structure: more than two zero-frequency modes (no bending stiffness?)".into(),
            ));
        }
    }
    if retained > n_flex {
        return Err(ModelError::Config(format!(
            "structure: {retained} retained modes but only {n_flex} flexible basis functions"
        )));
    }
    let total_mass: f64 = w
        .mass_q
        .iter()
        .zip(&tables.weights_m)
        .map(|(m, w)| m * w)
        .sum();
    // Candidate modes: coefficients with c^T M c = 1, then rescaled to phi(0) = 1 where the
    // nose moves (a mode with a node at the nose is an error only if it is retained).
    sized(&mut w.cand_coef, n_flex * nb, 0.0);
    sized(&mut w.cand_omega, n_flex, 0.0);
    sized(&mut w.cand_mass, n_flex, 0.0);
    sized(&mut w.cand_nose, n_flex, false);
    for (c, &idx) in w.order[RIGID_SHAPES.min(nb)..].iter().enumerate() {
        let coef = &mut w.cand_coef[c * nb..(c + 1) * nb];
        for (j, cj) in coef.iter_mut().enumerate() {
            *cj = w.v[j * nb + idx];
        }
        eigen::solve_lower_transposed(&w.l, nb, coef);
        let nose: f64 = (0..nb).map(|j| coef[j] * tables.grid_of(j)[0]).sum();
        let nose_moves = nose.abs() * total_mass.sqrt() > MIN_NOSE_AMPLITUDE;
        let scale = if nose_moves { nose } else { 1.0 };
        coef.iter_mut().for_each(|cj| *cj /= scale);
        w.cand_omega[c] = w.lambda[idx].max(0.0).sqrt();
        w.cand_mass[c] = 1.0 / (scale * scale);
        w.cand_nose[c] = nose_moves;
    }
    sized(&mut w.matched, retained, usize::MAX);
    sized(&mut w.mac, retained, 1.0);
    sized(&mut w.sign, retained, 1.0);
    // The tracking buffers are sized (with lengths, which a clone keeps) even for an untracked
    // solution (the first, at initialization), so that the tracked re-solutions in doStep do
    // not allocate.
    sized(&mut w.cand_mc, n_flex * nb, 0.0);
    sized(&mut w.table, retained * n_flex, (0.0, 0, 0, 0.0));
    sized(&mut w.used, n_flex, false);
    if track {
        track_previous(modes, retained, tables.length_m, n_flex, w)?;
    } else {
        w.matched.iter_mut().enumerate().for_each(|(i, c)| *c = i);
    }
    if let Some(&c) = w.matched.iter().find(|&&c| c < n_flex && !w.cand_nose[c]) {
        return Err(ModelError::NoConvergence(format!(
            "structure: mode at {:.3} rad/s has a node at the nose and cannot be normalised",
            w.cand_omega[c]
        )));
    }
    build(tables, w, zeta, modes);
    Ok(())
}

/// Mass and stiffness matrices (Bolender 2009, eqs. 26-27) by the composite quadrature, into
/// `w.m` and `w.k`: node by node, each row's upper triangle gains a contiguous run (the sums
/// over the nodes in node order, as every entry always had them). The rigid shapes have no
/// curvature (exact zeros in the tables), so their rows and columns of the stiffness stay zero
/// and are not summed.
fn assemble(tables: &BasisTables, w: &mut ModeWork) {
    let nb = tables.n_basis;
    let m = sized(&mut w.m, nb * nb, 0.0);
    let k = sized(&mut w.k, nb * nb, 0.0);
    if nb == 0 {
        return;
    }
    let (values, curvatures) = (&tables.value_at_nodes, &tables.curvature_at_nodes);
    let nq = tables.weights_m.len().min(w.mass_q.len()).min(w.ei_q.len());
    let node = |q: usize| {
        let wq = tables.weights_m[q];
        let (phi, curv) = (
            &values[q * nb..(q + 1) * nb],
            &curvatures[q * nb..(q + 1) * nb],
        );
        ((wq * w.mass_q[q], phi), (wq * w.ei_q[q], curv))
    };
    let flexible = RIGID_SHAPES.min(nb);
    let mut q = 0;
    while q + NODES_PER_PASS <= nq {
        let nodes: [_; NODES_PER_PASS] = std::array::from_fn(|k| node(q + k));
        add_outer_upper(m, nodes.map(|n| n.0), 0);
        add_outer_upper(k, nodes.map(|n| n.1), flexible);
        q += NODES_PER_PASS;
    }
    for q in q..nq {
        let (mass, stiffness) = node(q);
        add_outer_upper(m, [mass], 0);
        add_outer_upper(k, [stiffness], flexible);
    }
    for i in 0..nb {
        for j in 0..i {
            m[i * nb + j] = m[j * nb + i];
            k[i * nb + j] = k[j * nb + i];
        }
    }
}

/// Quadrature nodes whose terms [`assemble`] adds in one pass over the matrices.
const NODES_PER_PASS: usize = 12;

/// The upper triangle of the row-major n x n `m` (n = the length of each `u`), from row
/// `first` on, gains `(w u_i) u_j` (j >= i) of each node `(w, u)` in turn: the sums of the
/// nodes one at a time in the same order, with one pass over the rows for all of them.
#[inline(never)]
fn add_outer_upper<const K: usize>(m: &mut [f64], nodes: [(f64, &[f64]); K], first: usize) {
    let n = nodes.first().map_or(0, |(_, u)| u.len());
    if nodes.iter().any(|(_, u)| u.len() != n) || m.len() < n * n {
        return;
    }
    for i in first..n {
        // row i from its diagonal on gains sum_k (w_k u_k,i) u_k,j
        let terms: [(f64, &[f64]); K] =
            std::array::from_fn(|k| (nodes[k].0 * nodes[k].1[i], &nodes[k].1[i..]));
        combine_into(&mut m[i * n + i..(i + 1) * n], terms);
    }
}

/// Basis functions whose grids [`build`] adds in one pass over a mode's grid.
const BASIS_PER_PASS: usize = 12;

/// `y += a_1 x_1 + a_2 x_2 + ...` entry by entry, the terms added one after another (over the
/// shortest of the slices). Not inlined: as a function of its own the slices cannot overlap,
/// and the loop vectorizes.
#[inline(never)]
fn add_combination<const K: usize>(y: &mut [f64], terms: [(f64, &[f64]); K]) {
    combine_into(y, terms);
}

/// The loop of [`add_combination`], inlined into callers that are themselves out of line.
#[inline(always)]
fn combine_into<const K: usize>(y: &mut [f64], terms: [(f64, &[f64]); K]) {
    let n = terms.iter().fold(y.len(), |n, (_, x)| n.min(x.len()));
    let x: [&[f64]; K] = std::array::from_fn(|k| &terms[k].1[..n]);
    for (e, ye) in y[..n].iter_mut().enumerate() {
        let mut s = *ye;
        for k in 0..K {
            s += terms[k].0 * x[k][e];
        }
        *ye = s;
    }
}

/// (M a) . b for the row-major symmetric `m` (n x n).
fn m_dot(m: &[f64], n: usize, a: &[f64], b: &[f64]) -> f64 {
    (0..n)
        .map(|i| b[i] * (0..n).map(|j| m[i * n + j] * a[j]).sum::<f64>())
        .sum()
}

/// For each previous mode (`prev`), the candidate with the largest mass-weighted MAC (greedy
/// on the largest remaining MAC, each candidate used once), with the sign that keeps the
/// mass-weighted inner product with the previous mode positive: into `w.matched`, `w.mac`,
/// `w.sign`.
fn track_previous(
    prev: &Modes,
    retained: usize,
    length_m: f64,
    n_cand: usize,
    w: &mut ModeWork,
) -> ModelResult<()> {
    let nb = w.lambda.len();
    let same_length = (prev.length_m - length_m).abs() <= 1e-12 * length_m;
    if prev.n_basis != nb || prev.count() != retained || !same_length {
        return Err(ModelError::InvalidInput(format!(
            "structure: previous modes ({} modes, {} basis functions) do not belong to this              structure ({retained} modes, {nb} basis functions)",
            prev.count(),
            prev.n_basis
        )));
    }
    let mc = sized(&mut w.cand_mc, n_cand * nb, 0.0);
    for c in 0..n_cand {
        let coef = &w.cand_coef[c * nb..(c + 1) * nb];
        for i in 0..nb {
            mc[c * nb + i] = (0..nb).map(|j| w.m[i * nb + j] * coef[j]).sum();
        }
    }
    let table = sized(&mut w.table, retained * n_cand, (0.0, 0, 0, 0.0));
    for p in 0..retained {
        let pc = &prev.coefficients[p * nb..(p + 1) * nb];
        let pmp = m_dot(&w.m, nb, pc, pc);
        for c in 0..n_cand {
            let mcand = &w.cand_mc[c * nb..(c + 1) * nb];
            let cross: f64 = pc.iter().zip(mcand).map(|(a, b)| a * b).sum();
            let cand = &w.cand_coef[c * nb..(c + 1) * nb];
            let cmc: f64 = cand.iter().zip(mcand).map(|(a, b)| a * b).sum();
            let sign = if cross < 0.0 { -1.0 } else { 1.0 };
            table[p * n_cand + c] = (cross * cross / (pmp * cmc), p, c, sign);
        }
    }
    // Largest MAC first; ties in table order (previous mode, then candidate).
    w.table
        .sort_unstable_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    sized(&mut w.mac, retained, 0.0);
    sized(&mut w.used, n_cand, false);
    for &(mac, p, c, sign) in &w.table {
        if w.matched[p] == usize::MAX && !w.used[c] {
            w.matched[p] = c;
            w.mac[p] = mac;
            w.sign[p] = sign;
            w.used[c] = true;
        }
    }
    Ok(())
}

/// Writes the matched candidates of `w` into `modes` (reusing its buffers).
fn build(tables: &BasisTables, w: &ModeWork, zeta: f64, modes: &mut Modes) {
    let nb = tables.n_basis;
    let n_cand = w.cand_omega.len();
    modes.omega_rad_s.clear();
    modes.generalized_mass_kg_per_m.clear();
    modes.coefficients.clear();
    modes.grid.clear();
    modes.tracking_mac.clear();
    for ((&c, &sign), &mac) in w.matched.iter().zip(&w.sign).zip(&w.mac) {
        if c >= n_cand {
            continue;
        }
        let coef = &w.cand_coef[c * nb..(c + 1) * nb];
        modes.omega_rad_s.push(w.cand_omega[c]);
        modes.generalized_mass_kg_per_m.push(w.cand_mass[c]);
        let start = modes.coefficients.len();
        modes.coefficients.extend(coef.iter().map(|cj| cj * sign));
        let signed = &modes.coefficients[start..];
        modes.tracking_mac.push(mac);
        // the mode's grid: sum_j c_j (basis j on the grid), in the order of j at every point
        let start = modes.grid.len();
        modes
            .grid
            .resize(start + tables.grid_intervals + 1, [0.0; 3]);
        let grid = modes.grid[start..].as_flattened_mut();
        let mut j = 0;
        while j + BASIS_PER_PASS <= signed.len() {
            let terms: [_; BASIS_PER_PASS] =
                std::array::from_fn(|k| (signed[j + k], tables.grid_of(j + k)));
            add_combination(grid, terms);
            j += BASIS_PER_PASS;
        }
        for (j, &cj) in signed.iter().enumerate().skip(j) {
            add_combination(grid, [(cj, tables.grid_of(j))]);
        }
    }
    modes.length_m = tables.length_m;
    modes.n_basis = nb;
    modes.zeta.clear();
    modes.zeta.resize(modes.omega_rad_s.len(), zeta);
    modes.grid_intervals = tables.grid_intervals;
    modes.grid_step_m = tables.length_m / tables.grid_intervals as f64;
    modes.stations_m.clone_from(&tables.stations_m);
    modes.panels.clone_from(&tables.panels);
    modes.tabulate();
}

/// `out += sum_p f_p w_p` over the panel loads `panels` (their forces f_p), with `w_p` the
/// `out.len()` weights of panel p in `weights`, for `N` modes (`N = 0`: any number).
fn add_weighted<const N: usize>(out: &mut [f64], panels: &[(f64, f64, f64)], weights: &[f64]) {
    let n = if N == 0 { out.len() } else { N };
    for (&(_, _, f), w) in panels.iter().zip(weights.chunks_exact(n)) {
        for (o, w) in out[..n].iter_mut().zip(&w[..n]) {
            *o += f * w;
        }
    }
}

/// The two Gauss-Legendre points (+-1/sqrt(3) of the half-length) of the interval of length
/// `len` about `centre` (m), at which [`Modes::generalized_forces`] integrates a panel's load.
pub(super) fn gauss_stations(centre: f64, len: f64) -> [f64; 2] {
    let offset = 0.5 / 3f64.sqrt();
    [centre - offset * len, centre + offset * len]
}

#[cfg(test)]
impl Modes {
    /// The same modes in the order `order` (test helper).
    pub(crate) fn permuted(&self, order: &[usize]) -> Modes {
        let nb = self.n_basis;
        let n_pts = self.grid_intervals + 1;
        let pick = |v: &[f64]| order.iter().map(|&i| v[i]).collect::<Vec<_>>();
        let mut out = self.clone();
        out.omega_rad_s = pick(&self.omega_rad_s);
        out.zeta = pick(&self.zeta);
        out.generalized_mass_kg_per_m = pick(&self.generalized_mass_kg_per_m);
        out.tracking_mac = pick(&self.tracking_mac);
        out.coefficients = order
            .iter()
            .flat_map(|&i| self.coefficients[i * nb..(i + 1) * nb].to_vec())
            .collect();
        out.grid = order
            .iter()
            .flat_map(|&i| self.grid[i * n_pts..(i + 1) * n_pts].to_vec())
            .collect();
        out.tabulate();
        out
    }

    /// Replaces modes `a` and `b` by the rotation of their mass-normalised shapes by `theta`
    /// (rad) in their plane, as the shapes of two modes rotate when their frequencies approach
    /// (test helper; only the coefficients used by tracking are changed).
    pub(crate) fn rotated_pair(&self, a: usize, b: usize, theta: f64) -> Modes {
        let nb = self.n_basis;
        let mut out = self.clone();
        let (sa, sb) = (
            self.generalized_mass_kg_per_m[a].sqrt(),
            self.generalized_mass_kg_per_m[b].sqrt(),
        );
        let (sn, cs) = theta.sin_cos();
        for j in 0..nb {
            let (ca, cb) = (
                self.coefficients[a * nb + j] / sa,
                self.coefficients[b * nb + j] / sb,
            );
            out.coefficients[a * nb + j] = cs * ca + sn * cb;
            out.coefficients[b * nb + j] = -sn * ca + cs * cb;
        }
        out
    }
}
