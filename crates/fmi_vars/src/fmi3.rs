//! The FMI 3.0 face of an FMI 2.0 modelDescription.xml: one declaration for both standards.
//! From the FMI 2.0 description (FMI 2.0.4, chapter 2.2) it derives the FMI 3.0 variables
//! (Modelica Association, "Functional Mock-up Interface Specification", version 3.0, 2022,
//! sections 2.4.7 and 2.4.8): their value references, the arrays that replace numbered scalars,
//! and from these both the FMI 3.0 modelDescription.xml and the table the FMU's FMI 3.0 entry
//! points map value references with. Nothing of the FMI 3.0 face is written by hand.
//!
//! * value references: FMI 3.0 wants them unique over all variables, FMI 2.0 only per type;
//!   each FMI 2.0 type keeps its own references shifted by [`BASE`] (Float64 unshifted);
//! * `time`: FMI 3.0 wants exactly one independent variable (section 2.4.7.4); it is
//!   [`TIME_VR`], answered by the export layer from the FMU's clock;
//! * arrays: outputs and calculated parameters named `<base>_1` .. `<base>_n` (n >= 2), of the
//!   same type, causality, variability, initial and units, on consecutive value references and
//!   with the same description but for the number, become one array `<base>` with a
//!   `<Dimension start="n"/>` on the value reference of element 1 (the others are no FMI 3.0
//!   variables);
//! * the model structure: FMI 2.0's indices become FMI 3.0 value references, an array's
//!   elements one entry with the union of their dependencies.

use crate::Var;
use std::collections::HashMap;
use std::fmt::Write as _;

/// The shift of each FMI 2.0 type's value references in FMI 3.0: (FMI 2.0 type, FMI 3.0 type,
/// shift).
pub const BASE: [(&str, &str, u32); 4] = [
    ("Real", "Float64", 0),
    ("Integer", "Int32", 100_000),
    ("Boolean", "Boolean", 200_000),
    ("String", "String", 300_000),
];

/// The value reference of the independent variable `time`.
pub const TIME_VR: u32 = 400_000;

/// One FMI 3.0 variable: a scalar of the FMI 2.0 description, or an array of `len` of its
/// scalars from `first` on.
#[derive(Debug, Clone)]
pub struct Var3 {
    pub name: String,
    pub description: String,
    /// The FMI 3.0 type (`Float64`, `Int32`, `Boolean`, `String`).
    pub ty: &'static str,
    pub vr: u32,
    /// The FMI 2.0 value reference of the (first) element, in its type.
    pub first: u32,
    /// 1 for a scalar, the size for an array.
    pub len: u32,
    /// Index (0-based) of the (first) element in the FMI 2.0 variables.
    pub index: usize,
    pub causality: String,
    pub variability: String,
    /// Whether it has a start value (every element of an array, then): what FMI 3.0 lets an
    /// importer read in Instantiated.
    pub start: bool,
}

fn fmi3_type(ty2: &str) -> Result<(&'static str, u32), String> {
    BASE.iter()
        .find(|(t, _, _)| *t == ty2)
        .map(|(_, t3, b)| (*t3, *b))
        .ok_or_else(|| format!("no FMI 3.0 type for {ty2}"))
}

/// `name_k` -> (`name`, k).
fn numbered(name: &str) -> Option<(&str, u32)> {
    let (base, k) = name.rsplit_once('_')?;
    let k: u32 = k.parse().ok()?;
    (!base.is_empty() && k > 0 && !k.to_string().starts_with('0')).then_some((base, k))
}

/// The description with the whole word `k` replaced by "k".
fn generic_description(d: &str, k: u32) -> String {
    let ks = k.to_string();
    let mut out = Vec::new();
    for w in d.split(' ') {
        let core = w.trim_end_matches([',', ')', '.', ';']);
        if core == ks {
            out.push(format!("k{}", &w[core.len()..]));
        } else {
            out.push(w.to_string());
        }
    }
    out.join(" ")
}

/// The FMI 2.0 type element's attributes (and the variable's `initial`) of one variable.
struct Extra {
    initial: Option<String>,
    attrs: Vec<(String, String)>,
}

