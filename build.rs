//! Build script: `modelDescription.xml` is the single source of truth of the FMU interface.
//!
//! * checks that the XML's GUID is the SHA-256-derived GUID of its own content (see
//!   `packaging/guid.py`), so a changed interface always gets a new GUID;
//! * checks value references (dense per type, from 0, in document order) and that ModelStructure
//!   lists exactly the outputs, derivatives and initial unknowns, with 1-based indices;
//! * checks the `dependencies` of ModelStructure (the one declaration of direct feedthrough, see
//!   [`check_dependencies`]) and generates from them the feedthrough masks the FMI layer uses
//!   to refresh outputs after an input changed and to zero structurally absent partial
//!   derivatives, so the XML and the FMU's behaviour cannot drift apart;
//! * generates the value-reference table `variables.rs` (with the log categories) into OUT_DIR,
//!   through the build helper `fmi_vars` that the autopilot FMU's build script uses too;
//! * generates the model's plain records `records.rs` (`Scenario`, `Inputs`, `Outputs`,
//!   `Tunables`, documented from each variable's description and unit, and `default_scenario()`)
//!   into OUT_DIR, so nothing in `src/` restates the XML by hand;
//! * generates the FMI 3.0 face from the same XML (`fmi_vars::fmi3`): the FMI 3.0 value-reference
//!   table `fmi3_variables.rs` of `src/fmi3` and the FMI 3.0 `fmi3_modelDescription.xml` that
//!   packaging ships in the FMI 3.0 FMU, so both standards have one declaration;
//! * generates the C header of the exported functions with cbindgen into OUT_DIR (a test checks
//!   the committed `include/HypersonicVehicle.h` against it).
//!
//! Over 500 lines: Cargo runs one build script; it checks and generates everything that comes from
//! modelDescription.xml.

use fmi_vars::Var;
use sha2::{Digest, Sha256};
use std::fmt::Write as _;
use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=modelDescription.xml");
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/fmi2");
    println!("cargo:rerun-if-changed=crates/fmi2_export/src/types.rs");
    println!("cargo:rerun-if-changed=crates/fmi2_export/src/entry_points.rs");
    println!("cargo:rerun-if-changed=cbindgen.toml");
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap());
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").unwrap());
    let xml = std::fs::read_to_string(manifest.join("modelDescription.xml"))
        .expect("modelDescription.xml must exist at the crate root");
    let generated = generate_table(&xml).unwrap_or_else(|e| panic!("modelDescription.xml: {e}"));
    std::fs::write(out_dir.join("variables.rs"), generated).unwrap();
    let defaults = scenario_defaults(&xml).unwrap_or_else(|e| panic!("modelDescription.xml: {e}"));
    let records = generate_records(&xml).unwrap_or_else(|e| panic!("modelDescription.xml: {e}"));
    std::fs::write(out_dir.join("records.rs"), records + &defaults).unwrap();
    let (table3, xml3) = fmi_vars::fmi3::generate(&xml, FMI3_GENERATION_TOOL)
        .unwrap_or_else(|e| panic!("modelDescription.xml, FMI 3.0 face: {e}"));
    std::fs::write(out_dir.join("fmi3_variables.rs"), table3).unwrap();
    std::fs::write(out_dir.join("fmi3_modelDescription.xml"), xml3).unwrap();
    generate_header(&manifest, &out_dir);
}

/// The `generationTool` of the FMI 3.0 description.
const FMI3_GENERATION_TOOL: &str =
    "HypersonicVehicle build.rs (fmi_vars::fmi3) from the FMI 2.0 modelDescription.xml";

