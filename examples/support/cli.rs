//! Command-line options shared by the comparison examples: the configuration (shipped name,
//! `--set section.key=JSON` edits), the piston-theory order and the trim condition.
use HypersonicVehicle::model::atmosphere::us76;
use HypersonicVehicle::model::config::{load_shipped, resolve, DEFAULT_VEHICLE_JSON};
use HypersonicVehicle::model::constants::M_PER_FT;
use HypersonicVehicle::model::vehicle::{default_scenario, Scenario};

/// The parsed options: the resolved configuration and the scenario to trim.
pub struct Case {
    pub doc: serde_json::Value,
    pub scenario: Scenario,
}

/// Parses `--config NAME`, `--set section.key=JSON` (repeatable), `--piston 0|1|3`,
/// `--velocity-ft-s V` (converted with the US 1976 speed of sound) and `--altitude-ft H`;
/// `extra` gets every other `--key value` pair.
pub fn parse(extra: &mut dyn FnMut(&str, &str)) -> Case {
    let mut doc = resolve(DEFAULT_VEHICLE_JSON, &load_shipped).expect("shipped configuration");
    let mut scenario = default_scenario();
    let mut velocity_ft_s = None;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let v = it.next().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--config" => {
                let text = load_shipped(v).expect("vehicle.json or vehicle_published.json");
                doc = resolve(&text, &load_shipped).expect("configuration");
            }
            "--set" => {
                let (path, value) = v.split_once('=').expect("--set section.key=JSON");
                let mut node = &mut doc;
                for k in path.split('.') {
                    node = &mut node[k];
                }
                *node = serde_json::from_str(value).expect("JSON value");
            }
            "--piston" => scenario.piston_theory_order = v.parse().expect("0, 1 or 3"),
            "--velocity-ft-s" => velocity_ft_s = Some(v.parse::<f64>().expect("number")),
            "--altitude-ft" => {
                scenario.trim_altitude = v.parse::<f64>().expect("number") * M_PER_FT
            }
            _ => extra(a, v),
        }
    }
    if let Some(v) = velocity_ft_s {
        let atm = us76(scenario.trim_altitude).expect("altitude");
        scenario.trim_mach = v * M_PER_FT / atm.a_m_s;
    }
    Case { doc, scenario }
}
