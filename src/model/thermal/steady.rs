//! The wall in steady conduction: at each station, the node temperatures that carry one heat
//! flux `q` from the outer face, where it balances the convective heating and the radiation
//! (`q = q_conv(T_w) - eps sigma (T_w^4 - T_sink^4)`), through every layer to an inner face held
//! at a given temperature. The profile is that of the finite-volume scheme itself (the face
//! fluxes of [`super::conduction`], with `k(T)` at the nodes), so in it every face carries the
//! same flux to round-off and the scheme moves no node but the innermost (whose inner face it
//! insulates): the quasi-steady outer wall of a vehicle in cruise, over a structure that has not
//! yet heated. With constant conductivities it is the series-resistance solution
//! `q = (T_w - T_in) / sum(d_i / k_i)`.

use super::material::{LinearPiece, Material};
use super::{SurfaceHeating, Thermal, ThermalState};
use crate::model::error::{ModelError, ModelResult};

/// Iterations of the surface temperature (secant, safeguarded by a bracket), and its
/// tolerance (K).
const SURFACE_ITERATIONS: usize = 200;
const SURFACE_TOL_K: f64 = 1e-9;

impl Thermal {
    /// Sets station `i` of `state` to the steady profile under `heating` with the inner face at
    /// `t_inner_k` (K), and returns the surface temperature (K). The station's energy
    /// accumulators are left as they are.
    ///
    /// Errors: a non-finite heating, a profile that leaves `(0, max_wall_temperature_k]`.
    pub fn set_steady_station(
        &self,
        state: &mut ThermalState,
        i: usize,
        heating: &dyn SurfaceHeating,
        t_inner_k: f64,
    ) -> ModelResult<f64> {
        if !(t_inner_k.is_finite() && t_inner_k > 0.0) {
            return Err(ModelError::InvalidInput(format!(
                "thermal: inner-face temperature {t_inner_k} K must be finite and > 0"
            )));
        }
        let n = self.nodes_per_station();
        let b = self.block_len();
        let mut temps = std::mem::take(&mut state.scratch);
        temps.resize(temps.len().max(n), 0.0);
        let guess = (
            state.data[i * b],
            state.data[(i * b + 1).min(i * b + n - 1)],
        );
        let r = self.solve_steady(i, heating, t_inner_k, guess, &mut temps[..n]);
        if r.is_ok() {
            state.data[i * b..i * b + n].copy_from_slice(&temps[..n]);
        }
        state.scratch = temps;
        self.refresh_means(state);
        let t_w = r?;
        self.check_range(i, self.wall_temperatures_k(state, i)?)?;
        Ok(t_w)
    }

