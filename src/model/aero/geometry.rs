//! The 2-D outline of the generic vehicle (Doman 2007, slide "Vehicle Configuration") from the
//! `"geometry"` section of the vehicle configuration, with the closure of the profile checked.
//!
//! Frame: station `s` (m) aft of the nose along the body reference line, `z` (m) down from it.
//! **The body reference line** passes through the nose parallel to the engine nacelle: it is the
//! x-axis from which the angle of attack is measured. **The centre of gravity** lies on that line
//! unless `cg_z_ft` says otherwise (positive down); the default puts it there, as the AFRL model's
//! figure does (Bolender 2009, Fig. 1 draws x_B through the nose and the cg).
//!
//! The outline (all straight lines on the rigid vehicle):
//! * upper surface: one line from the nose to the tail, rising at tau_1U to the reference line;
//! * lower forebody: nose to the inlet (s = L_f), falling at tau_1L, ending at z_f = L_f tan tau_1L;
//! * engine: the duct of height h_i below z_f from L_f to L_f + L_n (internal: the scramjet's);
//!   the nacelle underside is a flat plate at z_f + h_i parallel to the reference line;
//! * aftbody ramp: from (L_f + L_n, z_f) rising to the tail, at tau_2 to the upper-surface line
//!   (`ramp_angle_reference = "upper_surface"`, tau_1U + tau_2 to the reference line) or to the
//!   reference line itself (`"body_axis"`). This is an explicit choice because the slide's
//!   tau_2 = 14.4 deg closes the outline only measured from the upper-surface line and with
//!   tau_1L = 6.2 deg (Parker et al. 2007).
//!
//! Closure: the ramp must meet the upper surface at the tail, i.e.
//! L_a tan(ramp) = L tan tau_1U + L_f tan tau_1L within `closure_tolerance_ft`; otherwise
//! `from_config` fails and says which tau_2 would close.

use crate::model::constants::{M_PER_FT, RAD_PER_DEG};
use crate::model::error::{ModelError, ModelResult};
use serde::Deserialize;

/// How `aftbody_ramp_angle_deg` is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RampAngleReference {
    /// tau_2 is measured from the upper-surface line: ramp = tau_1U + tau_2 to the body axis.
    UpperSurface,
    /// tau_2 is measured from the body reference line.
    BodyAxis,
}

/// An all-moving flat control surface hinged at mid-chord (config, English units).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlateConfig {
    #[serde(default)]
    pub about: Option<String>,
    /// Include the surface (the elevator must be enabled; the canard is optional).
    pub enabled: bool,
    /// Chord (ft).
    pub chord_ft: f64,
    /// Hinge (mid-chord) station aft of the nose (ft).
    pub hinge_station_ft: f64,
    /// Hinge position below the body reference line (ft, positive down).
    pub hinge_z_ft: f64,
}

/// The `"geometry"` section.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometryConfig {
    #[serde(default)]
    pub about: Option<String>,
    pub length_ft: f64,
    pub forebody_length_ft: f64,
    pub engine_length_ft: f64,
    pub aftbody_length_ft: f64,
    pub upper_forebody_angle_deg: f64,
    pub lower_forebody_angle_deg: f64,
    pub aftbody_ramp_angle_deg: f64,
    pub ramp_angle_reference: RampAngleReference,
    pub closure_tolerance_ft: f64,
    pub inlet_height_ft: f64,
    pub cg_station_ft: f64,
    pub cg_z_ft: f64,
    pub elevator: PlateConfig,
    pub canard: PlateConfig,
}

/// A flat control surface in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plate {
    /// Chord (m).
    pub chord_m: f64,
    /// Hinge station (m aft of the nose).
    pub hinge_s_m: f64,
    /// Hinge below the reference line (m).
    pub hinge_z_m: f64,
}

/// The rigid outline in SI (m, rad).
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    pub length_m: f64,
    pub forebody_m: f64,
    pub engine_m: f64,
    pub aftbody_m: f64,
    /// tau_1U (rad).
    pub tau_upper_rad: f64,
    /// tau_1L (rad).
    pub tau_lower_rad: f64,
    /// Aftbody ramp angle to the body reference line (rad).
    pub ramp_rad: f64,
    pub inlet_height_m: f64,
    /// Nominal cg station (m); the aerodynamics takes the current one as an input.
    pub cg_station_m: f64,
    /// cg below the reference line (m).
    pub cg_z_m: f64,
    pub elevator: Plate,
    pub canard: Option<Plate>,
}

/// Which part of the outline a station belongs to on the lower side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LowerPart {
    Forebody,
    Nacelle,
    Aftbody,
}

