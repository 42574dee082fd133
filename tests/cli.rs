//! The command-line tool `linear_model` as users expect it: `--help` and a refused unknown or
//! malformed option (clap's message with the usage or the pointer to `--help`, exit status 2), a
//! readable summary by default and JSON records with `--json`.

use std::process::{Command, Output};

fn linear_model(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_linear_model"))
        .args(args)
        .output()
        .expect("linear_model runs")
}

#[test]
fn cli_help_and_refused_options() {
    let help = linear_model(&["--help"]);
    assert!(help.status.success());
    let text = String::from_utf8_lossy(&help.stdout);
    assert!(text.contains("Usage: linear_model") && text.contains("--json"));
    for bad in [
        &["--mahc", "9"][..],
        &["--mach"],
        &["--mach", "fast"],
        &["--piston", "2"],
    ] {
        let out = linear_model(bad);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.starts_with("error:") && err.contains("--help"),
            "{bad:?}: {err}"
        );
        assert!(out.stdout.is_empty(), "{bad:?}: nothing runs");
    }
}

#[test]
fn cli_summary_by_default_and_json_on_request() {
    let summary = linear_model(&["--mach", "8"]);
    assert!(summary.status.success());
    let text = String::from_utf8_lossy(&summary.stdout);
    assert!(text.starts_with("Mach 8.000 at 85000 ft"), "{text}");
    assert!(text.contains("short period") && text.contains("bending 1"));
    let json = linear_model(&["--mach", "8", "--soak", "0", "--json"]);
    assert!(json.status.success());
    let lines: Vec<&str> = std::str::from_utf8(&json.stdout).unwrap().lines().collect();
    assert_eq!(lines.len(), 1, "one record per soak time");
    let rec: serde_json::Value = serde_json::from_str(lines[0]).unwrap();
    assert_eq!(rec["condition"]["mach"], 8.0);
    // 5 rigid-body, 3 modal and 3 modal-rate states, and the default actuators' 3 (the
    // elevator's deflection and rate, the equivalence ratio behind the fuel valve)
    assert_eq!(rec["states"].as_array().unwrap().len(), 14);
}
