//! The build helper both FMUs' build scripts use: reads the `<ModelVariables>` and
//! `<LogCategories>` of a modelDescription.xml (FMI 2.0.4, sections 2.2.7 and 2.2.4) and writes
//! the value-reference table the FMU's crate includes, so no FMU restates its XML by hand.
//!
//! The generated code names `VarInfo`, `Causality` and `Variability` (of
//! `fmi2_export::values`): the including module brings them into scope.

pub mod fmi3;

use std::collections::HashMap;
use std::fmt::Write as _;

/// One `<ScalarVariable>`, as the XML spells it.
#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub description: String,
    /// `Real`, `Integer`, `Boolean` or `String`.
    pub ty: String,
    pub vr: u32,
    pub causality: String,
    pub variability: String,
    pub start: Option<String>,
    pub unit: String,
    /// The 1-based index of the state this variable is the derivative of.
    pub derivative: Option<usize>,
}

/// Every variable in document order, checked: value references dense per type from 0 in
/// document order, a start value on every parameter and input. Defaults as FMI 2.0 gives them
/// (causality local; variability continuous for Reals, discrete otherwise).
pub fn read_vars(root: &roxmltree::Node) -> Result<Vec<Var>, String> {
    let mv = root
        .children()
        .find(|n| n.has_tag_name("ModelVariables"))
        .ok_or("no ModelVariables")?;
    let mut vars = Vec::new();
    let mut next_vr = HashMap::new();
    for sv in mv.children().filter(|n| n.has_tag_name("ScalarVariable")) {
        let name = sv
            .attribute("name")
            .ok_or("variable without name")?
            .to_string();
        let tyn = sv
            .children()
            .find(|n| n.is_element())
            .ok_or("variable without type")?;
        let ty = tyn.tag_name().name().to_string();
        let vr: u32 = sv
            .attribute("valueReference")
            .ok_or("no valueReference")?
            .parse()
            .map_err(|_| format!("{name}: bad valueReference"))?;
        let expect = next_vr.entry(ty.clone()).or_insert(0u32);
        if vr != *expect {
            return Err(format!(
                "{name}: valueReference {vr}, expected {expect} (dense per type)"
            ));
        }
        *expect += 1;
        let causality = sv.attribute("causality").unwrap_or("local").to_string();
        let default_variability = if ty == "Real" {
            "continuous"
        } else {
            "discrete"
        };
        let variability = sv
            .attribute("variability")
            .unwrap_or(default_variability)
            .to_string();
        let start = tyn.attribute("start").map(str::to_string);
        if matches!(causality.as_str(), "parameter" | "input") && start.is_none() {
            return Err(format!("{name}: {causality} needs a start value"));
        }
        let derivative = match tyn.attribute("derivative") {
            Some(d) => Some(d.parse().map_err(|_| format!("{name}: bad derivative"))?),
            None => None,
        };
        vars.push(Var {
            description: sv.attribute("description").unwrap_or("").to_string(),
            name,
            ty,
            vr,
            causality,
            variability,
            start,
            unit: tyn.attribute("unit").unwrap_or("").to_string(),
            derivative,
        });
    }
    Ok(vars)
}

/// The Rust constant name of a variable: `alpha` -> `ALPHA`, `eta[1]` -> `ETA_1_`.
pub fn const_name(name: &str) -> String {
    name.to_uppercase().replace(['.', '[', ']'], "_")
}

