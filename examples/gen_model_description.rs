//! Writes `modelDescription/modelDescription.xml`,
//! `fmu/documentation/variables.html` and the README's variable section
//! from the variable table.
//! With `--check`, writes nothing and exits 1 when either file is stale.
//!
//! `cargo run --release --example gen_model_description [-- --check]`

use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let check = std::env::args().skip(1).any(|a| a == "--check");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap_or_default();
    let mut files = vec![
        (
            root.join("modelDescription/modelDescription.xml"),
            tethernet::fmi::model_description(),
        ),
        (
            root.join("fmu/documentation/variables.html"),
            tethernet::fmi::variables_html(),
        ),
    ];
    match tethernet::fmi::readme_with_variables(&readme) {
        Some(fresh) => files.push((root.join("README.md"), fresh)),
        None => {
            eprintln!(
                "gen_model_description: README.md lacks the <!-- variables:begin --> / <!-- variables:end --> markers"
            );
            return ExitCode::FAILURE;
        }
    }
    let mut stale = false;
    for (path, fresh) in &files {
        let current = std::fs::read_to_string(path).unwrap_or_default();
        if check {
            if &current != fresh {
                eprintln!(
                    "gen_model_description: {} is stale; run `cargo run --release --example gen_model_description`",
                    path.display()
                );
                stale = true;
            }
        } else if &current != fresh {
            if let Err(e) = std::fs::write(path, fresh) {
                eprintln!(
                    "gen_model_description: cannot write {}: {e}",
                    path.display()
                );
                return ExitCode::FAILURE;
            }
            println!("wrote {}", path.display());
        } else {
            println!("{} is up to date", path.display());
        }
    }
    if stale {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
