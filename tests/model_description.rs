//! The committed `modelDescription.xml` (and the HTML variable list) equal a
//! fresh generation from the variable table, the GUID is stable and well
//! formed, and the XML holds what FMI 2.0 asks: element order of the XSD,
//! unique names and value references, defined units, and a ModelStructure
//! whose Outputs point exactly at the output variables.

use quick_xml::Reader;
use quick_xml::XmlVersion;
use quick_xml::events::Event;
use std::collections::{BTreeMap, HashSet};
use tethernet::fmi::variables::{Causality, VARIABLES};

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn committed_files_equal_a_fresh_generation() {
    let hint = "stale: run `cargo run --release --example gen_model_description`";
    let xml = std::fs::read_to_string(root().join("modelDescription/modelDescription.xml"))
        .expect("committed XML");
    assert!(
        xml == tethernet::fmi::model_description(),
        "modelDescription/modelDescription.xml is {hint}"
    );
    let html = std::fs::read_to_string(root().join("fmu/documentation/variables.html"))
        .expect("committed HTML");
    assert!(
        html == tethernet::fmi::variables_html(),
        "fmu/documentation/variables.html is {hint}"
    );
}

#[test]
fn guid_is_stable_and_well_formed() {
    let g = tethernet::fmi::guid();
    assert_eq!(g, tethernet::fmi::guid());
    let b = g.as_bytes();
    assert_eq!(b.len(), 38, "{g}");
    assert!(b[0] == b'{' && b[37] == b'}', "{g}");
    for (k, &c) in b[1..37].iter().enumerate() {
        if [8, 13, 18, 23].contains(&k) {
            assert_eq!(c, b'-', "{g}");
        } else {
            assert!(c.is_ascii_hexdigit() && !c.is_ascii_uppercase(), "{g}");
        }
    }
    assert!(tethernet::fmi::model_description().contains(&format!("guid=\"{g}\"")));
}

/// One parsed element: name, attributes, depth.
struct Elem {
    name: String,
    attrs: BTreeMap<String, String>,
    depth: usize,
}

