//! The modes read along the beam: shapes, slopes and curvatures interpolated on the shape grid
//! (cubic Hermite), the tables of the fixed stations and panels, the generalized forces and
//! modal accelerations, and the elastic deflection the modal coordinates make.

use super::{add_weighted, gauss_stations, Modes};
use crate::model::deformation::{BeamDeformation, BeamPoint};
use crate::model::error::{ModelError, ModelResult};
use std::cell::Cell;

/// Cubic Hermite basis on [0, 1] at t, times the interval length h for the slope terms:
/// value weights (y0, m0, y1, m1) and their derivative with respect to s.
#[inline]
fn hermite(t: f64, h: f64) -> ([f64; 4], [f64; 4]) {
    let t2 = t * t;
    let t3 = t2 * t;
    let v = [
        2.0 * t3 - 3.0 * t2 + 1.0,
        h * (t3 - 2.0 * t2 + t),
        3.0 * t2 - 2.0 * t3,
        h * (t3 - t2),
    ];
    let d = [
        (6.0 * t2 - 6.0 * t) / h,
        3.0 * t2 - 4.0 * t + 1.0,
        (6.0 * t - 6.0 * t2) / h,
        3.0 * t2 - 2.0 * t,
    ];
    (v, d)
}

/// A station located on the shape grid: interval index and the Hermite weights.
#[derive(Debug, Clone, Copy)]
struct Located {
    k: usize,
    w: [f64; 4],
}

impl Modes {
    /// Number of retained modes.
    pub fn count(&self) -> usize {
        self.omega_rad_s.len()
    }

