//! Unit tests of the TPS model: the recovery-temperature heating against its closed form.

use super::*;
use crate::model::config::{parse, DEFAULT_VEHICLE_JSON};

/// The shipped configuration loads and passes its stability check.
#[test]
fn default_config_loads() {
    let th = Thermal::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
    assert!(th.station_count() >= 2);
    assert_eq!(th.layup().layers().len(), 3);
}

/// q = h (T_aw - T_w) and its exact conductance h; a missing station is NaN and refused.
#[test]
fn analytic_recovery_heating() {
    let (h, t_aw) = ([100.0, 200.0], [2000.0, 1500.0]);
    let heating = RecoveryHeating {
        h_w_m2_k: &h,
        t_aw_k: &t_aw,
    };
    assert_eq!(heating.convective_flux_w_m2(1, 1000.0), 200.0 * 500.0);
    assert_eq!(heating.convective_conductance_w_m2_k(0, 1000.0), 100.0);
    assert!(heating.convective_flux_w_m2(2, 1000.0).is_nan());
    let th = Thermal::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
    let mut st = th.initial_state(300.0);
    assert!(th.step(&mut st, 1.0, &heating).is_err()); // 10 stations, 2 entries
}

/// The structure means kept with the state are the layer mean of the innermost layer to
/// the bit: initially, after a step, after a load, and after the data were overwritten in
/// place (then computed afresh).
#[test]
fn kept_structure_means_are_the_layer_means() {
    let th = Thermal::from_config(&parse(DEFAULT_VEHICLE_JSON).unwrap()).unwrap();
    let last = th.layup().layers().len() - 1;
    let check = |st: &ThermalState| {
        for i in 0..th.station_count() {
            let kept = th.structure_mean_temperature_k(st, i).unwrap();
            let fresh = th.layer_mean_temperature_k(st, i, last).unwrap();
            assert_eq!(kept.to_bits(), fresh.to_bits(), "station {i}");
        }
    };
    let mut st = th.initial_state(300.0);
    check(&st);
    let (h, t_aw) = (
        vec![400.0; th.station_count()],
        vec![2500.0; th.station_count()],
    );
    let heating = RecoveryHeating {
        h_w_m2_k: &h,
        t_aw_k: &t_aw,
    };
    th.step(&mut st, 5.0, &heating).unwrap();
    check(&st);
    let n = th.nodes_per_station();
    st.values_mut()[n - 1] += 7.0;
    check(&st);
    let data = st.as_slice().to_vec();
    let mut other = th.initial_state(300.0);
    th.load_state(&mut other, &data).unwrap();
    check(&other);
}
