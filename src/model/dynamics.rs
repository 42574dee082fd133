//! Flexible-aircraft longitudinal equations of motion over a spherical, non-rotating earth with
//! inverse-square gravity (Bolender 2009, eqs. 1-8).
//!
//! Rigid-body state (stability axes): true airspeed V, flight-path angle gamma, altitude h, angle
//! of attack alpha, pitch rate Q, and the ground distance flown. Pitch attitude theta = alpha + gamma.
//! Forces are per unit span and given in body axes (X forward, Z down), so thrust, aerodynamic and
//! inlet forces enter in one place.

use crate::model::constants::{EARTH_MU_M3_S2, EARTH_RADIUS_M};

/// Gravity at altitude `h_m` over the spherical earth: mu / (R_E + h)^2 (Bolender 2009, eq. 8).
pub fn gravity_m_s2(h_m: f64) -> f64 {
    let r = EARTH_RADIUS_M + h_m;
    EARTH_MU_M3_S2 / (r * r)
}

/// Rigid-body state of the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RigidState {
    /// True airspeed V (m/s).
    pub v_m_s: f64,
    /// Flight-path angle gamma (rad).
    pub gamma_rad: f64,
    /// Geometric altitude h (m).
    pub h_m: f64,
    /// Angle of attack alpha (rad).
    pub alpha_rad: f64,
    /// Pitch rate Q (rad/s).
    pub q_rad_s: f64,
    /// Ground distance flown, measured on the earth's surface (m).
    pub range_m: f64,
}

/// Total external force and moment on the vehicle (per unit span) and its mass properties.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Loads {
    /// Body-axis force along x (forward) (N/m).
    pub x_n_per_m: f64,
    /// Body-axis force along z (down) (N/m).
    pub z_n_per_m: f64,
    /// Pitching moment about the cg, nose-up positive (N m / m).
    pub m_nm_per_m: f64,
    /// Mass per unit span (kg/m).
    pub mass_kg_per_m: f64,
    /// Pitch moment of inertia about the cg per unit span (kg m^2 / m).
    pub iyy_kg_m2_per_m: f64,
}

impl Loads {
    /// Force component opposing the velocity (the "drag" of all sources), N/m.
    pub fn wind_drag(&self, alpha: f64) -> f64 {
        -self.x_n_per_m * alpha.cos() - self.z_n_per_m * alpha.sin()
    }
    /// Force component normal to the velocity, upward (the "lift" of all sources, thrust
    /// included), N/m.
    pub fn wind_lift(&self, alpha: f64) -> f64 {
        self.x_n_per_m * alpha.sin() - self.z_n_per_m * alpha.cos()
    }
}

/// Time derivative of [`RigidState`].
pub fn rigid_derivatives(s: &RigidState, loads: &Loads) -> RigidState {
    let r = EARTH_RADIUS_M + s.h_m;
    let g = EARTH_MU_M3_S2 / (r * r);
    let (sg, cg) = s.gamma_rad.sin_cos();
    let m = loads.mass_kg_per_m;
    let v_dot = -loads.wind_drag(s.alpha_rad) / m - g * sg;
    let gamma_dot = loads.wind_lift(s.alpha_rad) / (m * s.v_m_s) - (g / s.v_m_s - s.v_m_s / r) * cg;
    RigidState {
        v_m_s: v_dot,
        gamma_rad: gamma_dot,
        h_m: s.v_m_s * sg,
        alpha_rad: s.q_rad_s - gamma_dot,
        q_rad_s: loads.m_nm_per_m / loads.iyy_kg_m2_per_m,
        range_m: s.v_m_s * cg * EARTH_RADIUS_M / r,
    }
}

impl RigidState {
    /// Packs into the first six entries of a state vector (the order of [`rigid_index`]).
    pub fn write(&self, x: &mut [f64]) {
        use rigid_index::*;
        x[V] = self.v_m_s;
        x[GAMMA] = self.gamma_rad;
        x[H] = self.h_m;
        x[ALPHA] = self.alpha_rad;
        x[Q] = self.q_rad_s;
        x[RANGE] = self.range_m;
    }
    /// Unpacks from the first six entries of a state vector.
    pub fn read(x: &[f64]) -> RigidState {
        use rigid_index::*;
        RigidState {
            v_m_s: x[V],
            gamma_rad: x[GAMMA],
            h_m: x[H],
            alpha_rad: x[ALPHA],
            q_rad_s: x[Q],
            range_m: x[RANGE],
        }
    }
}