    /// Natural frequencies of all modes (rad/s), in mode order.
    pub fn omegas_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }

    /// Natural frequency of mode `i` (rad/s); NaN if `i >= count()`.
    pub fn omega_rad_s(&self, i: usize) -> f64 {
        self.omega_rad_s.get(i).copied().unwrap_or(f64::NAN)
    }

    /// Damping ratio of mode `i`; NaN if `i >= count()`.
    pub fn zeta(&self, i: usize) -> f64 {
        self.zeta.get(i).copied().unwrap_or(f64::NAN)
    }

    /// Generalized mass M_i = integral m(s) phi_i(s)^2 ds (kg per m of span); NaN if out of range.
    pub fn generalized_mass(&self, i: usize) -> f64 {
        self.generalized_mass_kg_per_m
            .get(i)
            .copied()
            .unwrap_or(f64::NAN)
    }

    /// Squared mass-weighted correlation with the previous mode this one was matched to (1 for
    /// an untracked solution); NaN if out of range.
    pub fn tracking_mac(&self, i: usize) -> f64 {
        self.tracking_mac.get(i).copied().unwrap_or(f64::NAN)
    }

    /// Beam length (m).
    pub fn length_m(&self) -> f64 {
        self.length_m
    }

    /// Fills the station table from the grid (after the grid or the mode order changed).
    pub(super) fn tabulate(&mut self) {
        let mut table = std::mem::take(&mut self.at_stations);
        table.clear();
        for &s in &self.stations_m {
            let (v, _) = self.located(s);
            for i in 0..self.count() {
                table.push([self.interp(i, v.k, &v.w, 0), self.interp(i, v.k, &v.w, 1)]);
            }
        }
        self.at_stations = table;
        let mut weights = std::mem::take(&mut self.panel_weights);
        weights.clear();
        for &(centre, len) in &self.panels {
            let at = self.gauss_points(centre, len);
            weights.extend((0..self.count()).map(|i| self.panel_weight(i, &at, len)));
        }
        self.panel_weights = weights;
    }

    /// The [`gauss_stations`] of the panel of length `len` about `centre` (m), located on the
    /// grid for [`Modes::panel_weight`].
    #[inline]
    fn gauss_points(&self, centre: f64, len: f64) -> [Located; 2] {
        gauss_stations(centre, len).map(|g| self.located(g).0)
    }

    /// The generalized force on mode `i` of a unit line load (N/m) over a panel of length `len`
    /// (m) whose Gauss points are located at `at`: `len/2 (phi_i(g1) + phi_i(g2))` (m),
    /// 2-point Gauss-Legendre.
    #[inline]
    fn panel_weight(&self, i: usize, at: &[Located; 2], len: f64) -> f64 {
        let [a, b] = at;
        0.5 * len * (self.interp(i, a.k, &a.w, 0) + self.interp(i, b.k, &b.w, 0))
    }

    /// The tabulated panel weights, if `panels` are the tabulated panels (same centres and
    /// lengths, same order).
    pub(crate) fn tabulated_panel_weights(&self, panels: &[(f64, f64, f64)]) -> Option<&[f64]> {
        let same = panels.len() == self.panels.len()
            && panels
                .iter()
                .zip(&self.panels)
                .all(|(p, q)| p.0 == q.0 && p.1 == q.1);
        same.then_some(&self.panel_weights)
    }

    /// Shape and slope of every mode at tabulated station `k`.
    #[inline]
    fn tabulated(&self, k: usize) -> &[[f64; 2]] {
        let n = self.count();
        &self.at_stations[k * n..(k + 1) * n]
    }

    /// Index of `s_m` among the tabulated stations (exact match), if it is one. `hint` is where
    /// the previous look-up ended: readers go aft, so the station is usually there or within
    /// the next five (the panels' mid-stations follow one another, with the lip, the hinges
    /// and the engine's stations among them); the hint is moved to the match.
    #[inline]
    fn station(&self, s_m: f64, hint: &Cell<usize>) -> Option<usize> {
        let h = hint.get();
        for (k, s) in self.stations_m.iter().enumerate().skip(h).take(6) {
            if *s == s_m {
                hint.set(k);
                return Some(k);
            }
        }
        self.station_search(s_m, hint)
    }

    /// [`Modes::station`] away from the hint.
    #[cold]
    fn station_search(&self, s_m: f64, hint: &Cell<usize>) -> Option<usize> {
        // the table is sorted and finite: the first station not below s_m is the only candidate
        let k = self.stations_m.partition_point(|s| *s < s_m);
        let found = (self.stations_m.get(k) == Some(&s_m)).then_some(k);
        if let Some(k) = found {
            hint.set(k);
        }
        found
    }

    /// Grid interval and local coordinate t in [0, 1] of `s_m` (clamped to [0, L]).
    #[inline]
    fn locate(&self, s_m: f64) -> (usize, f64) {
        // NaN stays NaN (and gives NaN shapes); `as usize` maps it to interval 0.
        let u = s_m.clamp(0.0, self.length_m) / self.grid_step_m;
        let k = (u as usize).min(self.grid_intervals.saturating_sub(1));
        (k, u - k as f64)
    }

    #[inline]
    fn interp(&self, i: usize, k: usize, w: &[f64; 4], field: usize) -> f64 {
        let base = i * (self.grid_intervals + 1) + k;
        match (self.grid.get(base), self.grid.get(base + 1)) {
            (Some(a), Some(b)) => {
                w[0] * a[field] + w[1] * a[field + 1] + w[2] * b[field] + w[3] * b[field + 1]
            }
            _ => f64::NAN,
        }
    }

    fn located(&self, s_m: f64) -> (Located, Located) {
        let (k, t) = self.locate(s_m);
        let (v, d) = hermite(t, self.grid_step_m);
        (Located { k, w: v }, Located { k, w: d })
    }

    /// Mode shape phi_i at station `s_m` (dimensionless, phi_i(0) = +-1, + down); NaN if `i` is
    /// out of range. Cubic Hermite interpolation of value and slope on the shape grid.
    pub fn shape(&self, i: usize, s_m: f64) -> f64 {
        if i >= self.count() {
            return f64::NAN;
        }
        let (v, _) = self.located(s_m);
        self.interp(i, v.k, &v.w, 0)
    }

    /// Slope dphi_i/ds at station `s_m` (1/m); NaN if `i` is out of range. Cubic Hermite
    /// interpolation of slope and curvature on the shape grid.
    pub fn slope(&self, i: usize, s_m: f64) -> f64 {
        if i >= self.count() {
            return f64::NAN;
        }
        let (v, _) = self.located(s_m);
        self.interp(i, v.k, &v.w, 1)
    }

    /// Curvature d2phi_i/ds2 at station `s_m` (1/m^2), from the derivative of the slope
    /// interpolant; NaN if `i` is out of range.
    pub fn curvature(&self, i: usize, s_m: f64) -> f64 {
        if i >= self.count() {
            return f64::NAN;
        }
        let (_, d) = self.located(s_m);
        self.interp(i, d.k, &d.w, 1)
    }

    /// Generalized forces N_i = integral f(s) phi_i(s) ds + sum_j F_j phi_i(s_j) (Bolender 2009
    /// eq. 7), N per m of span, into `out` (length `count()`).
    ///
    /// `panels`: (centre station m, length m, transverse force per length N/m^2 per m of span,
    /// + down), each integrated by 2-point Gauss-Legendre over [centre - len/2, centre + len/2].
    ///
    /// `points`: (station m, force N per m of span, + down).
    pub fn generalized_forces(
        &self,
        panels: &[(f64, f64, f64)],
        points: &[(f64, f64)],
        out: &mut [f64],
    ) -> ModelResult<()> {
        if out.len() != self.count() {
            return Err(ModelError::InvalidInput(format!(
                "generalized forces: output has {} entries for {} modes",
                out.len(),
                self.count()
            )));
        }
        out.iter_mut().for_each(|o| *o = 0.0);
        let n = out.len();
        match self.tabulated_panel_weights(panels) {
            // the mode count as a constant where it is small, so that the sums unroll
            Some(weights) => match n {
                1 => add_weighted::<1>(out, panels, weights),
                2 => add_weighted::<2>(out, panels, weights),
                3 => add_weighted::<3>(out, panels, weights),
                4 => add_weighted::<4>(out, panels, weights),
                _ => add_weighted::<0>(out, panels, weights),
            },
            None => {
                for &(centre, len, f) in panels {
                    let at = self.gauss_points(centre, len);
                    for (i, o) in out.iter_mut().enumerate() {
                        *o += f * self.panel_weight(i, &at, len);
                    }
                }
            }
        }
        let hint = Cell::new(0);
        // a point without force adds nothing (a vehicle without a canard has one at station 0)
        for &(s, force) in points.iter().filter(|p| p.1 != 0.0) {
            self.accumulate(s, force, out, &hint);
        }
        Ok(())
    }

    #[inline]
    fn accumulate(&self, s_m: f64, weight: f64, out: &mut [f64], hint: &Cell<usize>) {
        match self.station(s_m, hint) {
            Some(k) => {
                for (o, t) in out.iter_mut().zip(self.tabulated(k)) {
                    *o += weight * t[0];
                }
            }
            None => {
                let (v, _) = self.located(s_m);
                for (i, o) in out.iter_mut().enumerate() {
                    *o += weight * self.interp(i, v.k, &v.w, 0);
                }
            }
        }
    }

    /// Modal accelerations eta_i'' = -2 zeta_i omega_i eta_i' - omega_i^2 eta_i + N_i / M_i
    /// (m/s^2) into `out`; all slices of length `count()`.
    pub fn modal_accelerations(
        &self,
        eta: &[f64],
        eta_dot: &[f64],
        forces: &[f64],
        out: &mut [f64],
    ) -> ModelResult<()> {
        let n = self.count();
        if eta.len() != n || eta_dot.len() != n || forces.len() != n || out.len() != n {
            return Err(ModelError::InvalidInput(format!(
                "modal accelerations: slices of length {}, {}, {}, {} for {n} modes",
                eta.len(),
                eta_dot.len(),
                forces.len(),
                out.len()
            )));
        }
        for i in 0..n {
            let w = self.omega_rad_s[i];
            out[i] = -2.0 * self.zeta[i] * w * eta_dot[i] - w * w * eta[i]
                + forces[i] / self.generalized_mass_kg_per_m[i];
        }
        Ok(())
    }

    /// Elastic part of the normal acceleration at station `s_m` (m/s^2, + down):
    /// sum_i phi_i(s) eta_i''. An accelerometer there reads the rigid-body acceleration plus
    /// this. Modes beyond the length of `eta_ddot` are ignored.
    pub fn elastic_acceleration(&self, s_m: f64, eta_ddot: &[f64]) -> f64 {
        let (v, _) = self.located(s_m);
        eta_ddot
            .iter()
            .enumerate()
            .take(self.count())
            .map(|(i, a)| a * self.interp(i, v.k, &v.w, 0))
            .sum()
    }
}