/// SHA-256 of the XML with the guid attribute emptied, formatted as {8-4-4-4-12}.
fn derived_guid(xml: &str) -> String {
    let start = xml.find("guid=\"").expect("guid attribute") + 6;
    let end = start + xml[start..].find('"').unwrap();
    let blank = format!("{}{}", &xml[..start], &xml[end..]);
    let h: String = Sha256::digest(blank.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

fn generate_table(xml: &str) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    let guid = root.attribute("guid").ok_or("no guid")?;
    let want = derived_guid(xml);
    if guid != want {
        return Err(format!(
            "guid is {guid} but the content gives {want}: run `python3 packaging/guid.py --write`"
        ));
    }
    let vars = fmi_vars::read_vars(&root)?;
    check_structure(&root, &vars)?;
    let feedthrough = check_dependencies(&root, &vars)?;
    let mut out = fmi_vars::render_table(guid, &vars);
    out.push_str(&render_feedthrough(&vars, &feedthrough));
    out.push_str(&fmi_vars::render_log_categories(&root)?);
    out.push_str(&render_bindings(&vars));
    Ok(out)
}

/// `default_scenario()`: the parameters' start values as the model's scenario record, so Rust
/// users and the physics tests run exactly the FMU's defaults.
fn scenario_defaults(xml: &str) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let mut s = String::from(
        "/// The scenario of the FMU parameters' start values (generated from modelDescription.xml).\n\
         pub fn default_scenario() -> Scenario {\n    Scenario {\n",
    );
    for sv in doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
    {
        if sv.attribute("causality") != Some("parameter") {
            continue;
        }
        let name = sv.attribute("name").ok_or("no name")?;
        let t = sv.children().find(|n| n.is_element()).ok_or("no type")?;
        let start = t.attribute("start").ok_or("parameter without start")?;
        let lit = match t.tag_name().name() {
            "Real" => format!("{}_f64", start.parse::<f64>().map_err(|e| e.to_string())?),
            "Integer" => start.to_string(),
            "Boolean" => (start == "true" || start == "1").to_string(),
            _ => format!("{start:?}.to_string()"),
        };
        s.push_str(&format!("        {name}: {lit},\n"));
    }
    s.push_str("    }\n}\n");
    Ok(s)
}

/// Rust type of a variable's value in the plain model structs.
fn model_slot(v: &Var) -> (&'static str, &'static str) {
    match v.ty.as_str() {
        "Real" => ("reals", ""),
        "Integer" => ("integers", ""),
        "Boolean" => ("booleans", ""),
        _ => ("strings", ".clone()"),
    }
}

/// Generates the glue between the value arrays and the model's plain structs
/// `model::vehicle::{Scenario, Inputs, Outputs}`, whose field names are the XML variable names:
/// a variable without its field (or a field without its variable) is a compile error.
fn render_bindings(vars: &[Var]) -> String {
    let mut s = String::new();
    let pick = |c: &[&str]| -> Vec<&Var> {
        vars.iter()
            .filter(|v| c.contains(&v.causality.as_str()))
            .collect()
    };
    s.push_str("/// Parameters as the model's scenario record.\n");
    s.push_str("pub fn scenario_from(reals: &[f64], integers: &[i32], booleans: &[bool], strings: &[String]) -> crate::model::vehicle::Scenario {\n");
    s.push_str("    let _ = (&reals, &integers, &booleans, &strings);\n    crate::model::vehicle::Scenario {\n");
    for v in pick(&["parameter"]) {
        let (arr, conv) = model_slot(v);
        s.push_str(&format!("        {}: {arr}[{}]{conv},\n", v.name, v.vr));
    }
    s.push_str("    }\n}\n");
    s.push_str("/// Inputs as the model's input record.\n");
    s.push_str("pub fn inputs_from(reals: &[f64]) -> crate::model::vehicle::Inputs {\n    crate::model::vehicle::Inputs {\n");
    for v in pick(&["input"]) {
        s.push_str(&format!("        {}: reals[{}],\n", v.name, v.vr));
    }
    s.push_str("    }\n}\n");
    s.push_str("/// Copies the model's outputs and calculated parameters into the value arrays.\n");
    s.push_str("pub fn write_outputs(o: &crate::model::vehicle::Outputs, reals: &mut [f64], integers: &mut [i32], booleans: &mut [bool]) {\n");
    s.push_str("    let _ = (&integers, &booleans);\n");
    for v in pick(&["output", "calculatedParameter"]) {
        let (arr, _) = model_slot(v);
        s.push_str(&format!(
            "    {arr}[{}] = o.{};\n",
            v.vr,
            output_field(&v.name)
        ));
    }
    s.push_str("}\n");
    s
}

