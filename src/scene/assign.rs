//! Scene assignments `key.path=VALUE`: the CLI's `--set` and the FMU's
//! `scene.set`, applied to the scene's TOML before it is deserialised, so an
//! assigned value gets the same checks and messages as one in the file.

use super::SceneError;
use toml::{Table, Value};

/// One assignment: a dotted key path (`bullet[2].speed_m_s`, 0-based like
/// the scene's error messages) and a TOML value.
#[derive(Debug, Clone, PartialEq)]
pub struct Assignment {
    /// Key path as written.
    pub path: String,
    /// The value; text that is no TOML value is taken as a string (`method=dopri5`).
    pub value: Value,
}

/// One step of a key path: a table key, optionally indexing an array of tables.
#[derive(Debug, PartialEq)]
struct Step<'a> {
    key: &'a str,
    index: Option<usize>,
}

/// Assignments separated by `;` or new lines; blank items are skipped.
pub fn parse_assignments(text: &str) -> Result<Vec<Assignment>, SceneError> {
    text.split([';', '\n'])
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(parse_assignment)
        .collect()
}

/// `key.path=VALUE`.
pub fn parse_assignment(item: &str) -> Result<Assignment, SceneError> {
    let Some((path, value)) = item.split_once('=') else {
        return Err(SceneError::value(
            "scene.set",
            format!("\"{item}\""),
            "expected key.path=VALUE",
        ));
    };
    let path = path.trim().to_string();
    steps(&path)?;
    let value = value.trim();
    if value.is_empty() {
        return Err(SceneError::value(
            &path,
            "(nothing)",
            "expected a value after `=`",
        ));
    }
    let value = toml::from_str::<Table>(&format!("v = {value}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| Value::String(value.to_string()));
    Ok(Assignment { path, value })
}

fn steps(path: &str) -> Result<Vec<Step<'_>>, SceneError> {
    let bad = |why: &str| SceneError::value("scene.set", format!("\"{path}\""), why.to_string());
    path.split('.')
        .map(|part| {
            let (key, index) = match part.split_once('[') {
                None => (part, None),
                Some((key, rest)) => {
                    let i = rest
                        .strip_suffix(']')
                        .and_then(|i| i.parse::<usize>().ok())
                        .ok_or_else(|| bad("expected key[INDEX] with a whole INDEX >= 0"))?;
                    (key, Some(i))
                }
            };
            let plain = |c: char| c.is_ascii_alphanumeric() || c == '_';
            if key.is_empty() || !key.chars().all(plain) {
                return Err(bad(
                    "expected a dotted key path such as net.mesh_m or bullet[0].speed_m_s",
                ));
            }
            Ok(Step { key, index })
        })
        .collect()
}

/// Set `a.path` in `doc`, creating missing tables; an index past the end of
/// an array, or a path through a value that is not a table, is an error.
pub fn apply(doc: &mut Table, a: &Assignment) -> Result<(), SceneError> {
    let steps = steps(&a.path)?;
    let (last, through) = steps.split_last().expect("a path has a step");
    let mut table = doc;
    for (k, s) in through.iter().enumerate() {
        let here = || path_of(&steps[..=k]);
        let entry = table
            .entry(s.key.to_string())
            .or_insert_with(|| Value::Table(Table::new()));
        let entry = match s.index {
            None => entry,
            Some(i) => element(entry, i, &here())?,
        };
        table = match entry {
            Value::Table(t) => t,
            other => {
                return Err(SceneError::value(
                    here(),
                    other,
                    "is not a table, so it has no keys to set",
                ));
            }
        };
    }
    match last.index {
        None => {
            table.insert(last.key.to_string(), a.value.clone());
        }
        Some(i) => {
            let entry = table.get_mut(last.key).ok_or_else(|| {
                SceneError::new(&a.path, format!("the scene has no `{}` to index", last.key))
            })?;
            *element(entry, i, &a.path)? = a.value.clone();
        }
    }
    Ok(())
}

/// Element `i` of the array `v`.
fn element<'v>(v: &'v mut Value, i: usize, path: &str) -> Result<&'v mut Value, SceneError> {
    let Value::Array(items) = v else {
        return Err(SceneError::value(
            path,
            &*v,
            "is not an array, so it has no index",
        ));
    };
    let n = items.len();
    items.get_mut(i).ok_or_else(|| {
        SceneError::new(
            path,
            format!(
                "the scene has {n} of them (0-based indices 0..{})",
                n.saturating_sub(1)
            ),
        )
    })
}

fn path_of(steps: &[Step]) -> String {
    let parts: Vec<String> = steps
        .iter()
        .map(|s| match s.index {
            Some(i) => format!("{}[{i}]", s.key),
            None => s.key.to_string(),
        })
        .collect();
    parts.join(".")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc() -> Table {
        toml::from_str("a = 1\n[t]\nx = [1.0, 2.0]\n[[b]]\ns = 2.0\n[[b]]\ns = 3.0\n").unwrap()
    }

    fn set(d: &mut Table, item: &str) -> Result<(), SceneError> {
        apply(d, &parse_assignment(item)?)
    }

    #[test]
    fn values_are_toml_and_bare_words_strings() {
        let a = parse_assignments("t.x = [0.0, 1e3]; m=dopri5\n\n k = true").unwrap();
        assert_eq!(a.len(), 3);
        assert_eq!(
            a[0].value,
            Value::Array(vec![Value::Float(0.0), Value::Float(1e3)])
        );
        assert_eq!(a[1].value, Value::String("dopri5".into()));
        assert_eq!(a[2].value, Value::Boolean(true));
    }

    #[test]
    fn paths_reach_tables_arrays_of_tables_and_new_tables() {
        let mut d = doc();
        set(&mut d, "b[1].s = 5.0").unwrap();
        set(&mut d, "new.deep.k = 7").unwrap();
        set(&mut d, "t.x[0] = 9.0").unwrap();
        assert_eq!(d["b"].as_array().unwrap()[1]["s"], Value::Float(5.0));
        assert_eq!(d["new"]["deep"]["k"], Value::Integer(7));
        assert_eq!(d["t"]["x"].as_array().unwrap()[0], Value::Float(9.0));
    }

    #[test]
    fn bad_paths_name_the_item_and_what_was_expected() {
        let mut d = doc();
        let e = set(&mut d, "b[2].s = 1").unwrap_err().to_string();
        assert!(e.contains("b[2]") && e.contains("has 2 of them"), "{e}");
        let e = set(&mut d, "a.k = 1").unwrap_err().to_string();
        assert!(e.contains("a = 1") && e.contains("not a table"), "{e}");
        let e = parse_assignment("net..mesh = 1").unwrap_err().to_string();
        assert!(
            e.contains("net..mesh") && e.contains("dotted key path"),
            "{e}"
        );
        let e = parse_assignment("net.mesh_m").unwrap_err().to_string();
        assert!(e.contains("key.path=VALUE"), "{e}");
        let e = parse_assignment("b[x].s = 1").unwrap_err().to_string();
        assert!(e.contains("INDEX"), "{e}");
    }
}
