//! The one error type of scene loading, validation and compilation.

use std::fmt;

/// A scene problem naming the key path, the offending value and what was
/// expected: `net.mesh_m = -0.2: must be > 0 m`.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError {
    /// Dotted key path (`tether.segments`, `bullet[2].node`), or the file for I/O errors.
    pub path: String,
    /// The offending value as written, when there is one.
    pub value: Option<String>,
    /// What was expected, or what went wrong.
    pub expected: String,
}

impl SceneError {
    /// An error about a key as a whole (missing, unknown, unreadable).
    pub fn new(path: impl Into<String>, expected: impl Into<String>) -> Self {
        Self {
            path: path.into(),
            value: None,
            expected: expected.into(),
        }
    }

    /// An error about a value: `path = value: expected`.
    pub fn value(
        path: impl Into<String>,
        value: impl fmt::Display,
        expected: impl Into<String>,
    ) -> Self {
        Self {
            path: path.into(),
            value: Some(value.to_string()),
            expected: expected.into(),
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.value {
            Some(v) => write!(f, "{} = {}: {}", self.path, v, self.expected),
            None => write!(f, "{}: {}", self.path, self.expected),
        }
    }
}

impl std::error::Error for SceneError {}

/// `a, b or c`: items joined as in a sentence (one item alone as is).
pub fn or_list<S: AsRef<str>>(items: &[S]) -> String {
    match items.split_last() {
        None => String::new(),
        Some((last, [])) => last.as_ref().to_string(),
        Some((last, rest)) => {
            let rest: Vec<&str> = rest.iter().map(|s| s.as_ref()).collect();
            format!("{} or {}", rest.join(", "), last.as_ref())
        }
    }
}
