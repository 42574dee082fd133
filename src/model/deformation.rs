//! The interface between the structure and the surfaces that ride on it: the aerodynamics asks
//! for the deflection of the beam at a body station, without knowing about modes.

/// Kinematics of the elastic beam at one body station `s` (m aft of the nose).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BeamPoint {
    /// Deflection w (m), positive down (+z body).
    pub w_m: f64,
    /// Slope dw/ds (rad, small-angle).
    pub slope: f64,
    /// Deflection rate dw/dt (m/s).
    pub w_dot_m_s: f64,
    /// Slope rate d(dw/ds)/dt (rad/s).
    pub slope_dot: f64,
}

/// Anything that can tell the elastic deflection of the fuselage beam at a station.
pub trait BeamDeformation {
    /// Beam kinematics at station `s_m` (m aft of the nose, 0 <= s <= length).
    fn at(&self, s_m: f64) -> BeamPoint;

    /// [`BeamDeformation::at`] at each of `stations_m`, into `out` (cleared first; no
    /// allocation once it has grown). Implementations may do it in one pass.
    fn at_each(&self, stations_m: &[f64], out: &mut Vec<BeamPoint>) {
        out.clear();
        out.extend(stations_m.iter().map(|&s| self.at(s)));
    }

    /// Writes into `key` (cleared first) what identifies this deflection everywhere, so that a
    /// result computed from it is reused only where the key is equal; returns false, the
    /// default, when there is no such key: then nothing computed from it is reused.
    fn key(&self, key: &mut Vec<u64>) -> bool {
        key.clear();
        false
    }
}

/// The undeformed (rigid) vehicle.
#[derive(Debug, Clone, Copy, Default)]
pub struct Rigid;

impl BeamDeformation for Rigid {
    fn at(&self, _s_m: f64) -> BeamPoint {
        BeamPoint::default()
    }

    /// The rigid vehicle is one deflection: the empty key.
    fn key(&self, key: &mut Vec<u64>) -> bool {
        key.clear();
        true
    }
}
