//! Material properties of the wall layers: density, conductivity and specific heat, the last two
//! piecewise linear in temperature between tabulated points (constant beyond the table ends).
//!
//! The specific enthalpy `e(T) = integral of c_p dT` is integrated exactly (piecewise quadratic) and
//! inverted exactly, so the conduction scheme can advance enthalpy and still report temperatures:
//! that makes the scheme conserve energy to round-off with temperature-dependent `c_p`.

use crate::model::error::{ModelError, ModelResult};

/// A property tabulated against temperature: linear between points, constant beyond the ends.
#[derive(Debug, Clone, PartialEq)]
pub struct PiecewiseLinear {
    t_k: Vec<f64>,
    value: Vec<f64>,
}

impl PiecewiseLinear {
    /// Builds the table from matching temperature (K, strictly increasing) and value arrays. Every
    /// value must be finite and strictly positive. `what` names the property in error messages.
    pub fn new(t_k: &[f64], value: &[f64], what: &str) -> ModelResult<Self> {
        if t_k.is_empty() || t_k.len() != value.len() {
            return Err(ModelError::Config(format!(
                "{what}: needs as many temperatures as values, at least one ({} and {} given)",
                t_k.len(),
                value.len()
            )));
        }
        if t_k.iter().any(|t| !t.is_finite() || *t <= 0.0) {
            return Err(ModelError::Config(format!(
                "{what}: temperatures must be finite and > 0 K"
            )));
        }
        if t_k.windows(2).any(|w| w[1] <= w[0]) {
            return Err(ModelError::Config(format!(
                "{what}: temperatures must strictly increase"
            )));
        }
        if value.iter().any(|v| !v.is_finite() || *v <= 0.0) {
            return Err(ModelError::Config(format!(
                "{what}: values must be finite and > 0"
            )));
        }
        Ok(PiecewiseLinear {
            t_k: t_k.to_vec(),
            value: value.to_vec(),
        })
    }

    /// A temperature-independent property.
    pub fn constant(value: f64, what: &str) -> ModelResult<Self> {
        Self::new(&[300.0], &[value], what)
    }

    /// Index `k` of the segment `[t_k, t_k+1)` holding `t`, or `None` outside the table.
    fn segment(&self, t: f64) -> Option<usize> {
        let n = self.t_k.len();
        if n < 2 || t < self.t_k[0] || t >= self.t_k[n - 1] {
            return None;
        }
        // Tables are short (a handful of points): a linear scan beats a binary search.
        (0..n - 1).find(|&k| t < self.t_k[k + 1])
    }

    /// Slope (value per K) of segment `k`; `k + 1` must be a valid index.
    fn slope(&self, k: usize) -> f64 {
        (self.value[k + 1] - self.value[k]) / (self.t_k[k + 1] - self.t_k[k])
    }

    /// The property at temperature `t` (K).
    pub fn eval(&self, t: f64) -> f64 {
        match self.segment(t) {
            Some(k) => self.value[k] + self.slope(k) * (t - self.t_k[k]),
            None if t < self.t_k[0] => self.value[0],
            None => self.value[self.value.len() - 1],
        }
    }

    /// The linear piece of the table that holds `t` (K): the property is exactly
    /// [`LinearPiece::at`] over `[lo_k, hi_k)`, with the same arithmetic as [`Self::eval`]; beyond
    /// the table's ends the piece is the constant end value, out to infinity.
    pub fn piece(&self, t: f64) -> LinearPiece {
        let n = self.t_k.len();
        match self.segment(t) {
            Some(k) => LinearPiece {
                t0_k: self.t_k[k],
                v0: self.value[k],
                slope: self.slope(k),
                lo_k: self.t_k[k],
                hi_k: self.t_k[k + 1],
            },
            None if t < self.t_k[0] => LinearPiece {
                t0_k: self.t_k[0],
                v0: self.value[0],
                slope: 0.0,
                lo_k: f64::NEG_INFINITY,
                hi_k: if n > 1 { self.t_k[0] } else { f64::INFINITY },
            },
            None => LinearPiece {
                t0_k: self.t_k[n - 1],
                v0: self.value[n - 1],
                slope: 0.0,
                lo_k: if n > 1 {
                    self.t_k[n - 1]
                } else {
                    f64::NEG_INFINITY
                },
                hi_k: f64::INFINITY,
            },
        }
    }