/// Attributes of an FMI 2.0 type element that FMI 3.0 writes the same way.
const COPIED: [&str; 8] = [
    "quantity",
    "unit",
    "displayUnit",
    "relativeQuantity",
    "min",
    "max",
    "nominal",
    "unbounded",
];

fn extras(root: &roxmltree::Node) -> Result<Vec<Extra>, String> {
    let mv = root
        .children()
        .find(|n| n.has_tag_name("ModelVariables"))
        .ok_or("no ModelVariables")?;
    let mut out = Vec::new();
    for sv in mv.children().filter(|n| n.has_tag_name("ScalarVariable")) {
        let t = sv.children().find(|n| n.is_element()).ok_or("no type")?;
        if let Some(d) = t.attribute("declaredType") {
            return Err(format!("declaredType {d}: not carried over to FMI 3.0"));
        }
        let attrs = COPIED
            .iter()
            .filter_map(|a| t.attribute(*a).map(|v| (a.to_string(), v.to_string())))
            .collect();
        out.push(Extra {
            initial: sv.attribute("initial").map(str::to_string),
            attrs,
        });
    }
    Ok(out)
}

/// The FMI 3.0 variables of the FMI 2.0 `vars` (document order, `time` not included).
pub fn layout(vars: &[Var], root: &roxmltree::Node) -> Result<Vec<Var3>, String> {
    let ex = extras(root)?;
    let states: Vec<usize> = vars.iter().filter_map(|v| v.derivative).collect();
    let names: std::collections::HashSet<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < vars.len() {
        let v = &vars[i];
        let (ty, base) = fmi3_type(&v.ty)?;
        let mut len = 1;
        let groupable = matches!(v.causality.as_str(), "output" | "calculatedParameter")
            && v.derivative.is_none()
            && !states.contains(&(i + 1));
        if let (true, Some((stem, 1))) = (groupable, numbered(&v.name)) {
            let same = |j: usize| {
                let w = &vars[j];
                let k = (j - i + 1) as u32;
                numbered(&w.name) == Some((stem, k))
                    && w.ty == v.ty
                    && w.vr == v.vr + k - 1
                    && w.causality == v.causality
                    && w.variability == v.variability
                    && w.derivative.is_none()
                    && !states.contains(&(j + 1))
                    && ex[j].initial == ex[i].initial
                    && ex[j].attrs == ex[i].attrs
                    && generic_description(&w.description, k)
                        == generic_description(&v.description, 1)
            };
            while i + len < vars.len() && same(i + len) {
                len += 1;
            }
            if len >= 2 && names.contains(stem) {
                return Err(format!("array {stem} would shadow the variable {stem}"));
            }
        }
        let (name, description) = if len >= 2 {
            let stem = numbered(&v.name).unwrap().0;
            let d = generic_description(&v.description, 1);
            (
                stem.to_string(),
                format!("{d}; array element k = 1 .. {len}"),
            )
        } else {
            (v.name.clone(), v.description.clone())
        };
        out.push(Var3 {
            name,
            description,
            ty,
            vr: base + v.vr,
            first: v.vr,
            len: len as u32,
            index: i,
            causality: v.causality.clone(),
            variability: v.variability.clone(),
            start: vars[i..i + len].iter().all(|w| w.start.is_some()),
        });
        i += len;
    }
    Ok(out)
}

/// The Rust table of the FMI 3.0 entry points: `FMI3_VARS`, sorted by value reference (`time`
/// included), of `fmi3_export::vars::{Var3, Kind}` (the including module brings them into scope).
pub fn render_table(layout: &[Var3]) -> String {
    let mut rows: Vec<(u32, String)> = layout
        .iter()
        .map(|v| {
            let kind = match v.ty {
                "Float64" => "Float64",
                "Int32" => "Int32",
                "Boolean" => "Boolean",
                _ => "String",
            };
            (
                v.vr,
                format!(
                    "    Var3 {{ vr: {}, kind: Kind::{kind}, first: {}, len: {}, name: {:?}, start: {} }},",
                    v.vr, v.first, v.len, v.name, v.start
                ),
            )
        })
        .collect();
    rows.push((
        TIME_VR,
        format!(
            "    Var3 {{ vr: {TIME_VR}, kind: Kind::Time, first: 0, len: 1, name: \"time\", start: false }},"
        ),
    ));
    rows.sort_by_key(|r| r.0);
    let mut s = String::from(
        "// Generated from modelDescription.xml (FMI 2.0) by fmi_vars::fmi3. Do not edit.\n\
         /// The FMI 3.0 variables by value reference (sorted), each onto FMI 2.0 value references.\n",
    );
    writeln!(s, "pub static FMI3_VARS: [Var3; {}] = [", rows.len()).unwrap();
    for (_, r) in rows {
        s.push_str(&r);
        s.push('\n');
    }
    s.push_str("];\n");
    s
}

