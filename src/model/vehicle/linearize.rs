//! A linear model of the open-loop plant about a state (autopilot off, slow submodels frozen),
//! by central finite differences of the nonlinear derivative:
//!
//! dx/dt = A dx + B du,  dy = C dx + D du.
//!
//! * states: V (m/s), gamma (rad), h (m), alpha (rad), Q (rad/s), then eta_i (m) and eta_dot_i
//!   (m/s) of the retained modes (range, fuel, the autopilot's integrals and the duct volume
//!   are left out: range and fuel do not feed back at this time scale, the others are not
//!   plant states);
//!   with actuator dynamics, then the actuator states (elevator and its rate, the canard and its
//!   rate when the configuration has one, the equivalence ratio of the fuel valve);
//! * inputs: elevator (rad), equivalence ratio (-), and the canard (rad) when the
//!   configuration has one (with actuator dynamics: their commands);
//! * outputs: V, gamma, h, alpha, Q, pitch attitude theta = alpha + gamma (rad), and the normal
//!   acceleration n_z (g, up positive) of an accelerometer at each requested body station
//!   (see [`super::plant::accelerometer_nz`]); n_z has a feedthrough D from the surfaces.

use super::actuation::{self, Actuation};
use super::control::ControlLaw;
use super::layout::{Controls, Layout};
use super::plant::{accelerometer_nz, Scratch, Vehicle};
use super::records::Inputs;
use super::slow_state::SlowState;
use crate::model::error::ModelResult;

/// Finite-difference perturbation of state entry `k`: 0.01 m/s of airspeed, 0.1 m of altitude,
/// 1e-6 of the angles, rates and modal coordinates (central differences: error O(h^2)).
fn perturbation(k: usize) -> f64 {
    match k {
        Layout::V => 0.01,
        Layout::H => 0.1,
        _ => 1e-6,
    }
}

/// Perturbation of the surfaces (rad) and the equivalence ratio.
const CONTROL_PERTURBATION: f64 = 1e-6;

/// A linear model about a state. Matrices are row-major: `a` n x n, `b` n x m, `c` p x n,
/// `d` p x m, with n, m, p the lengths of `states`, `inputs`, `outputs`.
#[derive(Debug, Clone)]
pub struct Linearization {
    pub states: Vec<String>,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    pub c: Vec<f64>,
    pub d: Vec<f64>,
    /// Body stations of the n_z outputs (m aft of the nose), in output order.
    pub accelerometer_stations_m: Vec<f64>,
}

/// One control channel: its name and how it perturbs the applied controls.
type Channel = (&'static str, fn(&mut Controls, f64));

/// Linearizes the open-loop plant about the state `x` at the time `t_s` (s) and the reference
/// controls of `law`, with n_z outputs at the body stations `stations_m` (m aft of the nose).
pub fn linearize(
    vehicle: &Vehicle,
    law: &ControlLaw,
    actuators: Option<&Actuation>,
    slow: &SlowState,
    t_s: f64,
    x: &[f64],
    stations_m: &[f64],
) -> ModelResult<Linearization> {
    let l = vehicle.layout;
    let mut idx: Vec<(String, usize)> = [
        ("V", Layout::V),
        ("gamma", Layout::GAMMA),
        ("h", Layout::H),
        ("alpha", Layout::ALPHA),
        ("Q", Layout::Q),
    ]
    .iter()
    .map(|(n, i)| (n.to_string(), *i))
    .collect();
    for (i, e) in l.eta().enumerate() {
        idx.push((format!("eta_{}", i + 1), e));
    }
    for (i, e) in l.eta_dot().enumerate() {
        idx.push((format!("eta_dot_{}", i + 1), e));
    }
    let has_canard = vehicle.plant.aero.geometry().canard.is_some();
    let actuators = actuators.zip(l.actuator());
    if let Some((_, r)) = &actuators {
        let mut named = vec![
            ("elevator", actuation::ELEVATOR),
            ("elevator_rate", actuation::ELEVATOR_RATE),
        ];
        if has_canard {
            named.push(("canard", actuation::CANARD));
            named.push(("canard_rate", actuation::CANARD_RATE));
        }
        named.push(("equivalence_ratio", actuation::EQUIVALENCE_RATIO));
        idx.extend(named.iter().map(|(n, i)| (n.to_string(), r.start + i)));
    }
    let mut channels: Vec<Channel> = vec![
        ("elevator", |c, h| c.elevator_rad += h),
        ("equivalence_ratio", |c, h| c.equivalence_ratio += h),
    ];
    if has_canard {
        channels.push(("canard", |c, h| c.canard_rad += h));
    }
    let mut outputs: Vec<String> = ["V", "gamma", "h", "alpha", "Q", "theta"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    outputs.extend(stations_m.iter().map(|s| format!("n_z@{s:.3}m")));
    let (n, m, p) = (idx.len(), channels.len(), outputs.len());
    let ctl0 = law.apply(x, &Inputs::default(), false).controls;
    let mut scratch = Scratch::default();
    let mut dx = vec![0.0; l.len()];
    // The selected derivatives followed by the outputs.
    let mut f = |x: &[f64], c: &Controls| -> ModelResult<Vec<f64>> {
        let (applied, act) = match &actuators {
            Some((a, r)) => {
                let (applied, d, _) = a.act(&x[r.clone()], c);
                (applied, Some((r.clone(), d)))
            }
            None => (*c, None),
        };
        let detail = vehicle.derivatives(slow, t_s, x, &applied, &mut dx, &mut scratch)?;
        if let Some((r, d)) = act {
            dx[r].copy_from_slice(&d);
        }
        let mut r: Vec<f64> = idx.iter().map(|(_, k)| dx[*k]).collect();
        r.extend_from_slice(&x[..Layout::Q + 1]);
        r.push(x[Layout::ALPHA] + x[Layout::GAMMA]);
        for s in stations_m {
            r.push(accelerometer_nz(
                &detail,
                slow.modes(),
                &dx[l.eta_dot()],
                *s,
            ));
        }
        Ok(r)
    };
    let (mut a, mut c) = (vec![0.0; n * n], vec![0.0; p * n]);
    for (j, k) in idx.iter().map(|(_, k)| *k).enumerate() {
        let h = perturbation(k);
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[k] += h;
        xm[k] -= h;
        let (fp, fm) = (f(&xp, &ctl0)?, f(&xm, &ctl0)?);
        for i in 0..n {
            a[i * n + j] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for i in 0..p {
            c[i * n + j] = (fp[n + i] - fm[n + i]) / (2.0 * h);
        }
    }
    let (mut b, mut d) = (vec![0.0; n * m], vec![0.0; p * m]);
    for (j, (_, perturb)) in channels.iter().enumerate() {
        let h = CONTROL_PERTURBATION;
        let (mut cp, mut cm) = (ctl0, ctl0);
        perturb(&mut cp, h);
        perturb(&mut cm, -h);
        let (fp, fm) = (f(x, &cp)?, f(x, &cm)?);
        for i in 0..n {
            b[i * m + j] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for i in 0..p {
            d[i * m + j] = (fp[n + i] - fm[n + i]) / (2.0 * h);
        }
    }
    Ok(Linearization {
        states: idx.into_iter().map(|(s, _)| s).collect(),
        inputs: channels.iter().map(|(s, _)| s.to_string()).collect(),
        outputs,
        a,
        b,
        c,
        d,
        accelerometer_stations_m: stations_m.to_vec(),
    })
}
