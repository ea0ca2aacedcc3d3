//! The variable list as Markdown, for a README section between the
//! `<!-- variables:begin -->` and `<!-- variables:end -->` markers, from
//! the same table as the XML.

use crate::model::Info;
use crate::variables::Causality;
use crate::xml::{start_text, type_name, variability};

/// Markdown tables of parameters, inputs and outputs, and the enumerations.
pub fn variables_markdown<S>(info: &Info<S>) -> String {
    let mut s = format!(
        "Generated from the variable table (`{}`); do not edit by hand.\n",
        info.table_source
    );
    for (title, c) in [
        ("Parameters", Causality::Parameter),
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
    ] {
        s += &format!(
            "\n**{title}**\n\n| name | type | variability | start | unit | description |\n|---|---|---|---|---|---|\n"
        );
        for v in info.variables.iter().filter(|v| v.causality == c) {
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
    for t in (info.enumerations)() {
        let users: Vec<String> = info
            .variables
            .iter()
            .filter(|v| v.declared_type == Some(t.name))
            .map(|v| format!("`{}`", v.name))
            .collect();
        s += &format!("\n{}: ", users.join(", "));
        s += &t
            .items
            .iter()
            .map(|(v, n, _)| format!("{v} = {n}"))
            .collect::<Vec<_>>()
            .join(", ");
        s += "\n";
    }
    s
}

/// `readme` with the marker section replaced by the fresh list; `None`
/// when the markers are missing.
pub fn readme_with_variables<S>(readme: &str, info: &Info<S>) -> Option<String> {
    const BEGIN: &str = "<!-- variables:begin -->";
    const END: &str = "<!-- variables:end -->";
    let a = readme.find(BEGIN)? + BEGIN.len();
    let b = readme[a..].find(END)? + a;
    Some(format!(
        "{}\n{}{}",
        &readme[..a],
        variables_markdown(info),
        &readme[b..]
    ))
}

/// Write each (path, fresh text) that differs, or with `check` only report
/// the stale ones; `tool` names the program in its messages. Returns
/// whether every file is (now) fresh.
pub fn write_or_check(files: &[(std::path::PathBuf, String)], check: bool, tool: &str) -> bool {
    let mut fresh_all = true;
    for (path, fresh) in files {
        let current = std::fs::read_to_string(path).unwrap_or_default();
        if &current == fresh {
            println!("{} is up to date", path.display());
        } else if check {
            eprintln!(
                "{tool}: {} is stale; run it without --check",
                path.display()
            );
            fresh_all = false;
        } else if let Err(e) = std::fs::write(path, fresh) {
            eprintln!("{tool}: cannot write {}: {e}", path.display());
            fresh_all = false;
        } else {
            println!("wrote {}", path.display());
        }
    }
    fresh_all
}
