//! The air-mass disturbances the FMU makes itself (Dryden turbulence and the discrete
//! 1-cosine gust of MIL-F-8785C / MIL-HDBK-1797, [`crate::model::disturbance`]), built from
//! the scenario at the initial flight condition, and how they enter the controls the vehicle
//! sees: added to the vertical gust input, and as the longitudinal air-mass velocity.

use super::layout::Controls;
use super::records::Scenario;
use crate::model::disturbance::{
    DiscreteGust, DrydenScales, DrydenShaping, Turbulence, TurbulenceState,
};
use crate::model::error::{ModelError, ModelResult};

/// Sample interval of the turbulence grid (s): a divisor of the usual communication steps
/// (0.005, 0.01, 0.05 s), 1/45 of the vertical time scale L_w / V at the default flight.
pub const TURBULENCE_SAMPLE_S: f64 = 0.005;

/// The disturbances of one simulation.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Disturbances {
    spec: TurbulenceSpec,
    turbulence: Option<Turbulence>,
    gust: Option<DiscreteGust>,
}

/// What of the turbulence is fixed at initialization (the scale lengths and the airspeed of
/// the frozen turbulence, at the initial flight condition), and the tunable intensity and seed
/// in force.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct TurbulenceSpec {
    /// sigma_u as set (m/s); negative: the rule's ratio times sigma_w.
    sigma_u_set: f64,
    intensity_ratio: f64,
    l_u_m: f64,
    l_w_m: f64,
    v_m_s: f64,
    /// sigma_w (m/s; 0 is off) and the seed in force.
    sigma_w: f64,
    seed: i32,
}

impl TurbulenceSpec {
    /// The turbulence of this spec with sample 0 at `t0_s` (None when off).
    fn turbulence(&self, t0_s: f64) -> Option<Turbulence> {
        (self.sigma_w > 0.0).then(|| {
            let sigma_u = if self.sigma_u_set < 0.0 {
                self.intensity_ratio * self.sigma_w
            } else {
                self.sigma_u_set
            };
            let shaping = DrydenShaping::new(
                sigma_u,
                self.sigma_w,
                self.l_u_m,
                self.l_w_m,
                self.v_m_s,
                TURBULENCE_SAMPLE_S,
            );
            // the Integer parameter's 32 bits, as the seed
            Turbulence::new(shaping, u64::from(self.seed as u32), t0_s)
        })
    }
}

/// What identifies one simulation's disturbances as functions of time: the intensity and seed
/// in force and the time of the turbulence's sample 0 (none when it is off). Two equal keys
/// give the same velocities at every time (the fixed parts are the simulation's own, and each
/// sample depends only on the seed and its index).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DisturbanceKey {
    pub(in crate::model::vehicle) sigma_w_bits: u64,
    pub(in crate::model::vehicle) seed: i32,
    pub(in crate::model::vehicle) t0_bits: Option<u64>,
}

/// The disturbance velocities at one time (m/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AirMass {
    /// Dryden turbulence, vertical (up) and longitudinal (forward).
    pub turbulence: [f64; 2],
    /// The discrete gust (up).
    pub gust: f64,
}

fn finite(v: f64, what: &str) -> ModelResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ModelError::InvalidInput(format!(
            "{what} must be finite, not {v}"
        )))
    }
}

/// `turbulence_intensity` checked: finite, not negative, and below the airspeed `v_m_s` of
/// the frozen turbulence (m/s): Taylor's hypothesis, which turns the handbook's spatial spectra
/// into the filters' temporal ones, needs turbulence far slower than the flight.
fn intensity(sigma_w: f64, v_m_s: f64) -> ModelResult<f64> {
    let sigma_w = finite(sigma_w, "turbulence_intensity")?;
    if sigma_w < 0.0 {
        return Err(ModelError::InvalidInput(format!(
            "turbulence_intensity must not be negative (0 is off), not {sigma_w}"
        )));
    }
    if sigma_w >= v_m_s {
        return Err(ModelError::InvalidInput(format!(
            "turbulence_intensity must be below the airspeed of the frozen turbulence, \
             {v_m_s:.1} m/s (Taylor's hypothesis, on which the Dryden filters rest, needs \
             turbulence far slower than the flight), not {sigma_w}"
        )));
    }
    Ok(sigma_w)
}