/// Number of entries of the rigid-body part of a state vector.
pub const RIGID_STATES: usize = 6;

/// Where each rigid-body quantity sits in a state vector: airspeed (m/s), flight-path angle
/// (rad), altitude (m), angle of attack (rad), pitch rate (rad/s), downrange (m).
pub mod rigid_index {
    pub const V: usize = 0;
    pub const GAMMA: usize = 1;
    pub const H: usize = 2;
    pub const ALPHA: usize = 3;
    pub const Q: usize = 4;
    pub const RANGE: usize = 5;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::runge_kutta::{rk_step, RkWork, RungeKutta};
    use crate::numerics::NumericsError;

    /// Orbit checks need no aerodynamic load: a massive point with zero loads.
    fn coasting() -> Loads {
        Loads {
            mass_kg_per_m: 1.0,
            iyy_kg_m2_per_m: 1.0,
            ..Loads::default()
        }
    }

    /// Circular-orbit speed sqrt(mu/r) gives zero flight-path-angle rate (analytic).
    #[test]
    fn analytic_circular_orbit_has_zero_gamma_rate() {
        let h = 100e3;
        let v = (EARTH_MU_M3_S2 / (EARTH_RADIUS_M + h)).sqrt();
        let s = RigidState {
            v_m_s: v,
            h_m: h,
            ..RigidState::default()
        };
        let d = rigid_derivatives(&s, &coasting());
        assert!(d.gamma_rad.abs() < 1e-15, "{}", d.gamma_rad);
        assert!(d.v_m_s.abs() < 1e-12);
    }

    /// Without aerodynamics and thrust the specific orbital energy V^2/2 - mu/r and angular
    /// momentum r V cos(gamma) are constants of motion (analytic); RK4 keeps them to its error.
    #[test]
    fn analytic_orbit_energy_and_momentum_conserved() {
        const REL_TOL: f64 = 1e-9; // RK4 at h = 1 s over 2000 s on a ~5000 s orbit: error ~ (h/T)^4
        let mut x = vec![0.0; RIGID_STATES];
        let s0 = RigidState {
            v_m_s: 7000.0,
            gamma_rad: 0.05,
            h_m: 80e3,
            ..RigidState::default()
        };
        s0.write(&mut x);
        let inv = |x: &[f64]| {
            let s = RigidState::read(x);
            let r = EARTH_RADIUS_M + s.h_m;
            (
                0.5 * s.v_m_s * s.v_m_s - EARTH_MU_M3_S2 / r,
                r * s.v_m_s * s.gamma_rad.cos(),
            )
        };
        let (e0, l0) = inv(&x);
        let mut work = RkWork::default();
        let mut f = |_: f64, x: &[f64], dx: &mut [f64]| {
            let d = rigid_derivatives(&RigidState::read(x), &coasting());
            d.write(dx);
            Ok::<(), NumericsError>(())
        };
        for i in 0..2000 {
            let t = i as f64;
            rk_step(
                RungeKutta::Classical4,
                t,
                1.0,
                &mut x,
                &mut work,
                None,
                &mut f,
            )
            .unwrap();
        }
        let (e1, l1) = inv(&x);
        assert!(((e1 - e0) / e0).abs() < REL_TOL, "energy {e0} -> {e1}");
        assert!(((l1 - l0) / l0).abs() < REL_TOL, "momentum {l0} -> {l1}");
    }

    /// g at 85 000 ft = 31.887 ft/s^2 (from mu and R_E of the AFRL model, Parker et al. 2007).
    #[test]
    fn ref_gravity_at_85kft() {
        let g = gravity_m_s2(85_000.0 * 0.3048) / 0.3048;
        assert!((g - 31.887).abs() < 1e-3, "{g}");
    }
}