/// XML attribute text.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// FMI 2.0's start value as FMI 3.0 writes it (Booleans `true`/`false`).
fn start3(ty: &str, s: &str) -> String {
    match (ty, s) {
        ("Boolean", "1") => "true".into(),
        ("Boolean", "0") => "false".into(),
        _ => s.to_string(),
    }
}

/// The capability flags of FMI 2.0's `<CoSimulation>` and their FMI 3.0 names.
const CS_FLAGS: [(&str, &str); 7] = [
    ("needsExecutionTool", "needsExecutionTool"),
    (
        "canBeInstantiatedOnlyOncePerProcess",
        "canBeInstantiatedOnlyOncePerProcess",
    ),
    ("canGetAndSetFMUstate", "canGetAndSetFMUState"),
    ("canSerializeFMUstate", "canSerializeFMUState"),
    (
        "providesDirectionalDerivative",
        "providesDirectionalDerivatives",
    ),
    (
        "providesDirectionalDerivative",
        "providesAdjointDerivatives",
    ),
    (
        "canHandleVariableCommunicationStepSize",
        "canHandleVariableCommunicationStepSize",
    ),
];

/// The dependencies of one unknown: (value reference, kind); None: on everything.
type Dependencies = Vec<(u32, String)>;

/// Copies an element and its children as they are (units, categories, the experiment).
fn copy_element(s: &mut String, n: &roxmltree::Node, indent: usize) {
    let pad = " ".repeat(indent);
    write!(s, "{pad}<{}", n.tag_name().name()).unwrap();
    for a in n.attributes() {
        write!(s, " {}=\"{}\"", a.name(), esc(a.value())).unwrap();
    }
    let kids: Vec<_> = n.children().filter(|c| c.is_element()).collect();
    if kids.is_empty() {
        s.push_str("/>\n");
    } else {
        s.push_str(">\n");
        for k in kids {
            copy_element(s, &k, indent + 2);
        }
        writeln!(s, "{pad}</{}>", n.tag_name().name()).unwrap();
    }
}

