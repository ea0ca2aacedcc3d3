//! Scenes as data: TOML through serde, presets, overrides, loading.
//!
//! A scene is parsed here and validated when it is compiled into a
//! [`crate::model::Model`]; every problem is a [`SceneError`] naming the key.

mod assign;
mod error;
mod overrides;
mod types;

pub use assign::{Assignment, parse_assignment, parse_assignments};
pub use error::{SceneError, or_list};
pub use overrides::Overrides;
pub use types::*;

use std::path::{Path, PathBuf};

/// Presets shipped with the library: `(name, TOML text)`.
pub const PRESETS: &[(&str, &str)] = crate::with_presets!(preset_table);

/// The presets' names, once: `with_presets!(m)` is `m!("deploy", "tug", ...)`,
/// so the table above and every list of them (the FMU's `scene`
/// description) come from here.
#[macro_export]
macro_rules! with_presets {
    ($m:ident) => {
        $m!(
            "deploy",
            "tug",
            "iod",
            "iod_fixed_point",
            "deorbit",
            "envisat",
            "envisat_conical"
        )
    };
}

/// The names as one literal, comma separated: `with_presets!(preset_names)`.
#[macro_export]
macro_rules! preset_names {
    ($first:literal $(, $name:literal)*) => {
        concat!($first $(, ", ", $name)*)
    };
}

/// The table of (name, TOML text) of `with_presets!`.
macro_rules! preset_table {
    ($($name:literal),*) => {
        &[$(($name, include_str!(concat!("presets/", $name, ".toml")))),*]
    };
}
use preset_table;

/// The preset used when a host gives no scene.
pub const DEFAULT_PRESET: &str = "iod";

/// Names of the shipped presets.
pub fn preset_names() -> Vec<&'static str> {
    PRESETS.iter().map(|(n, _)| *n).collect()
}

/// Parse scene TOML; `origin` names the source in error messages.
///
/// Errors name the key path (`bullet[2].node`), what serde or the TOML
/// parser found wrong, and the line and column in `text`.
pub fn parse(text: &str, origin: &str) -> Result<Scene, SceneError> {
    let de = toml::Deserializer::parse(text).map_err(|e| {
        SceneError::new(
            origin,
            format!(
                "invalid TOML: {}{}{}",
                one_line(e.message()),
                // a message that quotes nothing gets the offending text
                if e.message().contains('`') {
                    String::new()
                } else {
                    near(text, e.span())
                },
                at_line(text, e.span())
            ),
        )
    })?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let span = e.inner().span();
        path_error(e, origin, at_line(text, span))
    })
}

/// Parse `text`, then apply `sets` and check the result again: an error in
/// the file keeps its line, one an assignment caused names its key.
pub fn parse_with(text: &str, origin: &str, sets: &[Assignment]) -> Result<Scene, SceneError> {
    let scene = parse(text, origin)?;
    if sets.is_empty() {
        return Ok(scene);
    }
    let mut doc: toml::Table =
        toml::from_str(text).map_err(|e| SceneError::new(origin, one_line(e.message())))?;
    for a in sets {
        assign::apply(&mut doc, a)?;
    }
    serde_path_to_error::deserialize(doc).map_err(|e| path_error(e, origin, String::new()))
}

fn path_error(
    e: serde_path_to_error::Error<toml::de::Error>,
    origin: &str,
    at: String,
) -> SceneError {
    let path = e.path().to_string();
    let path = if path == "." || path.is_empty() {
        origin.to_string()
    } else {
        path
    };
    SceneError::new(path, format!("{}{at}", one_line(e.inner().message())))
}

/// ` at `key`` when the span is a short piece of one line (a duplicate key).
fn near(text: &str, span: Option<std::ops::Range<usize>>) -> String {
    span.and_then(|s| text.get(s))
        .filter(|s| !s.trim().is_empty() && s.len() <= 60 && !s.contains('\n'))
        .map(|s| format!(" at `{}`", s.trim()))
        .unwrap_or_default()
}

/// ` (line L, column C)` of a byte span's start in `text`, 1-based; empty without a span.
fn at_line(text: &str, span: Option<std::ops::Range<usize>>) -> String {
    let Some(span) = span else {
        return String::new();
    };
    let mut start = span.start.min(text.len());
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let before = &text[..start];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    format!(" (line {line}, column {column})")
}

/// Load a scene from a preset name or a file path. A relative path is looked
/// up in `resource_dir` first (the FMU's resources), then the working directory.
pub fn load(source: &str, resource_dir: Option<&Path>) -> Result<Scene, SceneError> {
    load_with(source, resource_dir, &[])
}

/// [`load`], then the assignments `sets` (see [`parse_with`]).
pub fn load_with(
    source: &str,
    resource_dir: Option<&Path>,
    sets: &[Assignment],
) -> Result<Scene, SceneError> {
    if let Some((_, text)) = PRESETS.iter().find(|(n, _)| *n == source) {
        return parse_with(text, &format!("preset {source}"), sets);
    }
    let looks_like_path = source.ends_with(".toml") || source.contains('/');
    if !looks_like_path {
        return Err(SceneError::value(
            "scene",
            format!("\"{source}\""),
            format!(
                "expected a preset ({}) or a path to a .toml file",
                preset_names().join(", ")
            ),
        ));
    }
    let path = resolve(source, resource_dir);
    let text = std::fs::read_to_string(&path).map_err(|e| {
        SceneError::value(
            "scene",
            path.display(),
            format!("cannot read the scene file: {e}"),
        )
    })?;
    parse_with(&text, &path.display().to_string(), sets)
}

fn resolve(source: &str, resource_dir: Option<&Path>) -> PathBuf {
    let p = Path::new(source);
    if p.is_relative()
        && let Some(dir) = resource_dir
    {
        let candidate = dir.join(p);
        if candidate.exists() {
            return candidate;
        }
    }
    p.to_path_buf()
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}
