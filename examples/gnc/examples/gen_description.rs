//! Writes the controller's `modelDescription.xml`, its HTML variable list
//! and the variable section of its README from its variable table. With
//! `--check`, writes nothing and exits 1 when a file is stale.
//!
//! `cargo run --release -p tethernet-gnc --example gen_description [-- --check]`

use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let check = std::env::args().skip(1).any(|a| a == "--check");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap_or_default();
    let Some(readme) = fmi2::docs::readme_with_variables(&readme, &tethernet_gnc::model::INFO)
    else {
        eprintln!("gen_description: examples/gnc/README.md lacks the variables markers");
        return ExitCode::FAILURE;
    };
    let files = [
        (
            root.join("modelDescription.xml"),
            tethernet_gnc::model_description(),
        ),
        (
            root.join("documentation/variables.html"),
            tethernet_gnc::variables_html(),
        ),
        (root.join("README.md"), readme),
    ];
    if fmi2::docs::write_or_check(&files, check, "gen_description") {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
