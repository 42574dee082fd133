//! The trim problem: the angle of attack, elevator, equivalence ratio and static modal
//! deflections that make V, gamma, Q and the modal rates stationary (Bolender 2009, eqs. 1-6) at the
//! initial condition, solved by Newton (`model::trim`) from up to four starting points.

use super::options::InitialCondition;
use super::plant::{Controls, Layout, Scratch, SlowState, Vehicle};
use crate::model::error::{ModelError, ModelResult};
use crate::model::trim::{self, NewtonOptions};
use nalgebra::DMatrix;

/// Residual tolerance of the trim in the state derivatives (SI: m/s^2, rad/s, rad/s^2, m/s^2).
/// Broyden's last step lands anywhere below it (superlinear, not quadratic, convergence), so it
/// is set a decade under the 1e-9 the trim is meant to reach.
pub const TRIM_TOLERANCE: f64 = 1e-10;
/// Starting points of the Newton solver: (alpha deg, elevator deg, equivalence ratio). The
/// published trim's neighbourhood first, then higher angles of attack and elevator for thin
/// air; the first that converges is taken.
pub const TRIM_STARTS: [(f64, f64, f64); 4] = [
    (1.5, 10.0, 0.25),
    (4.0, 20.0, 0.5),
    (7.0, 20.0, 0.7),
    (0.0, 15.0, 0.4),
];

/// A converged trim.
#[derive(Debug, Clone, PartialEq)]
pub struct Trim {
    pub alpha_rad: f64,
    pub elevator_rad: f64,
    pub equivalence_ratio: f64,
    /// Static modal deflections (m).
    pub eta: Vec<f64>,
    /// Largest scaled residual.
    pub residual: f64,
    pub iterations: usize,
    /// Residual evaluations (each one derivative evaluation of the vehicle), all starts.
    pub evaluations: usize,
    /// The solver's last Jacobian of the residual in the unknowns (alpha, elevator, phi, eta):
    /// a warm-started trim of a nearby problem starts from it instead of differencing.
    pub jacobian: Option<DMatrix<f64>>,
}

/// The limits a trim must respect.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimLimits {
    pub surface_rad: f64,
    pub max_phi: f64,
}

/// Solves the trim at the state `base` (its alpha, pitch rate and modal deflections are the
/// unknowns' places) with the diffuser area ratio `diffuser`. The vehicle's engine must be the
/// quasi-steady one (the duct volume starts at its equilibrium afterwards). `warm`, a trim of a
/// nearby problem, is tried first as the starting point, with its Jacobian.
#[allow(clippy::too_many_arguments)] // the vehicle at a time and state, and the problem's data
pub fn solve(
    vehicle: &Vehicle,
    slow: &SlowState,
    t_s: f64,
    base: &[f64],
    diffuser: f64,
    ic: &InitialCondition,
    limits: &TrimLimits,
    warm: Option<&Trim>,
) -> ModelResult<Trim> {
    let layout = vehicle.layout;
    let n = layout.modes;
    let mut scale = vec![1e-2; 3 + n];
    scale[2] = 0.1;
    let mut scratch = Scratch::default();
    let mut dx = vec![0.0; layout.len()];
    let mut x = base.to_vec();
    let mut evaluations = 0usize;
    let mut residual = |u: &[f64], r: &mut [f64]| -> ModelResult<()> {
        evaluations += 1;
        x.copy_from_slice(base);
        x[Layout::ALPHA] = u[0];
        x[Layout::Q] = 0.0;
        for (i, e) in layout.eta().enumerate() {
            x[e] = u[3 + i];
        }
        let ctl = Controls {
            elevator_rad: u[1],
            canard_rad: 0.0,
            equivalence_ratio: u[2],
            diffuser_area_ratio: diffuser,
            gust_up_m_s: 0.0,
            gust_forward_m_s: 0.0,
        };
        vehicle.derivatives(slow, t_s, &x, &ctl, &mut dx, &mut scratch)?;
        r[0] = dx[Layout::V];
        r[1] = dx[Layout::GAMMA];
        r[2] = dx[Layout::Q];
        for (i, e) in layout.eta_dot().enumerate() {
            r[3 + i] = dx[e];
        }
        Ok(())
    };
    // Broyden updates between forward-differenced Jacobians: 16 evaluations at the default
    // configuration, against 31 with central differences and 53 with Newton's.
    let options = NewtonOptions {
        tolerance: TRIM_TOLERANCE,
        broyden: true,
        forward_differences: true,
        ..NewtonOptions::default()
    };
    let mut first_error = None;
    let mut solution = None;
    // a warm start (a trim of a nearby problem) first, then the fixed starting points
    let warm_start = warm.filter(|w| w.eta.len() == n).map(|w| {
        let mut x0 = vec![w.alpha_rad, w.elevator_rad, w.equivalence_ratio];
        x0.extend_from_slice(&w.eta);
        (x0, w.jacobian.as_ref())
    });
    let cold_starts = TRIM_STARTS.iter().map(|&(alpha_deg, elevator_deg, phi)| {
        let mut x0 = vec![0.0; 3 + n];
        x0[0] = alpha_deg.to_radians();
        x0[1] = elevator_deg.to_radians();
        x0[2] = phi;
        (x0, None)
    });
    for (x0, jacobian) in warm_start.into_iter().chain(cold_starts) {
        match trim::solve_from(&mut residual, &x0, &scale, &options, jacobian) {
            Ok(s) => {
                solution = Some(s);
                break;
            }
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    let sol = solution
        .ok_or_else(|| first_error.unwrap_or(ModelError::NoConvergence("no start".into())))
        .map_err(|e| {
            ModelError::NoConvergence(format!(
                "no trim at Mach {}, altitude {} m, flight-path angle {} rad: {e}",
                ic.mach, ic.altitude_m, ic.flight_path_angle_rad
            ))
        })?;
    let u = &sol.x;
    if u[2] < 0.0 || u[2] > limits.max_phi || u[1].abs() > limits.surface_rad {
        return Err(ModelError::NoConvergence(format!(
            "the trim needs elevator {:.2} deg and equivalence ratio {:.3}, outside the \
             limits (+-{:.1} deg, 0..{})",
            u[1].to_degrees(),
            u[2],
            limits.surface_rad.to_degrees(),
            limits.max_phi
        )));
    }
    Ok(Trim {
        alpha_rad: u[0],
        elevator_rad: u[1],
        equivalence_ratio: u[2],
        eta: u[3..].to_vec(),
        residual: sol.residual,
        iterations: sol.iterations,
        evaluations,
        jacobian: sol.jacobian,
    })
}
