//! `modelDescription.xml` (FMI 2.0, elements in fmi2ModelDescription.xsd
//! order), the GUID and the HTML variable list, all generated from a
//! model's [`Info`] and its variable table.

use crate::hash::{fnv1a64, fnv1a64_from};
use crate::log::CATEGORIES;
use crate::model::Info;
use crate::variables::{Causality, Initial, Start, Var, VarType, Variability};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use std::fmt::Debug;

/// The interface as text: what the GUID hashes.
fn interface_text<S: Debug>(info: &Info<S>) -> String {
    let mut s = format!("{} FMI 2.0 CS {}\n", info.model_name, info.model_identifier);
    for v in info.variables {
        s += &format!("{v:?}\n");
    }
    s += &format!("{:?}\n{:?}\n", (info.enumerations)(), info.units);
    for c in CATEGORIES {
        s += c.1;
    }
    s
}

/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` from two FNV-1a 64 hashes of the interface.
pub fn guid<S: Debug>(info: &Info<S>) -> String {
    let text = interface_text(info);
    let h1 = fnv1a64(text.as_bytes());
    let h2 = fnv1a64_from(h1 ^ 0x9e37_79b9_7f4a_7c15, text.as_bytes());
    let x = ((h1 as u128) << 64) | h2 as u128;
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        (x >> 96) as u32,
        (x >> 80) as u16,
        (x >> 64) as u16,
        (x >> 48) as u16,
        x & 0xffff_ffff_ffff
    )
}

fn num(x: f64) -> String {
    format!("{x}")
}

struct X(Writer<Vec<u8>>);

impl X {
    fn ev(&mut self, e: Event<'_>) {
        self.0
            .write_event(e)
            .expect("writing to memory cannot fail");
    }
    fn tag<'a>(name: &'a str, attrs: &[(&str, &str)]) -> BytesStart<'a> {
        let mut b = BytesStart::new(name);
        for &a in attrs {
            b.push_attribute(a);
        }
        b
    }
    fn empty(&mut self, name: &str, attrs: &[(&str, &str)]) {
        self.ev(Event::Empty(Self::tag(name, attrs)));
    }
    fn start(&mut self, name: &str, attrs: &[(&str, &str)]) {
        self.ev(Event::Start(Self::tag(name, attrs)));
    }
    fn end(&mut self, name: &str) {
        self.ev(Event::End(BytesEnd::new(name)));
    }
    fn text_elem(&mut self, name: &str, attrs: &[(&str, &str)], text: &str) {
        self.start(name, attrs);
        self.ev(Event::Text(BytesText::new(text)));
        self.end(name);
    }
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

pub(crate) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
        VarType::Enumeration => "Enumeration",
    }
}

pub(crate) fn start_text(s: Start) -> Option<String> {
    match s {
        Start::None => None,
        Start::Real(x) => Some(num(x)),
        Start::Integer(i) => Some(i.to_string()),
        Start::Boolean(b) => Some(b.to_string()),
        Start::String(t) => Some(t.to_string()),
    }
}

fn variable<S>(x: &mut X, v: &Var<S>) {
    let vr = v.vr.to_string();
    let mut attrs = vec![
        ("name", v.name),
        ("valueReference", vr.as_str()),
        ("description", v.description),
        ("causality", causality(v.causality)),
        ("variability", variability(v.variability)),
    ];
    match v.initial {
        Some(Initial::Exact) => attrs.push(("initial", "exact")),
        Some(Initial::Calculated) => attrs.push(("initial", "calculated")),
        None => {}
    }
    x.start("ScalarVariable", &attrs);
    let start = start_text(v.start);
    let mut a: Vec<(&str, &str)> = Vec::new();
    if let Some(t) = v.declared_type {
        a.push(("declaredType", t));
    }
    if !v.unit.is_empty() {
        a.push(("unit", v.unit));
    }
    let bound = |b: Option<f64>| match v.ty {
        VarType::Real => b.map(|b| match b == b.trunc() && b.abs() < 1e15 {
            true => format!("{b}"),
            false => format!("{b:e}"),
        }),
        _ => b.map(|b| format!("{}", b as i64)),
    };
    let (min, max) = (bound(v.range.0), bound(v.range.1));
    if let Some(m) = &min {
        a.push(("min", m));
    }
    if let Some(m) = &max {
        a.push(("max", m));
    }
    if let Some(s) = &start {
        a.push(("start", s));
    }
    x.empty(type_name(v.ty), &a);
    x.end("ScalarVariable");
}

/// The whole `modelDescription.xml`.
pub fn model_description<S: Debug>(info: &Info<S>) -> String {
    let mut x = X(Writer::new_with_indent(Vec::new(), b' ', 2));
    x.ev(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    let guid = guid(info);
    x.start(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", info.model_name),
            ("guid", &guid),
            ("description", info.description),
            ("version", info.version),
            ("generationTool", info.generation_tool),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ],
    );
    co_simulation(&mut x, info.model_identifier);
    unit_definitions(&mut x, info.units);
    type_definitions(&mut x, info);
    x.start("LogCategories", &[]);
    for (_, name, description) in CATEGORIES {
        x.empty("Category", &[("name", name), ("description", description)]);
    }
    x.end("LogCategories");
    let (t0, t1, h) = info.default_experiment;
    x.empty(
        "DefaultExperiment",
        &[
            ("startTime", &num(t0)),
            ("stopTime", &num(t1)),
            ("stepSize", &num(h)),
        ],
    );
    x.start("ModelVariables", &[]);
    for v in info.variables {
        variable(&mut x, v);
    }
    x.end("ModelVariables");
    model_structure(&mut x, info.variables);
    x.end("fmiModelDescription");
    let mut s = String::from_utf8(x.0.into_inner()).expect("UTF-8");
    s.push('\n');
    s
}

/// What the FMU can do as a Co-Simulation slave.
fn co_simulation(x: &mut X, model_identifier: &str) {
    x.empty(
        "CoSimulation",
        &[
            ("modelIdentifier", model_identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    );
}

/// Every unit of the table as SI base-unit exponents.
fn unit_definitions(x: &mut X, units: &[(&str, [i32; 4])]) {
    if units.is_empty() {
        return;
    }
    x.start("UnitDefinitions", &[]);
    for (name, [kg, m, s, rad]) in units {
        x.start("Unit", &[("name", name)]);
        let vals =
            [("kg", *kg), ("m", *m), ("s", *s), ("rad", *rad)].map(|(k, e)| (k, e.to_string()));
        let a: Vec<(&str, &str)> = vals
            .iter()
            .filter(|(_, e)| e != "0")
            .map(|(k, e)| (*k, e.as_str()))
            .collect();
        x.empty("BaseUnit", &a);
        x.end("Unit");
    }
    x.end("UnitDefinitions");
}

/// The model's enumeration types.
fn type_definitions<S>(x: &mut X, info: &Info<S>) {
    let types = (info.enumerations)();
    if types.is_empty() {
        return;
    }
    x.start("TypeDefinitions", &[]);
    for t in &types {
        x.start(
            "SimpleType",
            &[("name", t.name), ("description", t.description)],
        );
        x.start("Enumeration", &[]);
        for (value, name, description) in &t.items {
            x.empty(
                "Item",
                &[
                    ("name", name),
                    ("value", &value.to_string()),
                    ("description", description),
                ],
            );
        }
        x.end("Enumeration");
        x.end("SimpleType");
    }
    x.end("TypeDefinitions");
}

/// Outputs and initial unknowns: every output (all are calculated), by
/// 1-based index. An output is a function of the state at the
/// communication point, not of the inputs set since: `dependencies=""`,
/// so a master sees no algebraic loop through it. Initial unknowns keep
/// the default (they depend on the parameters).
fn model_structure<S>(x: &mut X, variables: &[Var<S>]) {
    let outputs: Vec<String> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, _)| (k + 1).to_string())
        .collect();
    x.start("ModelStructure", &[]);
    x.start("Outputs", &[]);
    for i in &outputs {
        x.empty("Unknown", &[("index", i), ("dependencies", "")]);
    }
    x.end("Outputs");
    x.start("InitialUnknowns", &[]);
    for i in &outputs {
        x.empty("Unknown", &[("index", i)]);
    }
    x.end("InitialUnknowns");
    x.end("ModelStructure");
}

/// A self-contained HTML page listing the variables and the model's further lists.
pub fn variables_html<S: Debug>(info: &Info<S>) -> String {
    let mut x = X(Writer::new_with_indent(Vec::new(), b' ', 1));
    let title = format!("{} FMU: variables", info.model_name);
    x.ev(Event::DocType(BytesText::from_escaped("html")));
    x.start("html", &[("lang", "en")]);
    x.start("head", &[]);
    x.empty("meta", &[("charset", "utf-8")]);
    x.text_elem("title", &[], &title);
    x.end("head");
    x.start("body", &[]);
    x.text_elem("h1", &[], &title);
    x.text_elem(
        "p",
        &[],
        &format!(
            "Generated from the variable table ({}). GUID {}.",
            info.table_source,
            guid(info)
        ),
    );
    for (title, c) in [
        ("Parameters", Causality::Parameter),
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
    ] {
        x.text_elem("h2", &[], title);
        variable_table(&mut x, info.variables, c);
    }
    for (title, items) in (info.html_sections)() {
        x.text_elem("h2", &[], &title);
        x.start("ul", &[]);
        for item in &items {
            x.text_elem("li", &[], item);
        }
        x.end("ul");
    }
    x.end("body");
    x.end("html");
    let mut s = String::from_utf8(x.0.into_inner()).expect("UTF-8");
    s.push('\n');
    s
}

/// The HTML table of the variables of causality `c`.
fn variable_table<S>(x: &mut X, variables: &[Var<S>], c: Causality) {
    x.start("table", &[("border", "1")]);
    x.start("tr", &[]);
    for h in [
        "name",
        "value reference",
        "type",
        "variability",
        "start",
        "unit",
        "description",
    ] {
        x.text_elem("th", &[], h);
    }
    x.end("tr");
    for v in variables.iter().filter(|v| v.causality == c) {
        x.start("tr", &[]);
        let cells = [
            v.name.to_string(),
            v.vr.to_string(),
            type_name(v.ty).to_string(),
            variability(v.variability).to_string(),
            start_text(v.start).unwrap_or_default(),
            v.unit.to_string(),
            v.description.to_string(),
        ];
        for cell in &cells {
            x.text_elem("td", &[], cell);
        }
        x.end("tr");
    }
    x.end("table");
}
