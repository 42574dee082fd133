//! dx/dt kept from one evaluation of the right-hand side for a later one at the same point: the
//! first stage of the next step, and f under the integrator history's inputs. Each value holds
//! the key of what it was computed from (the time, the state's bits, the slow submodels' epoch,
//! the inputs' bits, the control law, the disturbances) and is read only through a comparison with the key of the
//! point it is wanted at, so no caller has to vouch that nothing changed in between.

use super::super::control::ControlLaw;
use super::super::disturbances::DisturbanceKey;
use super::super::records::Inputs;
use crate::numerics::same_bits;
use crate::numerics::stepping::EVENT_TIME_REL_TOL;

/// What an evaluation depends on besides the state and the vehicle's fixed parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Key {
    pub t_s: f64,
    /// [`super::super::slow_state::SlowState::epoch`] of the slow submodels' results.
    pub slow_epoch: u64,
    pub inputs: Inputs,
    pub law: ControlLaw,
    /// [`super::super::disturbances::Disturbances::key`]: the turbulence in force.
    pub air: DisturbanceKey,
}

impl Key {
    /// The same point: the same time (closer than [`EVENT_TIME_REL_TOL`] of the time scale: a
    /// communication point the importer summed in another order is the time the step ended
    /// at), the inputs to the bit, the same slow contents and law.
    fn same(&self, other: &Key) -> bool {
        (self.t_s - other.t_s).abs() <= EVENT_TIME_REL_TOL * self.t_s.abs().max(1.0)
            && self.slow_epoch == other.slow_epoch
            && same_bits(&self.inputs.values(), &other.inputs.values())
            && self.law == other.law
            && self.air == other.air
    }
}

/// dx/dt and the key and state it was computed at (buffers sized once: no allocation when kept
/// again).
#[derive(Debug, Clone, Default)]
pub(super) struct KeptDerivative {
    /// The value (also the buffer the next evaluation writes into before [`Self::keep`]).
    pub dx: Vec<f64>,
    x: Vec<f64>,
    key: Option<Key>,
}

impl KeptDerivative {
    /// `self.dx` holds dx/dt at `key` and the state `x`.
    pub fn keep(&mut self, key: Key, x: &[f64]) {
        self.x.clear();
        self.x.extend_from_slice(x);
        self.key = Some(key);
    }

    /// Nothing is kept.
    pub fn forget(&mut self) {
        self.key = None;
    }

    /// Whether `self.dx` is dx/dt at `key` and `x`.
    pub fn holds(&self, key: &Key, x: &[f64]) -> bool {
        self.key.is_some_and(|k| k.same(key)) && same_bits(&self.x, x)
    }

    /// [`Self::holds`], and nothing is kept afterwards (the value stays readable in `dx` until
    /// the buffer is written again).
    pub fn take(&mut self, key: &Key, x: &[f64]) -> bool {
        let held = self.holds(key, x);
        self.key = None;
        held
    }

    /// The same value and key as `other` (into the buffers already sized).
    pub fn copy_from(&mut self, other: &KeptDerivative) {
        self.dx.clone_from(&other.dx);
        self.x.clone_from(&other.x);
        self.key = other.key;
    }
}

#[cfg(test)]
mod tests {
    use super::super::super::layout::Layout;
    use super::*;
    use autopilot_law::{Gains, Reference};

    fn key() -> Key {
        Key {
            t_s: 2.5,
            slow_epoch: 7,
            inputs: Inputs::default(),
            law: ControlLaw {
                gains: Gains::default(),
                reference: Reference::default(),
                diffuser_ref: 1.0,
                surface_limit_rad: 0.3,
                max_phi: 1.0,
                layout: Layout {
                    modes: 3,
                    duct: false,
                    actuators: false,
                },
            },
            air: DisturbanceKey {
                sigma_w_bits: 1.5f64.to_bits(),
                seed: 3,
                t0_bits: Some(0.0f64.to_bits()),
            },
        }
    }

    /// A kept value is refused at any other point: another time (1e-6 s later, a thousand
    /// times the round-off it tolerates), state (one entry one ulp off), slow-submodel epoch,
    /// input (its sign bit: -0.0), control law, or turbulence (another seed, intensity or
    /// start: a retune); it is served at its own, and not after `take` or `forget`.
    #[test]
    fn contract_a_stale_key_is_refused() {
        let x = [1.0, 2.0, 3.0];
        let mut kept = KeptDerivative {
            dx: vec![0.5; 3],
            ..KeptDerivative::default()
        };
        kept.keep(key(), &x);
        assert!(kept.holds(&key(), &x));
        let summed = Key {
            t_s: f64::from_bits(2.5f64.to_bits() + 1),
            ..key()
        };
        assert!(
            kept.holds(&summed, &x),
            "a time one ulp off is the same time"
        );
        let later = Key {
            t_s: 2.5 + 1e-6,
            ..key()
        };
        let moved = [1.0, f64::from_bits(2.0f64.to_bits() + 1), 3.0];
        let resolved = Key {
            slow_epoch: 8,
            ..key()
        };
        let mut values = Inputs::default().values();
        values[0] = -0.0;
        let input = Key {
            inputs: Inputs::from_values(&values),
            ..key()
        };
        let mut law = key();
        law.law.max_phi = 0.9;
        let retuned = |f: &dyn Fn(&mut DisturbanceKey)| {
            let mut k = key();
            f(&mut k.air);
            k
        };
        for (k, xs) in [
            (later, x),
            (key(), moved),
            (resolved, x),
            (input, x),
            (law, x),
            (retuned(&|a| a.seed = 4), x),
            (retuned(&|a| a.sigma_w_bits = 2.0f64.to_bits()), x),
            (retuned(&|a| a.t0_bits = Some(2.5f64.to_bits())), x),
            (retuned(&|a| a.t0_bits = None), x),
        ] {
            assert!(!kept.holds(&k, &xs), "{k:?} {xs:?}");
        }
        let mut copy = KeptDerivative::default();
        copy.copy_from(&kept);
        assert!(copy.holds(&key(), &x) && copy.dx == kept.dx);
        assert!(kept.take(&key(), &x));
        assert!(!kept.holds(&key(), &x));
        copy.forget();
        assert!(!copy.holds(&key(), &x));
    }
}