    /// Smallest value anywhere (at a table point, since the function is piecewise linear).
    pub fn min_value(&self) -> f64 {
        self.value.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// Largest value anywhere.
    pub fn max_value(&self) -> f64 {
        self.value.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    }

    /// The same table with every value multiplied by `factor` (> 0).
    pub fn scaled(&self, factor: f64) -> Self {
        PiecewiseLinear {
            t_k: self.t_k.clone(),
            value: self.value.iter().map(|v| v * factor).collect(),
        }
    }
}

/// One linear piece of a [`PiecewiseLinear`] table: `v0 + slope (T - t0_k)` for T in
/// `[lo_k, hi_k)` (K).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearPiece {
    pub t0_k: f64,
    pub v0: f64,
    pub slope: f64,
    pub lo_k: f64,
    pub hi_k: f64,
}

impl LinearPiece {
    /// The piece's linear law at `t` (K), inside the piece or extended beyond it.
    pub fn at(&self, t: f64) -> f64 {
        self.v0 + self.slope * (t - self.t0_k)
    }

    /// Whether `t` (K) lies in the piece.
    pub fn holds(&self, t: f64) -> bool {
        t >= self.lo_k && t < self.hi_k
    }
}

/// Specific heat `c_p(T)` (J/(kg K)) with its exact enthalpy integral and inverse.
#[derive(Debug, Clone, PartialEq)]
pub struct SpecificHeat {
    cp: PiecewiseLinear,
    /// Enthalpy (J/kg) at each table point, zero at the first.
    e_at: Vec<f64>,
}

impl SpecificHeat {
    /// Wraps a specific-heat table (J/(kg K)).
    pub fn new(cp: PiecewiseLinear) -> Self {
        let mut e_at = Vec::with_capacity(cp.t_k.len());
        let mut e = 0.0;
        e_at.push(e);
        for k in 0..cp.t_k.len().saturating_sub(1) {
            let dt = cp.t_k[k + 1] - cp.t_k[k];
            e += 0.5 * (cp.value[k] + cp.value[k + 1]) * dt;
            e_at.push(e);
        }
        SpecificHeat { cp, e_at }
    }

    /// `c_p` at `t` (K).
    pub fn cp_j_kg_k(&self, t: f64) -> f64 {
        self.cp.eval(t)
    }

    /// The table.
    pub fn table(&self) -> &PiecewiseLinear {
        &self.cp
    }

    /// Specific enthalpy (J/kg) relative to the first table temperature.
    pub fn enthalpy_j_kg(&self, t: f64) -> f64 {
        let cp = &self.cp;
        let n = cp.t_k.len();
        match cp.segment(t) {
            Some(k) => {
                let u = t - cp.t_k[k];
                self.e_at[k] + cp.value[k] * u + 0.5 * cp.slope(k) * u * u
            }
            None if t < cp.t_k[0] => cp.value[0] * (t - cp.t_k[0]),
            None => self.e_at[n - 1] + cp.value[n - 1] * (t - cp.t_k[n - 1]),
        }
    }

    /// `c_p` (J/(kg K)) and the specific enthalpy (J/kg) at `t` (K) from one look-up of its
    /// segment: the numbers of [`SpecificHeat::cp_j_kg_k`] and [`SpecificHeat::enthalpy_j_kg`].
    pub fn cp_and_enthalpy(&self, t: f64) -> (f64, f64) {
        let cp = &self.cp;
        let n = cp.t_k.len();
        match cp.segment(t) {
            Some(k) => {
                let (u, slope) = (t - cp.t_k[k], cp.slope(k));
                let e = self.e_at[k] + cp.value[k] * u + 0.5 * slope * u * u;
                (cp.value[k] + slope * u, e)
            }
            None if t < cp.t_k[0] => (cp.value[0], cp.value[0] * (t - cp.t_k[0])),
            None => (
                cp.value[n - 1],
                self.e_at[n - 1] + cp.value[n - 1] * (t - cp.t_k[n - 1]),
            ),
        }
    }

