//! Physical constants and unit conversions, each with its source. Every other module takes its
//! constants from here.

// ---- Unit conversions (exact by definition unless noted) ----

/// Metres per international foot (exact, 1959 international yard and pound agreement).
pub const M_PER_FT: f64 = 0.3048;
/// Kilograms per slug (= 1 lbf s^2/ft = 4.4482216152605 N / 0.3048 m s^-2).
pub const KG_PER_SLUG: f64 = 14.593_902_937_206_364;
/// Newtons per pound-force (exact: 0.45359237 kg x 9.80665 m/s^2).
pub const N_PER_LBF: f64 = 4.448_221_615_260_5;
/// Pascals per pound-force per square foot.
pub const PA_PER_PSF: f64 = N_PER_LBF / (M_PER_FT * M_PER_FT);
/// Kelvin per degree Rankine (exact).
pub const K_PER_DEG_R: f64 = 5.0 / 9.0;
/// Joules per International Table British thermal unit (exact by definition, 1956).
pub const J_PER_BTU: f64 = 1_055.055_852_62;
/// W/m^2 per BTU/(ft^2 s).
pub const W_M2_PER_BTU_FT2_S: f64 = J_PER_BTU / (M_PER_FT * M_PER_FT);
/// Radians per degree.
pub const RAD_PER_DEG: f64 = std::f64::consts::PI / 180.0;

// ---- Air (US Standard Atmosphere 1976, NOAA-S/T 76-1562) ----

/// Standard gravity g0 (m/s^2), US76 and CGPM 1901 (exact).
pub const G0_M_S2: f64 = 9.806_65;
/// Universal gas constant as US76 defines it, R* (J/(kmol K)).
pub const R_UNIVERSAL_US76: f64 = 8_314.32;
/// Sea-level mean molecular weight of air M0 (kg/kmol), US76.
pub const AIR_MOLAR_MASS_US76: f64 = 28.964_4;
/// Specific gas constant of air R = R*/M0 (J/(kg K)), US76.
pub const R_AIR: f64 = R_UNIVERSAL_US76 / AIR_MOLAR_MASS_US76;
/// Ratio of specific heats of calorically perfect air, US76 (used for the speed of sound).
pub const GAMMA_AIR: f64 = 1.4;
/// Effective earth radius for geopotential altitude r0 (m), US76.
pub const EARTH_RADIUS_US76_M: f64 = 6_356_766.0;

// ---- Spherical earth for the equations of motion ----

/// Earth's gravitational parameter mu (m^3/s^2): 1.40765e16 ft^3/s^2 as used by the AFRL
/// hypersonic vehicle model (Parker et al. 2007), equal to WGS-84's 3.986004418e14 to 5 digits.
pub const EARTH_MU_M3_S2: f64 = 1.407_65e16 * M_PER_FT * M_PER_FT * M_PER_FT;
/// Earth radius R_E (m): 20 925 646 ft as used by the AFRL model (WGS-84 equatorial radius).
pub const EARTH_RADIUS_M: f64 = 20_925_646.0 * M_PER_FT;

// ---- Heat transfer ----

/// Stefan-Boltzmann constant sigma (W/(m^2 K^4)), CODATA 2018 (exact in the 2019 SI).
pub const STEFAN_BOLTZMANN: f64 = 5.670_374_419e-8;

// ---- Hydrogen fuel ----

/// Stoichiometric hydrogen/air mass ratio: 2 H2 + O2 with air of 23.14 % O2 by mass gives
/// 4.032/(32.00/0.2314) = 0.0292 (computed from H2 + air).
pub const H2_STOICH_FUEL_AIR: f64 = 0.0292;
/// Lower heating value of hydrogen (J/kg), 120 MJ/kg (standard data).
pub const H2_LHV_J_KG: f64 = 120.0e6;

// ---- aero ----

/// US76 Sutherland coefficient beta (kg/(m s K^0.5)), NOAA-S/T 76-1562 eq. 51.
pub const SUTHERLAND_BETA_US76: f64 = 1.458e-6;
/// US76 Sutherland constant S (K), NOAA-S/T 76-1562 eq. 51.
pub const SUTHERLAND_S_US76_K: f64 = 110.4;
/// Sutherland coefficient of Bolender 2009, eq. 24 in English units: mu = 2.27e-8 T^1.5 / (T + 198.6)
/// slug/(ft s) with T in degR (the standard English-unit Sutherland fit).
pub const SUTHERLAND_COEFF_BOLENDER_SLUG_FT_S: f64 = 2.27e-8;
/// Sutherland constant of Bolender 2009, eq. 24 (degR).
pub const SUTHERLAND_S_BOLENDER_DEG_R: f64 = 198.6;
/// Wall temperature assumed by Bolender 2009 (a steady-state value Bolender 2009 takes from its own references): 2500 degR.
pub const DEFAULT_WALL_TEMPERATURE_K: f64 = 2500.0 * K_PER_DEG_R;

#[cfg(test)]
mod tests {
    use super::*;

    /// R = 287.053 J/(kg K): US76 Table I, gas constant of air.
    #[test]
    fn ref_air_gas_constant_us76() {
        assert!((R_AIR - 287.053).abs() < 5e-4);
    }

    /// mu and R_E in SI match WGS-84 (3.986004418e14 m^3/s^2, 6 378 137 m).
    #[test]
    fn ref_spherical_earth_matches_wgs84() {
        assert!((EARTH_MU_M3_S2 / 3.986_004_418e14 - 1.0).abs() < 1e-4);
        assert!((EARTH_RADIUS_M - 6_378_137.0).abs() < 1.0);
    }

    /// 1 BTU/ft^2/s = 11 356.5 W/m^2 (NIST SP 811 appendix B).
    #[test]
    fn ref_heat_flux_conversion_nist() {
        assert!((W_M2_PER_BTU_FT2_S / 11_356.53 - 1.0).abs() < 1e-5);
    }
}
