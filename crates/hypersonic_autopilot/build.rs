//! Build script: the value-reference table of `src/variables.rs` generated from this FMU's
//! modelDescription.xml by the workspace's build helper (`fmi_vars`, the vehicle's too), and
//! from the same XML the FMI 3.0 face (`fmi_vars::fmi3`): the table `fmi3_variables.rs` and the
//! FMI 3.0 `fmi3_modelDescription.xml` that packaging ships.

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=modelDescription.xml");
    println!("cargo:rerun-if-changed=build.rs");
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let xml = std::fs::read_to_string(manifest.join("modelDescription.xml"))
        .expect("modelDescription.xml beside Cargo.toml");
    let table = fmi_vars::generate(&xml).unwrap_or_else(|e| panic!("modelDescription.xml: {e}"));
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::write(out.join("variables.rs"), table).unwrap();
    let (table3, xml3) = fmi_vars::fmi3::generate(
        &xml,
        "HypersonicAutopilot build.rs (fmi_vars::fmi3) from the FMI 2.0 modelDescription.xml",
    )
    .unwrap_or_else(|e| panic!("modelDescription.xml, FMI 3.0 face: {e}"));
    std::fs::write(out.join("fmi3_variables.rs"), table3).unwrap();
    std::fs::write(out.join("fmi3_modelDescription.xml"), xml3).unwrap();
}