    /// Temperature (K) of specific enthalpy `e` (J/kg): the exact inverse of
    /// [`SpecificHeat::enthalpy_j_kg`] (monotonic since `c_p > 0`).
    pub fn temperature_k(&self, e: f64) -> f64 {
        let cp = &self.cp;
        let n = cp.t_k.len();
        if e <= 0.0 || n < 2 {
            return cp.t_k[0] + e / cp.value[0];
        }
        if e >= self.e_at[n - 1] {
            return cp.t_k[n - 1] + (e - self.e_at[n - 1]) / cp.value[n - 1];
        }
        let k = (0..n - 1).find(|&k| e < self.e_at[k + 1]).unwrap_or(n - 2);
        let de = e - self.e_at[k];
        let c0 = cp.value[k];
        // Root of c0 u + b u^2 / 2 = de in the cancellation-free form; the discriminant is
        // c_p(T)^2 > 0 inside the segment.
        let disc = (c0 * c0 + 2.0 * cp.slope(k) * de).max(0.0);
        cp.t_k[k] + 2.0 * de / (c0 + disc.sqrt())
    }
}

/// A wall material as the conduction scheme sees it (effective, homogenised properties).
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Name used by the layers of the configuration.
    pub name: String,
    /// Effective density (kg/m^3).
    pub density_kg_m3: f64,
    /// Effective through-thickness conductivity (W/(m K)).
    pub conductivity: PiecewiseLinear,
    /// Specific heat per unit mass (J/(kg K)).
    pub specific_heat: SpecificHeat,
}

impl Material {
    /// A material homogenised from a solid and a solid volume fraction `phi` in (0, 1]: for a
    /// honeycomb whose cell walls run through the thickness (parallel to the heat flow), the
    /// density and the conductivity both scale with `phi` (parallel conduction paths, gas in the
    /// cells and radiation across them neglected), the specific heat per unit mass is the
    /// solid's, and so the diffusivity is the solid's. `phi = 1` is a plain solid.
    pub fn homogenised(
        name: &str,
        solid_density_kg_m3: f64,
        solid_volume_fraction: f64,
        solid_conductivity: PiecewiseLinear,
        specific_heat: PiecewiseLinear,
    ) -> ModelResult<Self> {
        if !(solid_density_kg_m3.is_finite() && solid_density_kg_m3 > 0.0) {
            return Err(ModelError::Config(format!(
                "material \"{name}\": density must be > 0"
            )));
        }
        if !(solid_volume_fraction > 0.0 && solid_volume_fraction <= 1.0) {
            return Err(ModelError::Config(format!(
                "material \"{name}\": solid volume fraction must be in (0, 1], got {solid_volume_fraction}"
            )));
        }
        Ok(Material {
            name: name.to_string(),
            density_kg_m3: solid_density_kg_m3 * solid_volume_fraction,
            conductivity: solid_conductivity.scaled(solid_volume_fraction),
            specific_heat: SpecificHeat::new(specific_heat),
        })
    }

    /// Conductivity (W/(m K)) at `t` (K).
    pub fn k_w_m_k(&self, t: f64) -> f64 {
        self.conductivity.eval(t)
    }