impl Geometry {
    /// Converts and validates the configuration, checking the closure of the outline.
    pub fn from_config(c: &GeometryConfig) -> ModelResult<Geometry> {
        let lengths = [
            ("length_ft", c.length_ft),
            ("forebody_length_ft", c.forebody_length_ft),
            ("engine_length_ft", c.engine_length_ft),
            ("aftbody_length_ft", c.aftbody_length_ft),
        ];
        for (k, v) in lengths {
            positive(k, v)?;
        }
        let sum = c.forebody_length_ft + c.engine_length_ft + c.aftbody_length_ft;
        if (sum - c.length_ft).abs() > 1e-9 * c.length_ft {
            return Err(cfg(format!(
                "forebody + engine + aftbody lengths ({sum} ft) differ from length_ft ({})",
                c.length_ft
            )));
        }
        for (k, v) in [
            ("upper_forebody_angle_deg", c.upper_forebody_angle_deg),
            ("lower_forebody_angle_deg", c.lower_forebody_angle_deg),
            ("aftbody_ramp_angle_deg", c.aftbody_ramp_angle_deg),
        ] {
            if !(v.is_finite() && (0.0..45.0).contains(&v)) {
                return Err(cfg(format!("geometry.{k} must be in [0, 45) deg, got {v}")));
            }
        }
        for (k, v) in [
            ("inlet_height_ft", c.inlet_height_ft),
            ("closure_tolerance_ft", c.closure_tolerance_ft),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(cfg(format!(
                    "geometry.{k} must be finite and >= 0, got {v}"
                )));
            }
        }
        if !(c.cg_station_ft.is_finite() && c.cg_station_ft > 0.0 && c.cg_station_ft < c.length_ft)
        {
            return Err(cfg(format!(
                "geometry.cg_station_ft must lie on the body, got {}",
                c.cg_station_ft
            )));
        }
        if !c.cg_z_ft.is_finite() {
            return Err(cfg("geometry.cg_z_ft is not finite".into()));
        }
        let tau_u = c.upper_forebody_angle_deg * RAD_PER_DEG;
        let tau_l = c.lower_forebody_angle_deg * RAD_PER_DEG;
        let tau_2 = c.aftbody_ramp_angle_deg * RAD_PER_DEG;
        let ramp = match c.ramp_angle_reference {
            RampAngleReference::UpperSurface => tau_u + tau_2,
            RampAngleReference::BodyAxis => tau_2,
        };
        // Closure at the tail: the ramp rises from z_f to the upper surface.
        let rise_needed = c.length_ft * tau_u.tan() + c.forebody_length_ft * tau_l.tan();
        let gap_ft = c.aftbody_length_ft * ramp.tan() - rise_needed;
        if gap_ft.abs() > c.closure_tolerance_ft {
            let closing = (rise_needed / c.aftbody_length_ft).atan()
                - match c.ramp_angle_reference {
                    RampAngleReference::UpperSurface => tau_u,
                    RampAngleReference::BodyAxis => 0.0,
                };
            return Err(cfg(format!(
                "the outline does not close: the aftbody ramp misses the tail by {gap_ft:.4} ft \
                 (tolerance {} ft); aftbody_ramp_angle_deg = {:.4} would close it",
                c.closure_tolerance_ft,
                closing / RAD_PER_DEG
            )));
        }
        let elevator = plate("elevator", &c.elevator, c.length_ft)?.ok_or_else(|| {
            cfg("geometry.elevator.enabled must be true (the vehicle needs it)".into())
        })?;
        let canard = plate("canard", &c.canard, c.length_ft)?;
        Ok(Geometry {
            length_m: c.length_ft * M_PER_FT,
            forebody_m: c.forebody_length_ft * M_PER_FT,
            engine_m: c.engine_length_ft * M_PER_FT,
            aftbody_m: c.aftbody_length_ft * M_PER_FT,
            tau_upper_rad: tau_u,
            tau_lower_rad: tau_l,
            ramp_rad: ramp,
            inlet_height_m: c.inlet_height_ft * M_PER_FT,
            cg_station_m: c.cg_station_ft * M_PER_FT,
            cg_z_m: c.cg_z_ft * M_PER_FT,
            elevator,
            canard,
        })
    }

    /// Station of the engine exit / start of the aftbody ramp (m).
    pub fn exit_station_m(&self) -> f64 {
        self.forebody_m + self.engine_m
    }

    /// Depth of the lower forebody's end (the inlet ramp corner) below the reference line (m).
    pub fn z_inlet_m(&self) -> f64 {
        self.forebody_m * self.tau_lower_rad.tan()
    }

    /// Rigid upper surface: z (m) at station s, and its downward inclination (rad).
    pub fn upper(&self, s_m: f64) -> (f64, f64) {
        (-s_m * self.tau_upper_rad.tan(), -self.tau_upper_rad)
    }

    /// Which lower part holds station `s_m`.
    pub fn lower_part(&self, s_m: f64) -> LowerPart {
        if s_m < self.forebody_m {
            LowerPart::Forebody
        } else if s_m < self.exit_station_m() {
            LowerPart::Nacelle
        } else {
            LowerPart::Aftbody
        }
    }

    /// Rigid lower surface: z (m) at station s, and its downward inclination (rad).
    pub fn lower(&self, s_m: f64) -> (f64, f64) {
        match self.lower_part(s_m) {
            LowerPart::Forebody => (s_m * self.tau_lower_rad.tan(), self.tau_lower_rad),
            LowerPart::Nacelle => (self.z_inlet_m() + self.inlet_height_m, 0.0),
            LowerPart::Aftbody => (
                self.z_inlet_m() - (s_m - self.exit_station_m()) * self.ramp_rad.tan(),
                -self.ramp_rad,
            ),
        }
    }
}

