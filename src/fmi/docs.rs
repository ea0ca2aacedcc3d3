//! The variable list as Markdown, for the README section between the
//! `<!-- variables:begin -->` and `<!-- variables:end -->` markers; written
//! by `examples/gen_model_description.rs` from the same table as the XML.

use super::variables::{Causality, VARIABLES, solver_methods};
use super::xml::{start_text, type_name, variability};

/// Markdown tables of parameters, inputs and outputs.
pub fn variables_markdown() -> String {
    let mut s = String::from(
        "Generated from the variable table (`src/fmi/variables.rs`); do not edit by hand.\n",
    );
    for (title, c) in [
        ("Parameters", Causality::Parameter),
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
    ] {
        s += &format!(
            "\n**{title}**\n\n| name | type | variability | start | unit | description |\n|---|---|---|---|---|---|\n"
        );
        for v in VARIABLES.iter().filter(|v| v.causality == c) {
            s += &format!(
                "| `{}` | {} | {} | {} | {} | {} |\n",
                v.name,
                type_name(v.ty),
                variability(v.variability),
                start_text(v.start).unwrap_or_default(),
                v.unit,
                v.description.replace('|', "\\|")
            );
        }
    }
    s += "\n`solver.method`: ";
    s += &solver_methods()
        .iter()
        .map(|(v, n, _)| format!("{v} = {n}"))
        .collect::<Vec<_>>()
        .join(", ");
    s += "\n";
    s
}

/// `readme` with the marker section replaced by the fresh list; `None`
/// when the markers are missing.
pub fn readme_with_variables(readme: &str) -> Option<String> {
    const BEGIN: &str = "<!-- variables:begin -->";
    const END: &str = "<!-- variables:end -->";
    let a = readme.find(BEGIN)? + BEGIN.len();
    let b = readme[a..].find(END)? + a;
    Some(format!(
        "{}\n{}{}",
        &readme[..a],
        variables_markdown(),
        &readme[b..]
    ))
}