/// The FMI 3.0 modelDescription.xml of an FMI 2.0 one (Co-Simulation only).
pub fn render_description(
    xml: &str,
    vars: &[Var],
    layout: &[Var3],
    generation_tool: &str,
) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    let ex = extras(&root)?;
    let child = |tag: &str| root.children().find(|n| n.has_tag_name(tag));
    // FMI 2.0 index (1-based) -> FMI 3.0 value reference.
    let mut vr3_of = HashMap::new();
    for v in layout {
        for k in 0..v.len as usize {
            vr3_of.insert(v.index + k + 1, v.vr);
        }
    }
    let mut s = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"3.0\"",
    );
    for (a, a3) in [
        ("modelName", "modelName"),
        ("guid", "instantiationToken"),
        ("description", "description"),
        ("author", "author"),
        ("version", "version"),
    ] {
        if let Some(v) = root.attribute(a) {
            write!(s, " {a3}=\"{}\"", esc(v)).unwrap();
        }
    }
    writeln!(
        s,
        " generationTool=\"{}\" variableNamingConvention=\"flat\">",
        esc(generation_tool)
    )
    .unwrap();
    let cs = child("CoSimulation").ok_or("no CoSimulation")?;
    write!(
        s,
        "  <CoSimulation modelIdentifier=\"{}\"",
        esc(cs
            .attribute("modelIdentifier")
            .ok_or("no modelIdentifier")?)
    )
    .unwrap();
    for (a2, a3) in CS_FLAGS {
        if let Some(v) = cs.attribute(a2) {
            write!(s, " {a3}=\"{v}\"").unwrap();
        }
    }
    s.push_str(
        " maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" \
         mightReturnEarlyFromDoStep=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" \
         hasEventMode=\"false\" providesEvaluateDiscreteStates=\"false\"/>\n",
    );
    for tag in ["UnitDefinitions", "LogCategories", "DefaultExperiment"] {
        if let Some(n) = child(tag) {
            copy_element(&mut s, &n, 2);
        }
    }
    s.push_str("  <ModelVariables>\n");
    s.push_str(&format!(
        "    <Float64 name=\"time\" valueReference=\"{TIME_VR}\" causality=\"independent\" variability=\"continuous\" description=\"Simulation time\" unit=\"s\"/>\n"
    ));
    for v in layout {
        let v2 = &vars[v.index];
        write!(
            s,
            "    <{} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
            v.ty,
            esc(&v.name),
            v.vr,
            esc(&v.description),
            v.causality,
            v.variability
        )
        .unwrap();
        if let Some(i) = &ex[v.index].initial {
            write!(s, " initial=\"{i}\"").unwrap();
        }
        for (a, val) in &ex[v.index].attrs {
            write!(s, " {a}=\"{}\"", esc(val)).unwrap();
        }
        if let Some(d) = v2.derivative {
            let state = vr3_of
                .get(&d)
                .ok_or_else(|| format!("{}: derivative of no variable", v2.name))?;
            write!(s, " derivative=\"{state}\"").unwrap();
        }
        let starts: Vec<String> = (0..v.len as usize)
            .filter_map(|k| vars[v.index + k].start.as_deref().map(|x| start3(v.ty, x)))
            .collect();
        if !starts.is_empty() && starts.len() != v.len as usize {
            return Err(format!("{}: start values on some elements only", v.name));
        }
        let mut body = String::new();
        if v.ty == "String" {
            for st in &starts {
                writeln!(body, "      <Start value=\"{}\"/>", esc(st)).unwrap();
            }
        } else if !starts.is_empty() {
            write!(s, " start=\"{}\"", esc(&starts.join(" "))).unwrap();
        }
        if v.len > 1 {
            writeln!(body, "      <Dimension start=\"{}\"/>", v.len).unwrap();
        }
        if body.is_empty() {
            s.push_str("/>\n");
        } else {
            write!(s, ">\n{body}    </{}>\n", v.ty).unwrap();
        }
    }
    s.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let ms = child("ModelStructure").ok_or("no ModelStructure")?;
    for (list, tag) in [
        ("Outputs", "Output"),
        ("Derivatives", "ContinuousStateDerivative"),
        ("InitialUnknowns", "InitialUnknown"),
    ] {
        let Some(l) = ms.children().find(|n| n.has_tag_name(list)) else {
            continue;
        };
        // FMI 3.0 value reference -> its dependencies (value reference, kind), in order.
        let mut entries: Vec<(u32, Option<Dependencies>)> = Vec::new();
        for u in l.children().filter(|n| n.has_tag_name("Unknown")) {
            let index: usize = u
                .attribute("index")
                .and_then(|i| i.parse().ok())
                .ok_or("Unknown without index")?;
            let vr = *vr3_of.get(&index).ok_or("Unknown of no variable")?;
            let deps = u.attribute("dependencies").map(|d| {
                let kinds: Vec<&str> = u
                    .attribute("dependenciesKind")
                    .unwrap_or("")
                    .split_whitespace()
                    .collect();
                d.split_whitespace()
                    .enumerate()
                    .map(|(j, i)| {
                        let vr = i.parse().ok().and_then(|i: usize| vr3_of.get(&i).copied());
                        let kind = kinds.get(j).copied().unwrap_or("dependent").to_string();
                        vr.map(|vr| (vr, kind)).ok_or(format!("dependency {i}"))
                    })
                    .collect::<Result<Vec<_>, String>>()
            });
            let deps = deps.transpose()?;
            match entries.iter_mut().find(|(v, _)| *v == vr) {
                Some((_, have)) => match (have.as_mut(), deps) {
                    (Some(h), Some(d)) => {
                        for dep in d {
                            if !h.iter().any(|x| x.0 == dep.0) {
                                h.push(dep);
                            }
                        }
                    }
                    _ => *have = None, // absent: depends on everything
                },
                None => entries.push((vr, deps)),
            }
        }
        for (vr, deps) in entries {
            write!(s, "    <{tag} valueReference=\"{vr}\"").unwrap();
            if let Some(d) = deps {
                let mut seen = Vec::new();
                let d: Vec<_> = d
                    .into_iter()
                    .filter(|x| {
                        let new = !seen.contains(&x.0);
                        seen.push(x.0);
                        new
                    })
                    .collect();
                let refs: Vec<String> = d.iter().map(|x| x.0.to_string()).collect();
                let kinds: Vec<&str> = d.iter().map(|x| x.1.as_str()).collect();
                write!(
                    s,
                    " dependencies=\"{}\" dependenciesKind=\"{}\"",
                    refs.join(" "),
                    kinds.join(" ")
                )
                .unwrap();
            }
            s.push_str("/>\n");
        }
    }
    s.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(s)
}