    /// The surface temperature of the steady profile at station `i` and the profile in `temps`.
    /// The unknown is the flux `q`: marching outward from the inner face at `T_in` gives the
    /// surface temperature `T_w(q)` that drives it through the wall (increasing in `q`) and its
    /// derivative, and the balance `g(q) = q_net(T_w(q)) - q` falls monotonically, from
    /// `q_net(T_in)` at `q = 0` to below zero at `q = q_net(T_in)`; Newton's method
    /// (`g' = q_net'(T_w) T_w'(q) - 1`, the heating's derivative differenced) from the flux of the
    /// wall as it stands (`guess` its surface and next node), in a bracket that every evaluation
    /// narrows (a step outside it is replaced by the bracket's midpoint).
    fn solve_steady(
        &self,
        i: usize,
        heating: &dyn SurfaceHeating,
        t_inner_k: f64,
        guess: (f64, f64),
        temps: &mut [f64],
    ) -> ModelResult<f64> {
        let t_max = self.params.max_wall_temperature_k;
        if self.net_flux_at(i, t_max, heating)? > 0.0 {
            return Err(ModelError::Envelope(format!(
                "thermal station {i}: no steady wall: the heating exceeds what the surface \
                 radiates at the wall's limit of {t_max} K"
            )));
        }
        let q_in = self.net_flux_at(i, t_inner_k, heating)?;
        if q_in == 0.0 {
            return Ok(self.march_out(t_inner_k, 0.0, temps).0);
        }
        // the root lies between 0 and q_in, of either sign
        let (mut lo, mut hi) = (q_in.min(0.0), q_in.max(0.0));
        // the flux the wall as it stands carries through its outer face (its surface at
        // guess.0 and the next node at guess.1), when it lies in the bracket
        let (t0, t1) = guess;
        let g01 = self.outer_face_conductance(t0, t1);
        let q_guess = g01 * (t0 - t1);
        // else the linearised balance about T_in: q_in = q + H R q with the wall's resistance
        // R at T_in and the surface's loss coefficient H = -dq_net/dT there
        let mut q = if q_guess > lo && q_guess < hi {
            q_guess
        } else {
            let dt = 1e-3 * t_inner_k;
            let h = -(self.net_flux_at(i, t_inner_k + dt, heating)? - q_in) / dt;
            let r = self.resistance_at(t_inner_k);
            let linear = q_in / (1.0 + (h * r).max(0.0));
            if linear > lo && linear < hi {
                linear
            } else {
                0.5 * (lo + hi)
            }
        };
        let q_tol = SURFACE_TOL_K * g01.max(1e-3);
        let mut t_w = t_inner_k;
        for _ in 0..SURFACE_ITERATIONS {
            let (t, dtw_dq) = self.march_out(t_inner_k, q, temps);
            t_w = t;
            // (a surface beyond the wall's range is read at its end: q_net is monotonic, so
            // the balance keeps its sign and the search moves back into the range)
            let t_read = t_w.clamp(1.0, t_max);
            let q_net = self.net_flux_at(i, t_read, heating)?;
            let g = q_net - q;
            if g > 0.0 {
                lo = q;
            } else {
                hi = q;
            }
            if g.abs() <= q_tol || hi - lo <= q_tol {
                return Ok(t_w);
            }
            // (read at the range's end, the balance's slope in q is -1)
            let slope = if t_read == t_w {
                let dt = 1e-6 * t_read;
                let dq_net_dt = (q_net - self.net_flux_at(i, t_read - dt, heating)?) / dt;
                dq_net_dt * dtw_dq - 1.0
            } else {
                -1.0
            };
            let newton = q - g / slope;
            let next = if slope < 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (next - q).abs() <= q_tol {
                return Ok(self.march_out(t_inner_k, next, temps).0);
            }
            q = next;
        }
        Err(ModelError::NoConvergence(format!(
            "thermal station {i}: the steady wall did not converge (last surface {t_w} K, flux \
             {lo} to {hi} W/m2)"
        )))
    }

    /// The wall's resistance (m^2 K/W) from the surface node to the inner face with every node
    /// at `t_k`.
    fn resistance_at(&self, t_k: f64) -> f64 {
        let layup = self.layup();
        layup
            .cells()
            .iter()
            .map(|c| (c.d_out_m + c.d_in_m) / layup.material_of(c).k_w_m_k(t_k))
            .sum()
    }

    /// The conductance (W/(m^2 K)) of the face between the surface node at `t0` and the next at
    /// `t1`, as the scheme computes it.
    fn outer_face_conductance(&self, t0: f64, t1: f64) -> f64 {
        let cells = self.layup().cells();
        match (cells.first(), cells.get(1)) {
            (Some(a), Some(b)) => {
                let (ka, kb) = (
                    self.layup().material_of(a).k_w_m_k(t0),
                    self.layup().material_of(b).k_w_m_k(t1),
                );
                super::conduction::face_conductance(a, ka, b, kb)
            }
            _ => 0.0,
        }
    }

    /// Net flux into the outer face (W/m^2) at the surface temperature `t_w`.
    fn net_flux_at(&self, i: usize, t_w: f64, heating: &dyn SurfaceHeating) -> ModelResult<f64> {
        let q = heating.convective_flux_w_m2(i, t_w) - self.radiated_flux_w_m2(t_w);
        if q.is_finite() {
            Ok(q)
        } else {
            Err(ModelError::InvalidInput(format!(
                "thermal station {i}: convective flux not finite at {t_w} K"
            )))
        }
    }