fn plate(name: &str, p: &PlateConfig, length_ft: f64) -> ModelResult<Option<Plate>> {
    if !p.enabled {
        return Ok(None);
    }
    positive(&format!("{name}.chord_ft"), p.chord_ft)?;
    if !(p.hinge_station_ft.is_finite()
        && p.hinge_station_ft > 0.0
        && p.hinge_station_ft <= length_ft)
    {
        return Err(cfg(format!(
            "geometry.{name}.hinge_station_ft must lie on the body (0, {length_ft}], got {}",
            p.hinge_station_ft
        )));
    }
    if !p.hinge_z_ft.is_finite() {
        return Err(cfg(format!("geometry.{name}.hinge_z_ft is not finite")));
    }
    Ok(Some(Plate {
        chord_m: p.chord_ft * M_PER_FT,
        hinge_s_m: p.hinge_station_ft * M_PER_FT,
        hinge_z_m: p.hinge_z_ft * M_PER_FT,
    }))
}

fn positive(key: &str, v: f64) -> ModelResult<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(cfg(format!(
            "geometry.{key} must be finite and > 0, got {v}"
        )))
    }
}

fn cfg(m: String) -> ModelError {
    ModelError::Config(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::config::default_section;

    fn default_geometry() -> Geometry {
        Geometry::from_config(&default_section::<GeometryConfig>("geometry").unwrap()).unwrap()
    }

    /// Doman 2007 outline: L = 100 ft with 47/20/33 ft sections, tau_1U = 3 deg: the upper surface
    /// is 100 tan 3 deg = 5.2408 ft above the reference line at the tail, the inlet corner
    /// 47 tan 6 deg = 4.9399 ft below it, the cowl lip 3.5 ft lower.
    #[test]
    fn ref_doman_2007_outline() {
        const ROUNDING_TOL_FT: f64 = 1e-4;
        let g = default_geometry();
        let ft = |m: f64| m / M_PER_FT;
        assert!((ft(g.length_m) - 100.0).abs() < 1e-12);
        assert!((ft(g.upper(g.length_m).0) + 5.2408).abs() < ROUNDING_TOL_FT);
        assert!((ft(g.z_inlet_m()) - 4.9399).abs() < ROUNDING_TOL_FT);
        assert!((ft(g.lower(50.0 * M_PER_FT).0) - 8.4399).abs() < ROUNDING_TOL_FT);
        // the ramp meets the upper surface at the tail (the closure)
        let tail = g.length_m * (1.0 - 1e-12);
        assert!((ft(g.lower(tail).0 - g.upper(tail).0)).abs() < 1e-3);
        assert_eq!(g.lower_part(10.0), LowerPart::Forebody);
        assert_eq!(g.lower_part(50.0 * M_PER_FT), LowerPart::Nacelle);
        assert_eq!(g.lower_part(80.0 * M_PER_FT), LowerPart::Aftbody);
        assert!(g.canard.is_none());
    }

    /// Sections that do not add up to the length, or a disabled elevator, are refused.
    #[test]
    fn contract_inconsistent_config_refused() {
        let mut c = default_section::<GeometryConfig>("geometry").unwrap();
        c.engine_length_ft = 21.0;
        assert!(matches!(
            Geometry::from_config(&c),
            Err(ModelError::Config(_))
        ));
        let mut c = default_section::<GeometryConfig>("geometry").unwrap();
        c.elevator.enabled = false;
        assert!(matches!(
            Geometry::from_config(&c),
            Err(ModelError::Config(_))
        ));
        let mut c = default_section::<GeometryConfig>("geometry").unwrap();
        c.ramp_angle_reference = RampAngleReference::BodyAxis;
        assert!(matches!(
            Geometry::from_config(&c),
            Err(ModelError::Config(_))
        ));
        c.aftbody_ramp_angle_deg = 17.1453;
        assert!(Geometry::from_config(&c).is_ok());
    }
}