/// Both FMI 3.0 artefacts of an FMI 2.0 modelDescription.xml: the Rust table and the XML.
pub fn generate(xml: &str, generation_tool: &str) -> Result<(String, String), String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    let vars = crate::read_vars(&root)?;
    let layout = layout(&vars, &root)?;
    let table = render_table(&layout);
    let description = render_description(xml, &vars, &layout, generation_tool)?;
    Ok((table, description))
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
      <CoSimulation modelIdentifier="M" canGetAndSetFMUstate="true" providesDirectionalDerivative="false"/>
      <LogCategories><Category name="logA"/></LogCategories>
      <ModelVariables>
        <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0"/></ScalarVariable>
        <ScalarVariable name="T_1" valueReference="1" causality="output" description="T at station 1, outer"><Real unit="K"/></ScalarVariable>
        <ScalarVariable name="T_2" valueReference="2" causality="output" description="T at station 2, outer"><Real unit="K"/></ScalarVariable>
        <ScalarVariable name="y_1" valueReference="3" causality="output" description="one"><Real/></ScalarVariable>
        <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed"><Integer start="3"/></ScalarVariable>
        <ScalarVariable name="s" valueReference="0" causality="parameter" variability="fixed"><String start="a&amp;b"/></ScalarVariable>
      </ModelVariables>
      <ModelStructure><Outputs>
        <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
        <Unknown index="3" dependencies=""/>
        <Unknown index="4"/>
      </Outputs></ModelStructure></fmiModelDescription>"#;

    /// FMI 3.0 sections 2.4.7-2.4.8: unique value references, one independent variable,
    /// numbered outputs as one array with a Dimension, String starts as Start elements, the
    /// model structure by value reference with an array's dependencies united.
    #[test]
    fn ref_fmi3_description_derived_from_fmi2() {
        let (table, xml) = generate(XML, "test").unwrap();
        assert!(xml.contains(r#"<Float64 name="T" valueReference="1" description="T at station k, outer; array element k = 1 .. 2" causality="output" variability="continuous" unit="K">"#), "{xml}");
        assert!(xml.contains("<Dimension start=\"2\"/>"));
        assert!(
            xml.contains(r#"<Float64 name="y_1" valueReference="3""#),
            "a lone _1 stays"
        );
        assert!(xml.contains(r#"<Int32 name="n" valueReference="100000""#));
        assert!(xml.contains(r#"<Start value="a&amp;b"/>"#));
        assert!(xml.contains(&format!(
            "valueReference=\"{TIME_VR}\" causality=\"independent\""
        )));
        assert!(
            xml.contains(
                r#"<Output valueReference="1" dependencies="0" dependenciesKind="dependent"/>"#
            ),
            "{xml}"
        );
        assert!(xml.contains(r#"<Output valueReference="3"/>"#));
        assert!(xml.contains("canGetAndSetFMUState=\"true\""));
        assert!(table.contains(
            "Var3 { vr: 1, kind: Kind::Float64, first: 1, len: 2, name: \"T\", start: false }"
        ));
        assert!(table.contains(
            "Var3 { vr: 300000, kind: Kind::String, first: 0, len: 1, name: \"s\", start: true }"
        ));
        roxmltree::Document::parse(&xml).expect("well-formed");
    }
}