    /// The surface temperature (K) at which the convective heating balances the radiation
    /// alone (an insulating wall), by bisection from `t_start_k`.
    pub fn radiative_equilibrium_k(
        &self,
        i: usize,
        heating: &dyn SurfaceHeating,
        t_start_k: f64,
    ) -> ModelResult<f64> {
        let t_max = self.params.max_wall_temperature_k;
        let (mut lo, mut hi) = (f64::MIN_POSITIVE, t_max);
        let q0 = self.net_flux_at(i, t_start_k, heating)?;
        if q0 > 0.0 {
            lo = t_start_k;
        } else {
            hi = t_start_k;
        }
        if self.net_flux_at(i, hi, heating)? > 0.0 {
            return Err(ModelError::Envelope(format!(
                "thermal station {i}: the heating exceeds what the wall radiates at its limit \
                 {t_max} K"
            )));
        }
        for _ in 0..SURFACE_ITERATIONS {
            let mid = 0.5 * (lo + hi);
            if self.net_flux_at(i, mid, heating)? > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo < SURFACE_TOL_K {
                break;
            }
        }
        Ok(0.5 * (lo + hi))
    }

    /// The node temperatures that carry the flux `q` (W/m^2, inward) from the surface to the
    /// inner face at `t_in_k` (K), marching outward from that face, into `temps`; returns the
    /// surface temperature (K) and its derivative in `q` (m^2 K/W). Each node's temperature
    /// solves `q = (T_a - T_b) / (d_a / k(T_a) + d_b / k(T_b))` for the outer node `T_a` given the
    /// inner `T_b` (and the inner face's half cell for the innermost node): see
    /// [`node_outward`]; its derivative follows from differentiating that equation.
    fn march_out(&self, t_in_k: f64, q: f64, temps: &mut [f64]) -> (f64, f64) {
        let layup = self.layup();
        let cells = layup.cells();
        let n = cells.len();
        // the inner face, then each node from the innermost out: the resistance already known
        // (the inner cell's half, at its temperature) and the outer node's own half, and
        // their derivatives in q
        let (mut t, mut dt) = (t_in_k, 0.0);
        let (mut r_known, mut dr) = (0.0, 0.0);
        for j in (0..n).rev() {
            let c = &cells[j];
            let mat = layup.material_of(c);
            let base = t + q * r_known;
            let dbase = dt + r_known + q * dr;
            let (ta, piece) = node_outward(mat, base, q * c.d_in_m);
            let k = piece.at(ta);
            // (T_a - base) k(T_a) = q d_in, differentiated in q
            dt = (c.d_in_m + dbase * k) / (k + (ta - base) * piece.slope);
            t = ta;
            temps[j] = t;
            r_known = c.d_out_m / k;
            dr = -r_known * piece.slope / k * dt;
        }
        (t, dt)
    }
}

/// Most linear pieces of a conductivity table [`node_outward`] visits before it falls back to
/// the secant method (a node's temperature lies a few pieces from its first guess at most).
const NODE_PIECES: usize = 16;

/// The temperature `T` (K) of a node whose half cell of conductivity `k(T)` (`mat`) carries the
/// flux `q` over the half-thickness `d` (`qd = q d`, W/m) from `T` down to `c` (K):
/// `(T - c) k(T) = qd`. On a linear piece `k = k_c + s (T - c)` of the table this is the
/// quadratic `s w^2 + k_c w - qd = 0` in `w = T - c`, whose root with `k(T) > 0` is
/// `w = 2 qd / (k_c + sqrt(k_c^2 + 4 s qd))`: exact, with no iteration, when it falls in the
/// piece; otherwise the piece that holds it is tried next. A root no piece holds (a
/// conductivity falling so steeply that `(T - c) k(T)` is not monotonic) is found by the
/// secant method on the fixed point `T = c + qd / k(T)`.
/// Returns the temperature and the table's piece that holds it.
fn node_outward(mat: &Material, c: f64, qd: f64) -> (f64, LinearPiece) {
    if qd == 0.0 {
        return (c, mat.conductivity_piece(c));
    }
    let mut guess = c + qd / mat.k_w_m_k(c);
    for _ in 0..NODE_PIECES {
        let p = mat.conductivity_piece(guess);
        let k_c = p.at(c);
        let disc = k_c * k_c + 4.0 * p.slope * qd;
        if !(disc >= 0.0 && k_c.is_finite() && k_c + disc.sqrt() > 0.0) {
            break;
        }
        let t = c + 2.0 * qd / (k_c + disc.sqrt());
        if p.holds(t) {
            return (t, p);
        }
        if !t.is_finite() {
            break;
        }
        guess = t;
    }
    let t = node_outward_secant(mat, c, qd);
    (t, mat.conductivity_piece(t))
}

