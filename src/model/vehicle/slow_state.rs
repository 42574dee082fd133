//! The results of the slow submodels that the fast derivative evaluation reads (the latest
//! eigen-solution and the wall temperatures over the present thermal interval), each change
//! marked by a new epoch, and the scratch of a mode re-solution.

use crate::model::aero::WallTemperature;
use crate::model::structure::{ModalDeformation, ModeWork, Modes, TemperatureProfile};

/// Scratch of a mode re-solution inside doStep: structure temperatures, the profile and its
/// points, and the eigen-solution's buffers (allocated at the first re-solution, reused).
#[derive(Debug, Clone, Default)]
pub struct ResolveWork {
    pub(super) temps: Vec<f64>,
    pub(super) points: Vec<(f64, f64, usize)>,
    pub(super) profile: Option<TemperatureProfile>,
    pub(super) modes: ModeWork,
}

/// The results of the slow submodels that the fast derivative evaluation reads. Every change
/// goes through a method that gives the contents a new [`SlowState::epoch`], so that what a
/// work space kept from an evaluation is known to still hold.
#[derive(Debug, Clone)]
pub struct SlowState {
    /// Latest eigen-solution.
    modes: Modes,
    /// Wall temperature for skin friction, by surface and station.
    wall: StationWall,
    /// Scratch of the mode re-solutions (not part of the results).
    resolve: ResolveWork,
    epoch: u64,
}

/// A number no contents of any [`SlowState`] in this process had before.
fn new_epoch() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

impl SlowState {
    /// No modes yet, and the wall `wall`.
    pub fn new(wall: StationWall) -> SlowState {
        SlowState {
            modes: Modes::default(),
            wall,
            resolve: Default::default(),
            epoch: new_epoch(),
        }
    }

    pub fn modes(&self) -> &Modes {
        &self.modes
    }

    pub fn wall(&self) -> &StationWall {
        &self.wall
    }

    /// The wall at the time `t_s` (s), keyed by this state's epoch
    /// ([`WallTemperature::key`]).
    pub fn wall_at(&self, t_s: f64) -> WallAt<'_> {
        WallAt {
            identity: Some(self.epoch),
            ..self.wall.at(t_s)
        }
    }

    /// The deflection of the latest modes with coordinates `eta` (m) and rates `eta_dot`
    /// (m/s), keyed by this state's epoch
    /// ([`BeamDeformation::key`](crate::model::deformation::BeamDeformation::key)).
    pub fn deformation<'a>(&'a self, eta: &'a [f64], eta_dot: &'a [f64]) -> ModalDeformation<'a> {
        ModalDeformation::keyed(&self.modes, eta, eta_dot, self.epoch)
    }

    /// Identity of the contents: equal epochs, equal contents (a clone keeps it; any change
    /// takes a new one).
    pub fn epoch(&self) -> u64 {
        self.epoch
    }

    pub fn set_modes(&mut self, modes: Modes) {
        self.modes = modes;
        self.epoch = new_epoch();
    }

    pub fn set_wall(&mut self, wall: StationWall) {
        self.wall = wall;
        self.epoch = new_epoch();
    }

    /// The wall, to change in place.
    pub fn wall_mut(&mut self) -> &mut StationWall {
        self.epoch = new_epoch();
        &mut self.wall
    }

    /// The modes, to re-solve in place, and the re-solution's scratch.
    pub fn modes_mut(&mut self) -> (&mut Modes, &mut ResolveWork) {
        self.epoch = new_epoch();
        (&mut self.modes, &mut self.resolve)
    }
}

/// Wall temperatures along each surface from its thermal stations (piecewise linear, constant
/// beyond the end stations: the structure's `TemperatureProfile`), and the default where a
/// surface has no station.
#[derive(Debug, Clone, PartialEq)]
pub struct WallField {
    pub upper: Option<TemperatureProfile>,
    pub lower: Option<TemperatureProfile>,
    pub default_k: f64,
    /// (mid-station m, upper K, lower K) of each fuselage panel, from the profiles
    /// ([`WallField::tabulate`]; empty: not tabulated).
    pub panels: Vec<(f64, f64, f64)>,
}