impl Disturbances {
    /// The disturbances of scenario `s` for the flight starting at `t0_s` (s) at altitude
    /// `h_m` (m) and airspeed `v_m_s` (m/s): the scale lengths and the longitudinal intensity
    /// by the specification's rule at `h_m` unless set, frozen turbulence at `v_m_s`.
    pub fn from_scenario(s: &Scenario, t0_s: f64, h_m: f64, v_m_s: f64) -> ModelResult<Self> {
        let sigma_w = intensity(s.turbulence_intensity, v_m_s)?;
        let sigma_u_set = finite(
            s.turbulence_longitudinal_intensity,
            "turbulence_longitudinal_intensity",
        )?;
        let l_w_set = finite(
            s.turbulence_scale_length_vertical,
            "turbulence_scale_length_vertical",
        )?;
        let l_u_set = finite(
            s.turbulence_scale_length_longitudinal,
            "turbulence_scale_length_longitudinal",
        )?;
        let rule = DrydenScales::at_altitude(h_m);
        let by_rule = |set: f64, rule: f64| if set > 0.0 { set } else { rule };
        let spec = TurbulenceSpec {
            sigma_u_set,
            intensity_ratio: rule.intensity_ratio,
            l_u_m: by_rule(l_u_set, rule.longitudinal_m),
            l_w_m: by_rule(l_w_set, rule.vertical_m),
            v_m_s,
            sigma_w,
            seed: s.turbulence_seed,
        };
        let amplitude = finite(s.discrete_gust_amplitude, "discrete_gust_amplitude")?;
        let start = finite(s.discrete_gust_start_time, "discrete_gust_start_time")?;
        let length = s.discrete_gust_length;
        let gust = if amplitude == 0.0 {
            None
        } else if length.is_finite() && length > 0.0 {
            Some(DiscreteGust {
                start_s: start,
                length_m: length,
                amplitude_m_s: amplitude,
                airspeed_m_s: v_m_s,
            })
        } else {
            return Err(ModelError::InvalidInput(format!(
                "discrete_gust_length must be positive and finite, not {length}"
            )));
        };
        Ok(Disturbances {
            spec,
            turbulence: spec.turbulence(t0_s),
            gust,
        })
    }

    /// Takes the tunable `turbulence_intensity` `sigma_w` (m/s) and `turbulence_seed` at the
    /// communication point `t_s` (s): when either differs from the one in force, the
    /// turbulence starts afresh there, as at an initialization at `t_s` (sample 0 at `t_s`,
    /// drawn from the stationary distribution of the new seed; the scale lengths and the
    /// frozen turbulence's airspeed stay those of the initial flight condition). Returns
    /// whether it changed; on an error (a bad intensity) nothing changes.
    pub fn retune(&mut self, sigma_w: f64, seed: i32, t_s: f64) -> ModelResult<bool> {
        let sigma_w = intensity(sigma_w, self.spec.v_m_s)?;
        if sigma_w.to_bits() == self.spec.sigma_w.to_bits() && seed == self.spec.seed {
            return Ok(false);
        }
        self.spec.sigma_w = sigma_w;
        self.spec.seed = seed;
        self.turbulence = self.spec.turbulence(t_s);
        Ok(true)
    }

    /// These disturbances in calm air (no turbulence; the discrete gust kept): the
    /// initialization's, whose trim and initial wall are those of the undisturbed flight, not
    /// of one turbulence sample (and so independent of the tunable turbulence parameters, which
    /// a restored state's rebuild takes as they were at the save).
    pub fn without_turbulence(&self) -> Disturbances {
        Disturbances {
            turbulence: None,
            ..self.clone()
        }
    }

    /// The key of these disturbances (what a value computed from them is kept under).
    pub fn key(&self) -> DisturbanceKey {
        DisturbanceKey {
            sigma_w_bits: self.spec.sigma_w.to_bits(),
            seed: self.spec.seed,
            t0_bits: self.turbulence.as_ref().map(|t| t.state().t0_s.to_bits()),
        }
    }

    /// Makes [`Disturbances::at`] answer up to `t_s`.
    pub fn prepare(&mut self, t_s: f64) {
        if let Some(t) = &mut self.turbulence {
            t.prepare(t_s);
        }
    }

    /// The disturbances at `t_s`, no earlier than the last commit and no later than the last
    /// [`Disturbances::prepare`].
    pub fn at(&self, t_s: f64) -> ModelResult<AirMass> {
        let turbulence = match &self.turbulence {
            Some(t) => t.value(t_s).ok_or_else(|| {
                ModelError::InvalidInput(format!(
                    "turbulence asked at t = {t_s} s, outside the samples made ready"
                ))
            })?,
            None => [0.0; 2],
        };
        Ok(AirMass {
            turbulence,
            gust: self.gust.map_or(0.0, |g| g.at(t_s)),
        })
    }

    /// Adds the disturbances at `t_s` to `controls` (nothing is touched when all are off).
    pub fn apply(&self, t_s: f64, controls: &mut Controls) -> ModelResult<()> {
        if self.turbulence.is_none() && self.gust.is_none() {
            return Ok(());
        }
        let a = self.at(t_s)?;
        controls.gust_up_m_s += a.turbulence[0] + a.gust;
        controls.gust_forward_m_s += a.turbulence[1];
        Ok(())
    }

    /// Drops the turbulence samples before `t_s` (the end of a communication step).
    pub fn commit(&mut self, t_s: f64) {
        if let Some(t) = &mut self.turbulence {
            t.commit(t_s);
        }
    }

    /// The turbulence's committed point (zeros when it is off).
    pub fn state(&self) -> TurbulenceState {
        self.turbulence
            .as_ref()
            .map_or(TurbulenceState::default(), Turbulence::state)
    }

    /// Continues the turbulence from a restored committed point.
    pub fn set_state(&mut self, s: TurbulenceState) -> Result<(), String> {
        match &mut self.turbulence {
            Some(t) => t.set_state(s),
            None => Ok(()),
        }
    }
}