/// The elastic deflection of the beam from the modal coordinates: w = sum phi_i eta_i,
/// dw/ds = sum phi_i' eta_i and their rates. Modes beyond the shorter of `eta`, `eta_dot` are
/// ignored.
#[derive(Debug, Clone)]
pub struct ModalDeformation<'a> {
    pub modes: &'a Modes,
    /// Modal coordinates (m, nose deflection of each mode).
    pub eta: &'a [f64],
    /// Their rates (m/s).
    pub eta_dot: &'a [f64],
    /// Where the last look-up in the station table ended (see [`Modes::tabulate`]).
    hint: Cell<usize>,
    /// An identity of `modes`' contents given by their owner ([`ModalDeformation::keyed`]).
    identity: Option<u64>,
}

impl<'a> ModalDeformation<'a> {
    /// The deflection of `modes` with coordinates `eta` (m) and rates `eta_dot` (m/s).
    pub fn new(modes: &'a Modes, eta: &'a [f64], eta_dot: &'a [f64]) -> Self {
        ModalDeformation {
            modes,
            eta,
            eta_dot,
            hint: Cell::new(0),
            identity: None,
        }
    }

    /// [`ModalDeformation::new`] with a key ([`BeamDeformation::key`]): `identity` names the
    /// contents of `modes` (equal identities, equal modes), as their owner keeps it (the slow
    /// state's epoch), and the key adds the coordinates and rates.
    pub fn keyed(modes: &'a Modes, eta: &'a [f64], eta_dot: &'a [f64], identity: u64) -> Self {
        ModalDeformation {
            identity: Some(identity),
            ..ModalDeformation::new(modes, eta, eta_dot)
        }
    }
}