impl WallField {
    /// Fills the panel table at the mid-stations `stations_m` from the profiles (after they
    /// changed; no allocation once it has grown).
    pub fn tabulate(&mut self, stations_m: impl Iterator<Item = f64>) {
        let mut t = std::mem::take(&mut self.panels);
        t.clear();
        t.extend(stations_m.map(|s| (s, self.t_wall_k(true, s), self.t_wall_k(false, s))));
        self.panels = t;
    }
}

impl WallTemperature for WallField {
    fn t_wall_k(&self, upper: bool, s_m: f64) -> f64 {
        let profile = if upper { &self.upper } else { &self.lower };
        profile.as_ref().map_or(self.default_k, |p| p.at(s_m))
    }

    fn t_wall_panel_k(&self, upper: bool, panel: usize, s_m: f64) -> f64 {
        match self.panels.get(panel) {
            Some(&(s, t_upper, t_lower)) if s == s_m => {
                if upper {
                    t_upper
                } else {
                    t_lower
                }
            }
            _ => self.t_wall_k(upper, s_m),
        }
    }
}

/// The wall the aerodynamics sees over one thermal interval: it moves linearly in time from the
/// field at the interval's start (`start`, at `t_start_s`) to the field the conduction has
/// computed for its end (`end`, at `t_start_s + span_s`), so that the wall temperatures, and
/// the skin friction and heating that depend on them, are continuous in time across the
/// thermal updates.
#[derive(Debug, Clone, PartialEq)]
pub struct StationWall {
    pub start: WallField,
    pub end: WallField,
    /// Start (s) and length (s) of the interval; a length that is not positive and finite
    /// holds the start field.
    pub t_start_s: f64,
    pub span_s: f64,
}

impl StationWall {
    /// The same field `field` over the whole interval.
    pub fn steady(field: WallField) -> StationWall {
        StationWall {
            start: field.clone(),
            end: field,
            t_start_s: 0.0,
            span_s: 0.0,
        }
    }

    /// The wall at the time `t_s` (s).
    pub fn at(&self, t_s: f64) -> WallAt<'_> {
        WallAt {
            wall: self,
            frac: interval_fraction(t_s, self.t_start_s, self.span_s),
            identity: None,
        }
    }
}

/// Where `t_s` lies in the interval from `t_start_s` of length `span_s`: 0 at its start, 1 at
/// its end, clamped to [0, 1]; 0 for an interval whose length is not positive and finite.
pub fn interval_fraction(t_s: f64, t_start_s: f64, span_s: f64) -> f64 {
    if span_s > 0.0 && span_s.is_finite() {
        ((t_s - t_start_s) / span_s).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// `a` moved by the fraction `frac` towards `b`: `a` itself (bit for bit) when `b == a` or
/// `frac == 0`.
#[inline]
pub fn blend(a: f64, b: f64, frac: f64) -> f64 {
    a + frac * (b - a)
}

/// A [`StationWall`] at one time.
#[derive(Debug, Clone, Copy)]
pub struct WallAt<'a> {
    wall: &'a StationWall,
    frac: f64,
    /// An identity of the wall's contents given by its owner ([`SlowState::wall_at`]).
    identity: Option<u64>,
}

impl WallTemperature for WallAt<'_> {
    fn t_wall_k(&self, upper: bool, s_m: f64) -> f64 {
        let w = self.wall;
        blend(
            w.start.t_wall_k(upper, s_m),
            w.end.t_wall_k(upper, s_m),
            self.frac,
        )
    }

    fn t_wall_panel_k(&self, upper: bool, panel: usize, s_m: f64) -> f64 {
        let w = self.wall;
        blend(
            w.start.t_wall_panel_k(upper, panel, s_m),
            w.end.t_wall_panel_k(upper, panel, s_m),
            self.frac,
        )
    }

    /// The wall's identity and the bits of the fraction of its interval; none without an
    /// identity.
    fn key(&self, key: &mut Vec<u64>) -> bool {
        key.clear();
        let Some(identity) = self.identity else {
            return false;
        };
        key.push(identity);
        key.push(self.frac.to_bits());
        true
    }
}
