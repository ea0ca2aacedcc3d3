//! Writes `modelDescription/modelDescription.xml`,
//! `fmu/documentation/variables.html` and the README's variable section
//! from the plant's variable table.
//! With `--check`, writes nothing and exits 1 when a file is stale.
//!
//! `cargo run --release --example gen_model_description [-- --check]`

use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let check = std::env::args().skip(1).any(|a| a == "--check");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap_or_default();
    let Some(readme) = tethernet::fmi::readme_with_variables(&readme) else {
        eprintln!(
            "gen_model_description: README.md lacks the <!-- variables:begin --> / <!-- variables:end --> markers"
        );
        return ExitCode::FAILURE;
    };
    let files = [
        (
            root.join("modelDescription/modelDescription.xml"),
            tethernet::fmi::model_description(),
        ),
        (
            root.join("fmu/documentation/variables.html"),
            tethernet::fmi::variables_html(),
        ),
        (root.join("README.md"), readme),
    ];
    if fmi2::docs::write_or_check(&files, check, "gen_model_description") {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