    /// The linear piece of the conductivity table (W/(m K)) that holds `t` (K).
    pub fn conductivity_piece(&self, t: f64) -> LinearPiece {
        self.conductivity.piece(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Round-off bound of the enthalpy inverse, relative to the temperature: a few ulps.
    const ROUNDTRIP_REL_TOL: f64 = 1e-13;

    fn cp_table() -> PiecewiseLinear {
        // A made-up table with rising, falling and flat segments to exercise every branch.
        PiecewiseLinear::new(
            &[300.0, 500.0, 800.0, 900.0],
            &[500.0, 700.0, 650.0, 650.0],
            "cp",
        )
        .unwrap()
    }

    /// Linear interpolation and constant extrapolation (closed form of the definition).
    #[test]
    fn analytic_piecewise_linear_eval() {
        let t = cp_table();
        assert_eq!(t.eval(400.0), 600.0); // midway between 500 and 700
        assert_eq!(t.eval(200.0), 500.0); // below the table: first value
        assert_eq!(t.eval(2000.0), 650.0); // above: last value
        assert_eq!(t.min_value(), 500.0);
        assert_eq!(t.max_value(), 700.0);
    }

    /// e(T) is the exact integral of the piecewise-linear c_p: trapezoids between points.
    #[test]
    fn analytic_enthalpy_integral() {
        let cp = SpecificHeat::new(cp_table());
        // 300 -> 500 K: mean c_p 600 over 200 K = 120 000 J/kg.
        assert!((cp.enthalpy_j_kg(500.0) - 120_000.0).abs() < 1e-9);
        // 300 -> 400 K: 500*100 + 0.5*1*100^2 = 55 000 J/kg.
        assert!((cp.enthalpy_j_kg(400.0) - 55_000.0).abs() < 1e-9);
        // Beyond the table: constant c_p 650 from 900 K.
        let e900 = cp.enthalpy_j_kg(900.0);
        assert!((cp.enthalpy_j_kg(1000.0) - e900 - 65_000.0).abs() < 1e-9);
    }

    /// T(e(T)) = T on every branch to round-off.
    #[test]
    fn analytic_enthalpy_inverse_roundtrip() {
        let cp = SpecificHeat::new(cp_table());
        for i in 0..400 {
            let t = 100.0 + 5.0 * i as f64;
            let back = cp.temperature_k(cp.enthalpy_j_kg(t));
            assert!(
                (back - t).abs() <= ROUNDTRIP_REL_TOL * t,
                "T = {t}: got {back}"
            );
        }
    }

    #[test]
    fn bad_tables_are_refused() {
        assert!(PiecewiseLinear::new(&[300.0, 300.0], &[1.0, 2.0], "k").is_err());
        assert!(PiecewiseLinear::new(&[300.0], &[-1.0], "k").is_err());
        assert!(PiecewiseLinear::new(&[300.0, 400.0], &[1.0], "k").is_err());
        assert!(PiecewiseLinear::new(&[], &[], "k").is_err());
        let k = PiecewiseLinear::constant(1.0, "k").unwrap();
        assert!(Material::homogenised("x", 1000.0, 1.5, k.clone(), k).is_err());
    }

    /// Honeycomb homogenisation keeps the solid's diffusivity k / (rho c_p).
    #[test]
    fn analytic_homogenised_diffusivity_unchanged() {
        let k = PiecewiseLinear::constant(20.0, "k").unwrap();
        let cp = PiecewiseLinear::constant(500.0, "cp").unwrap();
        let m = Material::homogenised("h", 7000.0, 0.1, k, cp).unwrap();
        let alpha = m.k_w_m_k(500.0) / (m.density_kg_m3 * m.specific_heat.cp_j_kg_k(500.0));
        assert!((alpha / (20.0 / (7000.0 * 500.0)) - 1.0).abs() < 1e-14);
    }

    /// The one-look-up pair is the two separate functions' numbers to the bit, below, inside
    /// (every segment, at and between its points) and above the table.
    #[test]
    fn cp_and_enthalpy_match_the_separate_functions() {
        let sh = SpecificHeat::new(cp_table());
        let mut temps = vec![1.0, 100.0, 1e5];
        for w in sh.cp.t_k.windows(2) {
            temps.extend([w[0], 0.3 * w[0] + 0.7 * w[1], w[1]]);
        }
        for t in temps {
            let (cp, e) = sh.cp_and_enthalpy(t);
            assert_eq!(cp.to_bits(), sh.cp_j_kg_k(t).to_bits(), "cp at {t} K");
            assert_eq!(e.to_bits(), sh.enthalpy_j_kg(t).to_bits(), "e at {t} K");
        }
    }
}