fn check_structure(root: &roxmltree::Node, vars: &[Var]) -> Result<(), String> {
    let ms = root
        .children()
        .find(|n| n.has_tag_name("ModelStructure"))
        .ok_or("no ModelStructure")?;
    let list = |tag: &str| -> Vec<usize> {
        ms.children()
            .find(|n| n.has_tag_name(tag))
            .map(|n| {
                n.children()
                    .filter(|u| u.has_tag_name("Unknown"))
                    .map(|u| u.attribute("index").unwrap().parse().unwrap())
                    .collect()
            })
            .unwrap_or_default()
    };
    let idx = |f: &dyn Fn(&Var) -> bool| -> Vec<usize> {
        vars.iter()
            .enumerate()
            .filter(|(_, v)| f(v))
            .map(|(i, _)| i + 1)
            .collect()
    };
    let outputs = idx(&|v| v.causality == "output");
    if list("Outputs") != outputs {
        return Err("ModelStructure/Outputs must list every output, in order (1-based)".into());
    }
    let derivs = idx(&|v| v.derivative.is_some());
    if list("Derivatives") != derivs {
        return Err("ModelStructure/Derivatives must list every derivative variable".into());
    }
    let initial = idx(&|v| v.causality == "output" || v.causality == "calculatedParameter");
    if list("InitialUnknowns") != initial {
        return Err(
            "ModelStructure/InitialUnknowns must list outputs and calculated parameters".into(),
        );
    }
    Ok(())
}

/// The field of `Outputs` a variable reads: `name_3` is element 2 of the array `name`.
fn output_field(name: &str) -> String {
    match name.rsplit_once('_') {
        Some((prefix, n)) if !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) => {
            let i: usize = n.parse().unwrap();
            format!("{prefix}[{}]", i - 1)
        }
        _ => name.to_string(),
    }
}

fn generate_header(manifest: &std::path::Path, out_dir: &std::path::Path) {
    let config =
        cbindgen::Config::from_file(manifest.join("cbindgen.toml")).expect("cbindgen.toml");
    // Only the FMI layer: its C types and the exported functions (the file that
    // `fmi2_export::export_fmi2!` includes in src/fmi2/mod.rs).
    match cbindgen::Builder::new()
        .with_config(config)
        .with_src(manifest.join("crates/fmi2_export/src/types.rs"))
        .with_src(manifest.join("crates/fmi2_export/src/entry_points.rs"))
        .generate()
    {
        Ok(b) => {
            b.write_to_file(out_dir.join("HypersonicVehicle.h"));
        }
        Err(e) => println!("cargo:warning=cbindgen could not generate the header: {e}"),
    }
}

/// Every variable of the XML.
fn read_vars(xml: &str) -> Result<Vec<Var>, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    fmi_vars::read_vars(&doc.root_element())
}

/// The Rust type of a variable in the model's records.
fn rust_type(ty: &str) -> &'static str {
    match ty {
        "Real" => "f64",
        "Integer" => "i32",
        "Boolean" => "bool",
        _ => "String",
    }
}

/// The `///` doc line of a variable: its description and unit.
fn doc_line(v: &Var) -> String {
    let mut d = v.description.trim().trim_end_matches('.').to_string();
    if !v.unit.is_empty() {
        d.push_str(&format!(" [{}]", v.unit));
    }
    format!("    /// {}.\n", d.replace('\n', " "))
}