fn camel(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// The value-reference table: `GUID`, then per type `N_<TYPE>`, `<TYPE>_VARS`,
/// `<TYPE>_START` (outputs without a start value: zero) and a module of the value references
/// by name (`real::ALPHA`).
pub fn render_table(guid: &str, vars: &[Var]) -> String {
    let mut s = String::new();
    let w = &mut s;
    writeln!(
        w,
        "// Generated from modelDescription.xml by the fmi_vars build helper. Do not edit."
    )
    .unwrap();
    writeln!(
        w,
        "/// GUID of the modelDescription.xml this library was built from."
    )
    .unwrap();
    writeln!(w, "pub const GUID: &str = \"{guid}\";").unwrap();
    for (ty, rust, module) in [
        ("Real", "f64", "real"),
        ("Integer", "i32", "integer"),
        ("Boolean", "bool", "boolean"),
        ("String", "&str", "string"),
    ] {
        let of: Vec<&Var> = vars.iter().filter(|v| v.ty == ty).collect();
        let n = of.len();
        let up = module.to_uppercase();
        writeln!(
            w,
            "/// Number of {ty} variables.\npub const N_{up}: usize = {n};"
        )
        .unwrap();
        writeln!(w, "/// {ty} variables, indexed by value reference.").unwrap();
        writeln!(
            w,
            "#[allow(dead_code)]\npub static {up}_VARS: [VarInfo; {n}] = ["
        )
        .unwrap();
        for v in &of {
            writeln!(
                w,
                "    VarInfo {{ name: \"{}\", vr: {}, causality: Causality::{}, variability: Variability::{}, unit: \"{}\" }},",
                v.name, v.vr, camel(&v.causality), camel(&v.variability), v.unit
            )
            .unwrap();
        }
        writeln!(w, "];").unwrap();
        writeln!(
            w,
            "/// Start values of the {ty} variables (outputs without one: zero)."
        )
        .unwrap();
        writeln!(
            w,
            "#[allow(dead_code)]\npub static {up}_START: [{rust}; {n}] = ["
        )
        .unwrap();
        for v in &of {
            let lit = match (ty, v.start.clone()) {
                ("Real", Some(x)) => format!("{}_f64", x.parse::<f64>().expect("Real start")),
                ("Real", None) => "0.0".into(),
                ("Integer", Some(x)) => x,
                ("Integer", None) => "0".into(),
                ("Boolean", Some(x)) => (x == "true" || x == "1").to_string(),
                ("Boolean", None) => "false".into(),
                (_, Some(x)) => format!("{x:?}"),
                (_, None) => "\"\"".into(),
            };
            writeln!(w, "    {lit},").unwrap();
        }
        writeln!(w, "];").unwrap();
        writeln!(w, "/// Value references of the {ty} variables by name.").unwrap();
        writeln!(w, "#[allow(dead_code)]\npub mod {module} {{").unwrap();
        for v in &of {
            writeln!(
                w,
                "    pub const {}: usize = {};",
                const_name(&v.name),
                v.vr
            )
            .unwrap();
        }
        writeln!(w, "}}").unwrap();
    }
    s
}

/// `LOG_CATEGORIES`: the names of `<LogCategories>`, in document order.
pub fn render_log_categories(root: &roxmltree::Node) -> Result<String, String> {
    let names: Vec<&str> = root
        .children()
        .find(|n| n.has_tag_name("LogCategories"))
        .ok_or("no LogCategories")?
        .children()
        .filter(|n| n.has_tag_name("Category"))
        .map(|n| n.attribute("name").ok_or("Category without name"))
        .collect::<Result<_, _>>()?;
    Ok(format!(
        "/// Log categories declared in `<LogCategories>`, in document order.\npub const LOG_CATEGORIES: [&str; {}] = {:?};\n",
        names.len(),
        names
    ))
}

/// The whole table of an FMU that needs nothing more: its GUID, variables and log categories.
pub fn generate(xml: &str) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    let guid = root.attribute("guid").ok_or("no guid")?;
    let vars = read_vars(&root)?;
    Ok(render_table(guid, &vars) + &render_log_categories(&root)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<fmiModelDescription fmiVersion="2.0" guid="{g}">
      <LogCategories><Category name="logA"/><Category name="logB"/></LogCategories>
      <ModelVariables>
        <ScalarVariable name="k" valueReference="0" causality="parameter" variability="fixed"><Real start="2.5"/></ScalarVariable>
        <ScalarVariable name="y" valueReference="1" causality="output"><Real unit="m"/></ScalarVariable>
        <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed"><Integer start="3"/></ScalarVariable>
      </ModelVariables></fmiModelDescription>"#;

    /// FMI 2.0.4 section 2.2.7: the defaults of causality and variability; dense value
    /// references per type; a parameter needs a start value.
    #[test]
    fn ref_fmi2_variables_read_with_the_standard_defaults() {
        let doc = roxmltree::Document::parse(XML).unwrap();
        let vars = read_vars(&doc.root_element()).unwrap();
        assert_eq!(vars.len(), 3);
        assert_eq!(
            (vars[1].causality.as_str(), vars[1].variability.as_str()),
            ("output", "continuous")
        );
        assert_eq!(vars[1].unit, "m");
        let out = generate(XML).unwrap();
        assert!(out.contains("pub const GUID: &str = \"{g}\";"));
        assert!(out.contains("pub static REAL_START: [f64; 2] = [\n    2.5_f64,\n    0.0,\n];"));
        assert!(out.contains("pub const LOG_CATEGORIES: [&str; 2] = [\"logA\", \"logB\"];"));
        let gap = XML.replace("valueReference=\"1\"", "valueReference=\"2\"");
        assert!(generate(&gap).unwrap_err().contains("dense per type"));
        let no_start = XML.replace("<Real start=\"2.5\"/>", "<Real/>");
        assert!(generate(&no_start)
            .unwrap_err()
            .contains("needs a start value"));
    }
}