/// Secant iterations of the fallback in [`node_outward`], and the relative step below which
/// they stop.
const FACE_ITERATIONS: usize = 60;
const FACE_REL_TOL: f64 = 1e-12;

/// [`node_outward`] by the secant method on the fixed point `T = c + qd / k(T)`, from `c`.
fn node_outward_secant(mat: &Material, c: f64, qd: f64) -> f64 {
    let phi = |ta: f64| c + qd / mat.k_w_m_k(ta);
    let (mut t0, mut t1) = (c, phi(c));
    let (mut g0, mut g1) = (t1 - t0, phi(t1) - t1);
    for _ in 0..FACE_ITERATIONS {
        if g1 == 0.0 || (t1 - t0).abs() <= FACE_REL_TOL * t1.abs() || g1 == g0 {
            break;
        }
        let t2 = t1 - g1 * (t1 - t0) / (g1 - g0);
        (t0, g0) = (t1, g1);
        t1 = t2;
        g1 = phi(t1) - t1;
    }
    t1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::thermal::material::PiecewiseLinear;

    /// A conductivity rising, then falling, then flat beyond its table (W/(m K) against K).
    fn material() -> Material {
        let k = PiecewiseLinear::new(&[300.0, 600.0, 900.0, 1500.0], &[0.05, 0.12, 0.1, 0.3], "k")
            .unwrap();
        let cp = PiecewiseLinear::constant(800.0, "cp").unwrap();
        Material::homogenised("test", 100.0, 1.0, k, cp).unwrap()
    }

    /// The node temperature solves its own equation (T - c) k(T) = q d to round-off (analytic:
    /// the equation itself), inside the table, across its pieces and beyond its ends, for heat
    /// flowing either way, and agrees with the secant fallback.
    #[test]
    fn analytic_node_temperature_solves_its_half_cell_flux() {
        const REL_TOL: f64 = 1e-12;
        let mat = material();
        for c in [200.0, 310.0, 650.0, 1400.0, 1800.0] {
            for qd in [-60.0, -5.0, -0.01, 0.0, 0.01, 5.0, 60.0, 400.0] {
                let (t, piece) = node_outward(&mat, c, qd);
                assert!(piece.holds(t) && piece.at(t) == mat.k_w_m_k(t));
                let residual = (t - c) * mat.k_w_m_k(t) - qd;
                assert!(
                    residual.abs() <= REL_TOL * qd.abs().max(1.0) * 10.0,
                    "c {c} qd {qd}: T {t}, residual {residual:e}"
                );
                let secant = node_outward_secant(&mat, c, qd);
                assert!(
                    (t - secant).abs() <= 1e-9 * t.abs(),
                    "c {c} qd {qd}: exact {t}, secant {secant}"
                );
            }
        }
    }

    /// The march's derivative of the surface temperature in the flux equals a central
    /// difference of the march (the default TPS, a flux either way). The step is a millionth of
    /// the flux: the surface is piecewise smooth in q (each node's conductivity table has
    /// corners), and a wider step crosses a corner at 500 W/m^2 (0.4 % off at 1e-4); the
    /// difference's round-off is then about 1e-10 relative.
    #[test]
    fn analytic_march_derivative_matches_its_difference() {
        use crate::model::config::{parse, DEFAULT_VEHICLE_JSON};
        let th = Thermal::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
        let mut temps = vec![0.0; th.nodes_per_station()];
        for q in [-2e3, 5e2, 4e3, 2e4] {
            let (_, d) = th.march_out(300.0, q, &mut temps);
            let h = 1e-6 * f64::abs(q);
            let (tp, _) = th.march_out(300.0, q + h, &mut temps);
            let (tm, _) = th.march_out(300.0, q - h, &mut temps);
            let fd = (tp - tm) / (2.0 * h);
            assert!((d / fd - 1.0).abs() < 1e-6, "q {q}: {d} against {fd}");
        }
    }
}