impl ModalDeformation<'_> {
    /// The modal sums at one station from the shape and slope of each retained mode there, in
    /// mode order.
    #[inline(always)]
    fn sum(&self, shapes: impl ExactSizeIterator<Item = [f64; 2]>) -> BeamPoint {
        let n = shapes.len();
        let (eta, eta_dot) = (&self.eta[..n], &self.eta_dot[..n]);
        let mut p = BeamPoint::default();
        for ([phi, dphi], (e, ed)) in shapes.zip(eta.iter().zip(eta_dot)) {
            p.w_m += phi * e;
            p.slope += dphi * e;
            p.w_dot_m_s += phi * ed;
            p.slope_dot += dphi * ed;
        }
        p
    }

    fn retained(&self) -> usize {
        self.modes
            .count()
            .min(self.eta.len())
            .min(self.eta_dot.len())
    }
}

impl BeamDeformation for ModalDeformation<'_> {
    fn at(&self, s_m: f64) -> BeamPoint {
        let (modes, n) = (self.modes, self.retained());
        match modes.station(s_m, &self.hint) {
            Some(k) => self.sum(modes.tabulated(k)[..n].iter().copied()),
            None => {
                let (v, _) = modes.located(s_m);
                self.sum(
                    (0..n).map(|i| [modes.interp(i, v.k, &v.w, 0), modes.interp(i, v.k, &v.w, 1)]),
                )
            }
        }
    }

    /// One walk along the (sorted) station table for stations that go aft, as the
    /// aerodynamics reads them; a station off the table, or behind the walk, takes
    /// [`BeamDeformation::at`]. The same numbers as `at` at each station, to the bit.
    fn at_each(&self, stations_m: &[f64], out: &mut Vec<BeamPoint>) {
        // the retained count as a constant where it is small, so that the modal sums unroll
        match self.retained() {
            1 => self.walk::<1>(stations_m, out),
            2 => self.walk::<2>(stations_m, out),
            3 => self.walk::<3>(stations_m, out),
            4 => self.walk::<4>(stations_m, out),
            _ => self.walk::<0>(stations_m, out),
        }
    }

    /// The modes' identity, the retained count, and the bits of the coordinates and rates the
    /// deflection reads; none without an identity.
    fn key(&self, key: &mut Vec<u64>) -> bool {
        key.clear();
        let Some(identity) = self.identity else {
            return false;
        };
        let n = self.retained();
        key.push(identity);
        key.push(n as u64);
        key.extend(self.eta[..n].iter().map(|e| e.to_bits()));
        key.extend(self.eta_dot[..n].iter().map(|e| e.to_bits()));
        true
    }
}

impl ModalDeformation<'_> {
    /// [`BeamDeformation::at_each`] for `N` retained modes (`N = 0`: any number).
    fn walk<const N: usize>(&self, stations_m: &[f64], out: &mut Vec<BeamPoint>) {
        out.clear();
        let modes = self.modes;
        let n = if N == 0 { self.retained() } else { N };
        let (table, count) = (&modes.stations_m, modes.count());
        let mut k = 0;
        for &s in stations_m {
            // the stations go aft as the aerodynamics reads them: a short walk from the last
            while k < table.len() && table[k] < s {
                k += 1;
            }
            if table.get(k) != Some(&s) {
                out.push(self.at(s));
                continue;
            }
            out.push(self.sum(modes.at_stations[k * count..][..n].iter().copied()));
        }
    }
}
