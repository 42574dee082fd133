//! Dryden turbulence as a function of time: the shaping filters ([`super::dryden`]) advanced
//! on a fixed grid `t0 + k h` by the counter-based generator ([`super::random`]), the value
//! between two grid samples their linear interpolation. Sample k depends only on the seed and
//! k, so the same seed gives the same turbulence whatever the communication steps, the
//! integrator's sub-steps, or a save and restore in between.
//!
//! The samples from the last committed point on are kept in a buffer; what is saved is the
//! grid's origin and the committed sample's index and filter state ([`TurbulenceState`]).

use super::dryden::{DrydenShaping, ShapingState};
use super::random::Stream;

/// Relative distance from a grid point within which a time is taken to lie on it (a time
/// computed as `t0 + n h` by an importer in another order of operations than ours lands a few
/// ulps off the grid point).
const GRID_SNAP: f64 = 1e-9;

/// What of the turbulence evolves: the time of sample 0 (the grid's origin, s), the sample
/// index of the committed point and the filter state there.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TurbulenceState {
    pub t0_s: f64,
    pub index: u64,
    pub filter: ShapingState,
}

/// The turbulence of one simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct Turbulence {
    shaping: DrydenShaping,
    /// Draws of the initial state and of the steps.
    start: Stream,
    steps: Stream,
    state: TurbulenceState,
    /// Filter states of samples `state.index`, `state.index + 1`, ... (the first is
    /// `state.filter`).
    buffer: Vec<ShapingState>,
}

impl Turbulence {
    /// The turbulence of seed `seed` with the filters `shaping`, sample 0 at `t0_s` drawn from
    /// the stationary distribution (the turbulence is stationary from the start).
    pub fn new(shaping: DrydenShaping, seed: u64, t0_s: f64) -> Turbulence {
        let mut t = Turbulence {
            shaping,
            start: Stream::new(seed, 0),
            steps: Stream::new(seed, 1),
            state: TurbulenceState {
                t0_s,
                index: 0,
                filter: [0.0; 3],
            },
            buffer: Vec::new(),
        };
        t.state.filter = t.start_filter();
        t.buffer.push(t.state.filter);
        t
    }

    pub fn shaping(&self) -> &DrydenShaping {
        &self.shaping
    }

    /// The normal deviates that drive the step from sample `k` to `k + 1`.
    fn drive(&self, k: u64) -> [f64; 3] {
        let [a, b] = self.steps.normal_pair(2 * k);
        let [c, _] = self.steps.normal_pair(2 * k + 1);
        [a, b, c]
    }

    /// The grid position of time `t_s`: (index, fraction in [0, 1)), the fraction 0 within
    /// [`GRID_SNAP`] of a grid point; None before sample 0 or not finite.
    fn position(&self, t_s: f64) -> Option<(u64, f64)> {
        let s = (t_s - self.state.t0_s) / self.shaping.h_s;
        let r = s.round();
        let s = if (s - r).abs() <= GRID_SNAP * r.abs().max(1.0) {
            r
        } else {
            s
        };
        (0.0..9.0e15).contains(&s).then(|| {
            let k = s.floor();
            (k as u64, s - k)
        })
    }

    /// The filter state of sample `k` (the buffer extended to it; from sample 0 again when
    /// `k` lies before the committed sample).
    fn sample(&mut self, k: u64) -> ShapingState {
        if k < self.state.index {
            self.state = TurbulenceState {
                t0_s: self.state.t0_s,
                index: 0,
                filter: self.start_filter(),
            };
            self.buffer.clear();
            self.buffer.push(self.state.filter);
        }
        let i = (k - self.state.index) as usize;
        while self.buffer.len() <= i {
            let j = self.state.index + self.buffer.len() as u64 - 1;
            let last = self.buffer[self.buffer.len() - 1];
            let next = self.shaping.step(&last, self.drive(j));
            self.buffer.push(next);
        }
        self.buffer[i]
    }

    /// The initial filter state of this seed.
    fn start_filter(&self) -> ShapingState {
        let [a, b] = self.start.normal_pair(0);
        let [c, _] = self.start.normal_pair(1);
        self.shaping.stationary([a, b, c])
    }

    /// Makes [`Turbulence::value`] answer at every time from the committed sample's to `t_s`.
    pub fn prepare(&mut self, t_s: f64) {
        if let Some((k, _)) = self.position(t_s) {
            self.sample(k + 1);
        }
    }

    /// The (vertical up, longitudinal) turbulence velocities (m/s) at `t_s`, the linear
    /// interpolation of the samples on both sides (0 before sample 0's time); None when `t_s`
    /// lies outside what [`Turbulence::prepare`] made ready.
    pub fn value(&self, t_s: f64) -> Option<[f64; 2]> {
        let Some((k, f)) = self.position(t_s) else {
            return Some([0.0; 2]);
        };
        let i = usize::try_from(k.checked_sub(self.state.index)?).ok()?;
        let a = self.shaping.velocities(self.buffer.get(i)?);
        if f == 0.0 {
            return Some(a);
        }
        let b = self.shaping.velocities(self.buffer.get(i + 1)?);
        Some([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])])
    }

    /// [`Turbulence::value`] at `t_s`, made ready first.
    pub fn at(&mut self, t_s: f64) -> [f64; 2] {
        self.prepare(t_s);
        self.value(t_s).unwrap_or([0.0; 2])
    }

    /// Makes the sample at or before `t_s` the committed one: later calls no earlier than it
    /// are served from there (the buffer before it is dropped).
    pub fn commit(&mut self, t_s: f64) {
        let Some((k, _)) = self.position(t_s) else {
            return;
        };
        let filter = self.sample(k);
        let drop = (k - self.state.index) as usize;
        self.buffer.drain(..drop);
        self.state = TurbulenceState {
            index: k,
            filter,
            ..self.state
        };
    }

    /// The committed point (what a saved state holds).
    pub fn state(&self) -> TurbulenceState {
        self.state
    }

    /// Continues from a committed point `s` (a restored state); an error when its origin or
    /// filter state is not finite.
    pub fn set_state(&mut self, s: TurbulenceState) -> Result<(), String> {
        if !s.filter.iter().all(|v| v.is_finite()) || !s.t0_s.is_finite() || s.index >= 1 << 53 {
            return Err("saved turbulence state is not valid".into());
        }
        self.state = s;
        self.buffer.clear();
        self.buffer.push(s.filter);
        Ok(())
    }
}