fn parse(xml: &str) -> Vec<Elem> {
    let mut r = Reader::from_str(xml);
    let mut out = Vec::new();
    let mut depth = 0;
    loop {
        let (e, opens) = match r.read_event().expect("well-formed XML") {
            Event::Start(e) => (e, true),
            Event::Empty(e) => (e, false),
            Event::End(_) => {
                depth -= 1;
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let attrs = e
            .attributes()
            .map(|a| {
                let a = a.expect("attribute");
                let key = a.key.into_inner().to_string();
                (
                    key,
                    a.normalized_value(XmlVersion::Implicit1_0)
                        .expect("value")
                        .into_owned(),
                )
            })
            .collect();
        out.push(Elem {
            name: e.name().into_inner().to_string(),
            attrs,
            depth,
        });
        if opens {
            depth += 1;
        }
    }
    assert_eq!(depth, 0, "unbalanced XML");
    out
}

#[test]
fn xml_follows_the_fmi2_schema_order_and_the_table() {
    let elems = parse(&tethernet::fmi::model_description());
    let top = &elems[0];
    assert_eq!(top.name, "fmiModelDescription");
    for (k, v) in [
        ("fmiVersion", "2.0"),
        ("modelName", "tethernet"),
        ("variableNamingConvention", "structured"),
        ("numberOfEventIndicators", "0"),
    ] {
        assert_eq!(top.attrs.get(k).map(String::as_str), Some(v), "{k}");
    }
    assert!(top.attrs.contains_key("generationTool"));
    // children of the root in fmi2ModelDescription.xsd order
    let children: Vec<&str> = elems
        .iter()
        .filter(|e| e.depth == 1)
        .map(|e| e.name.as_str())
        .collect();
    assert_eq!(
        children,
        [
            "CoSimulation",
            "UnitDefinitions",
            "TypeDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    let cs = elems.iter().find(|e| e.name == "CoSimulation").unwrap();
    for k in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "canNotUseMemoryManagementFunctions",
    ] {
        assert_eq!(cs.attrs[k], "true", "{k}");
    }
    assert_eq!(cs.attrs["modelIdentifier"], "tethernet");
    let categories: Vec<&str> = elems
        .iter()
        .filter(|e| e.name == "Category")
        .map(|e| e.attrs["name"].as_str())
        .collect();
    assert_eq!(
        categories,
        [
            "logStatusError",
            "logStatusWarning",
            "logEvents",
            "logSolver",
            "logAll"
        ]
    );

    // ScalarVariables: one per table row, in order, unique names and value references
    let svs: Vec<(usize, &Elem)> = elems
        .iter()
        .enumerate()
        .filter(|(_, e)| e.name == "ScalarVariable")
        .collect();
    assert_eq!(svs.len(), VARIABLES.len());
    let (mut names, mut vrs) = (HashSet::new(), HashSet::new());
    let units: HashSet<&str> = elems
        .iter()
        .filter(|e| e.name == "Unit")
        .map(|e| e.attrs["name"].as_str())
        .collect();
    for ((k, sv), v) in svs.iter().zip(VARIABLES) {
        assert_eq!(sv.attrs["name"], v.name);
        assert!(names.insert(v.name), "duplicate name {}", v.name);
        assert!(vrs.insert(v.vr), "duplicate value reference {}", v.vr);
        let ty = &elems[k + 1];
        if let Some(u) = ty.attrs.get("unit") {
            assert!(
                units.contains(u.as_str()),
                "{}: unit {u} not in UnitDefinitions",
                v.name
            );
        }
        match sv.attrs["causality"].as_str() {
            // inputs need a start value and must not carry `initial`
            "input" => assert!(
                ty.attrs.contains_key("start") && !sv.attrs.contains_key("initial"),
                "{}",
                v.name
            ),
            // the integrator's choice is tunable (a host switches it for a
            // long tow), the scene's physics fixed
            "parameter" => assert!(
                sv.attrs["variability"]
                    == if ["solver.method", "solver.step"].contains(&v.name) {
                        "tunable"
                    } else {
                        "fixed"
                    }
                    && sv.attrs["initial"] == "exact"
                    && ty.attrs.contains_key("start"),
                "{}: variability {}",
                v.name,
                sv.attrs["variability"]
            ),
            "output" => assert!(
                sv.attrs["initial"] == "calculated" && !ty.attrs.contains_key("start"),
                "{}",
                v.name
            ),
            c => panic!("{}: unexpected causality {c}", v.name),
        }
        if ty.name == "Integer" || ty.name == "Boolean" {
            assert_ne!(
                sv.attrs["variability"], "continuous",
                "{}: FMI 2.0 forbids continuous {}",
                v.name, ty.name
            );
        }
    }
    // the names the python tests rely on
    for n in [
        "thrust",
        "rcs.force[3]",
        "winch[8].reeled",
        "bullet[8].r_lvlh[3]",
        "chaser.q.w",
        "work.rhs_evals",
        "solver.method",
    ] {
        assert!(names.contains(n), "{n}");
    }
    // ModelStructure: Outputs and InitialUnknowns list exactly the outputs, 1-based
    let expected: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, _)| k + 1)
        .collect();
    let ms = elems
        .iter()
        .position(|e| e.name == "ModelStructure")
        .unwrap();
    let mut lists: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    let mut current = "";
    for e in &elems[ms + 1..] {
        match e.name.as_str() {
            "Outputs" | "InitialUnknowns" => {
                current = if e.name == "Outputs" {
                    "Outputs"
                } else {
                    "InitialUnknowns"
                }
            }
            "Unknown" => lists
                .entry(current)
                .or_default()
                .push(e.attrs["index"].parse().unwrap()),
            other => panic!("unexpected {other} in ModelStructure"),
        }
    }
    assert_eq!(lists["Outputs"], expected);
    assert_eq!(lists["InitialUnknowns"], expected);
}

#[test]
fn readme_variable_section_is_generated_from_the_table() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).expect("README.md");
    let fresh =
        tethernet::fmi::readme_with_variables(&readme).expect("README has the variable markers");
    assert!(
        readme == fresh,
        "README.md's variable section is stale: run `cargo run --release --example gen_model_description`"
    );
    assert!(readme.contains("`rel.distance`") && readme.contains("`winch[8].reeled`"));
}