/// One record: a struct whose fields are the variables of `vars`; a run `name_1..name_N` of
/// one type becomes the array field `name: [T; N]` (element i-1 is variable `name_i`).
fn render_record(name: &str, doc: &str, derives: &str, vars: &[&Var]) -> Result<String, String> {
    let mut s = format!("{doc}#[derive({derives})]\npub struct {name} {{\n");
    let mut i = 0;
    while i < vars.len() {
        let v = vars[i];
        let field = output_field(&v.name);
        if let Some((prefix, _)) = field.split_once('[') {
            let n = vars[i..]
                .iter()
                .take_while(|w| {
                    w.ty == v.ty
                        && output_field(&w.name).split_once('[').map(|p| p.0) == Some(prefix)
                })
                .count();
            for (k, w) in vars[i..i + n].iter().enumerate() {
                if output_field(&w.name) != format!("{prefix}[{k}]") {
                    return Err(format!(
                        "{}: array elements must run {prefix}_1..{prefix}_{n} in order",
                        w.name
                    ));
                }
            }
            s.push_str(&format!(
                "    /// Element i is `{prefix}_{{i+1}}`: {}\n",
                doc_line(v)
                    .trim_start()
                    .trim_start_matches("/// ")
                    .trim_end()
            ));
            s.push_str(&format!("    pub {prefix}: [{}; {n}],\n", rust_type(&v.ty)));
            i += n;
        } else {
            s.push_str(&doc_line(v));
            s.push_str(&format!("    pub {}: {},\n", v.name, rust_type(&v.ty)));
            i += 1;
        }
    }
    s.push_str("}\n");
    Ok(s)
}

/// The model's plain records (see the module doc).
fn generate_records(xml: &str) -> Result<String, String> {
    let vars = read_vars(xml)?;
    let of = |f: &dyn Fn(&Var) -> bool| -> Vec<&Var> { vars.iter().filter(|v| f(v)).collect() };
    let params = of(&|v| v.causality == "parameter");
    let tunables = of(&|v| v.causality == "parameter" && v.variability == "tunable");
    let mut s = String::from("// Generated by build.rs from modelDescription.xml. Do not edit.\n");
    s.push_str(&render_record(
        "Scenario",
        "/// Scenario parameters: the FMU parameters, same names and units.\n",
        "Debug, Clone, PartialEq",
        &params,
    )?);
    s.push_str(&render_record(
        "Inputs",
        "/// Control and disturbance inputs: the FMU inputs, same names and units.\n",
        "Debug, Clone, Copy, PartialEq, Default",
        &of(&|v| v.causality == "input"),
    )?);
    let inputs = of(&|v| v.causality == "input");
    if let Some(v) = inputs.iter().find(|v| v.ty != "Real") {
        return Err(format!(
            "input {} is not a Real (the Inputs record holds f64s)",
            v.name
        ));
    }
    s.push_str(&format!(
        "impl Inputs {{\n    /// The number of inputs.\n    pub const COUNT: usize = {};\n    /// The inputs in declaration order.\n    pub fn values(&self) -> [f64; {0}] {{\n        [{}]\n    }}\n    /// The inputs from their values in declaration order (the inverse of `values`).\n    pub fn from_values(v: &[f64; {0}]) -> Inputs {{\n        Inputs {{ {} }}\n    }}\n}}\n",
        inputs.len(),
        inputs
            .iter()
            .map(|v| format!("self.{}", v.name))
            .collect::<Vec<_>>()
            .join(", "),
        inputs
            .iter()
            .enumerate()
            .map(|(i, v)| format!("{}: v[{i}]", v.name))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    s.push_str(&render_record(
        "Outputs",
        "/// Outputs and calculated parameters: the FMU variables, same names and units.\n",
        "Debug, Clone, PartialEq, Default",
        &of(&|v| v.causality == "output" || v.causality == "calculatedParameter"),
    )?);
    s.push_str(&render_record(
        "Tunables",
        "/// The tunable parameters (variability=\"tunable\"): the ones an importer may change after\n/// initialization.\n",
        "Debug, Clone, Copy, PartialEq",
        &tunables,
    )?);
    s.push_str("impl Scenario {\n    /// The tunable parameters of this scenario.\n    pub fn tunables(&self) -> Tunables {\n        Tunables {\n");
    for v in &tunables {
        s.push_str(&format!("            {0}: self.{0},\n", v.name));
    }
    s.push_str("        }\n    }\n    /// Takes new values of the tunable parameters.\n    pub fn set_tunables(&mut self, t: &Tunables) {\n");
    for v in &tunables {
        s.push_str(&format!("        self.{0} = t.{0};\n", v.name));
    }
    s.push_str("    }\n}\n");
    Ok(s)
}

/// The `dependencies` of one `<Unknown>`: 1-based indices, or an error if the attribute (or its
/// `dependenciesKind` twin) is missing, unsorted, or the kinds do not match in number.
fn unknown_dependencies(u: &roxmltree::Node, section: &str) -> Result<Vec<usize>, String> {
    let index = u.attribute("index").unwrap_or("?");
    let deps = u.attribute("dependencies").ok_or_else(|| {
        format!("{section} index {index}: no dependencies attribute (it would mean all knowns)")
    })?;
    let kinds = u
        .attribute("dependenciesKind")
        .ok_or_else(|| format!("{section} index {index}: dependencies without dependenciesKind"))?;
    let deps: Vec<usize> = deps
        .split_whitespace()
        .map(|d| {
            d.parse()
                .map_err(|_| format!("{section} index {index}: bad index {d:?}"))
        })
        .collect::<Result<_, _>>()?;
    let kinds: Vec<&str> = kinds.split_whitespace().collect();
    if kinds.len() != deps.len() {
        return Err(format!(
            "{section} index {index}: {} dependencies but {} dependenciesKind",
            deps.len(),
            kinds.len()
        ));
    }
    if let Some(k) = kinds.iter().find(|k| **k != "dependent") {
        return Err(format!(
            "{section} index {index}: dependenciesKind {k:?}; this FMU declares only \"dependent\" \
             (its outputs are nonlinear in every input they depend on)"
        ));
    }
    if deps.windows(2).any(|w| w[0] >= w[1]) {
        return Err(format!(
            "{section} index {index}: dependencies must be ascending, without repeats"
        ));
    }
    Ok(deps)
}

/// The dependencies of ModelStructure are this FMU's one declaration of direct feedthrough.
/// Checked here (FMI 2.0.4 section 2.2.8):
/// * every `<Unknown>` carries `dependencies` and `dependenciesKind` explicitly;
/// * in `<Outputs>` and `<Derivatives>` they name inputs only (the knowns of a co-simulation
///   master at a communication point; the FMU's own states stay inside it), 1-based;
/// * a derivative depends on the same inputs in `<Derivatives>` as in `<Outputs>`;
/// * in `<InitialUnknowns>` they name every parameter (conservatively: the trim, and with it
///   every initial value, depends on nearly all of them, and a parameter added later must not be
///   left out) and inputs, and the inputs are exactly the ones of `<Outputs>` (initialization
///   evaluates the same outputs with the same inputs).
///
/// Returns, per variable (document order), the inputs it depends on as a bit mask over the
/// inputs in document order.
fn check_dependencies(root: &roxmltree::Node, vars: &[Var]) -> Result<Vec<u64>, String> {
    let ms = root
        .children()
        .find(|n| n.has_tag_name("ModelStructure"))
        .ok_or("no ModelStructure")?;
    let inputs: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == "input")
        .map(|i| i + 1)
        .collect();
    if inputs.len() > 64 {
        return Err("more than 64 inputs: the feedthrough masks are u64".into());
    }
    let bit = |d: usize| inputs.iter().position(|&i| i == d).map(|k| 1u64 << k);
    let section = |tag: &str| -> Result<Vec<(usize, Vec<usize>)>, String> {
        let Some(n) = ms.children().find(|n| n.has_tag_name(tag)) else {
            return Ok(Vec::new());
        };
        n.children()
            .filter(|u| u.has_tag_name("Unknown"))
            .map(|u| {
                let i: usize = u.attribute("index").unwrap().parse().unwrap();
                Ok((i, unknown_dependencies(&u, tag)?))
            })
            .collect()
    };
    let mut masks = vec![0u64; vars.len()];
    for (i, deps) in section("Outputs")? {
        for &d in &deps {
            let b = bit(d).ok_or_else(|| {
                format!(
                    "Outputs: {} depends on index {d}, which is not an input",
                    vars[i - 1].name
                )
            })?;
            masks[i - 1] |= b;
        }
    }
    for (i, deps) in section("Derivatives")? {
        let m = deps.iter().try_fold(0u64, |m, &d| {
            bit(d).map(|b| m | b).ok_or_else(|| {
                format!(
                    "Derivatives: {} depends on index {d}, not an input",
                    vars[i - 1].name
                )
            })
        })?;
        if vars[i - 1].causality == "output" && m != masks[i - 1] {
            return Err(format!(
                "{}: its dependencies in Derivatives and in Outputs differ",
                vars[i - 1].name
            ));
        }
        masks[i - 1] = m;
    }
    let parameters: Vec<usize> = (0..vars.len())
        .filter(|&i| vars[i].causality == "parameter")
        .map(|i| i + 1)
        .collect();
    for (i, deps) in section("InitialUnknowns")? {
        if let Some(p) = parameters.iter().find(|p| !deps.contains(p)) {
            return Err(format!(
                "InitialUnknowns: {} does not list the parameter {} (index {p}): every initial \
                 unknown depends on every parameter",
                vars[i - 1].name,
                vars[p - 1].name
            ));
        }
        let mut m = 0;
        for &d in &deps {
            let known = vars
                .get(d.wrapping_sub(1))
                .ok_or_else(|| format!("InitialUnknowns: index {d} out of range (1-based)"))?;
            match known.causality.as_str() {
                "parameter" => {}
                "input" => m |= bit(d).unwrap(),
                c => {
                    return Err(format!(
                        "InitialUnknowns: {} depends on {} ({c}), not a parameter or input",
                        vars[i - 1].name,
                        known.name
                    ))
                }
            }
        }
        if m != masks[i - 1] {
            return Err(format!(
                "{}: the inputs of its InitialUnknowns dependencies differ from its Outputs ones",
                vars[i - 1].name
            ));
        }
    }
    Ok(masks)
}

/// `INPUT_REAL_VRS` and the `*_FEEDTHROUGH` masks, indexed by value reference.
fn render_feedthrough(vars: &[Var], masks: &[u64]) -> String {
    let inputs: Vec<&Var> = vars.iter().filter(|v| v.causality == "input").collect();
    let mut s = String::new();
    writeln!(
        s,
        "/// Value references of the inputs (all Real), in document order: bit k of a feedthrough\n\
         /// mask is input k.\npub const INPUT_REAL_VRS: [usize; {}] = {:?};",
        inputs.len(),
        inputs.iter().map(|v| v.vr).collect::<Vec<_>>()
    )
    .unwrap();
    for (ty, up) in [
        ("Real", "REAL"),
        ("Integer", "INTEGER"),
        ("Boolean", "BOOLEAN"),
    ] {
        let of: Vec<u64> = vars
            .iter()
            .zip(masks)
            .filter(|(v, _)| v.ty == ty)
            .map(|(_, m)| *m)
            .collect();
        writeln!(
            s,
            "/// Per {ty} value reference: the inputs it depends on at the same instant (the\n\
             /// ModelStructure `dependencies`, as bits of [`INPUT_REAL_VRS`]).\n\
             pub static {up}_FEEDTHROUGH: [u64; {}] = {of:?};",
            of.len()
        )
        .unwrap();
    }
    s
}
