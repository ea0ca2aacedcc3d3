//! The shape of `src/`: imports run one way (no file imports, directly or
//! through others, a file that imports it) and every function reads in a
//! screen. Paths in `use` items and inline `crate::`/`super::` paths are
//! resolved to the file that defines the item, following `pub use`
//! re-exports (a re-export is a name, not a dependency); `mod` items and
//! method calls are not imports. Test modules are left out.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Longest function in the crates' sources (signature to closing brace) [lines].
const MAX_FUNCTION_LINES: usize = 80;

type Module = Vec<String>;

/// The source roots of the workspace's crates: the plant, the FMI adapter, the GNC controller.
const CRATES: [&str; 3] = ["src", "fmu/fmi2/src", "examples/gnc/src"];

/// Every `.rs` file under `root` (a crate's `src/`) but the binaries (not
/// modules of the crate), by module path.
fn modules(root: &Path) -> BTreeMap<Module, PathBuf> {
    let root = root.to_path_buf();
    let mut out = BTreeMap::new();
    let mut dirs = vec![root.clone()];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).expect("src readable") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                if p.file_name().is_some_and(|n| n != "bin") {
                    dirs.push(p);
                }
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p.strip_prefix(&root).unwrap().with_extension("");
                let mut m: Module = rel.iter().map(|c| c.to_string_lossy().into()).collect();
                if matches!(m.last().map(String::as_str), Some("mod" | "lib")) {
                    m.pop();
                }
                out.insert(m, p);
            }
        }
    }
    out
}

/// The code of a file without comments, string contents and the test module.
fn code(path: &Path) -> String {
    let text = std::fs::read_to_string(path).expect("readable");
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let (mut i, mut in_str) = (0, false);
    while i < chars.len() {
        let c = chars[i];
        if in_str {
            match c {
                '\\' => i += 1,
                '"' => {
                    in_str = false;
                    out.push(c);
                }
                '\n' => out.push(c),
                _ => {}
            }
        } else if c == '/' && chars.get(i + 1) == Some(&'/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
            continue;
        } else if c == '\'' && chars.get(i + 2) == Some(&'\'') {
            i += 2; // a character literal such as '"' or '{'
        } else {
            in_str = c == '"';
            out.push(c);
        }
        i += 1;
    }
    out
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Names of the items a file defines (types, functions, constants, traits).
fn definitions(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let words: Vec<&str> = code
        .split(|c: char| !is_ident(c) && c != '!')
        .filter(|w| !w.is_empty())
        .collect();
    for w in words.windows(2) {
        if matches!(
            w[0],
            "struct" | "enum" | "fn" | "type" | "const" | "static" | "trait" | "macro_rules!"
        ) {
            out.insert(w[1].to_string());
        }
    }
    out
}

/// `mod x;` declarations of a file.
fn children(code: &str) -> BTreeSet<String> {
    code.lines()
        .filter_map(|l| {
            let l = l.trim();
            let l = l.strip_prefix("pub ").unwrap_or(l);
            let name = l.strip_prefix("mod ")?.strip_suffix(';')?;
            Some(name.trim().to_string())
        })
        .collect()
}

/// Every leaf of every `use` item: (is `pub`, path segments; `B@C` for `B as C`).
fn uses(code: &str) -> Vec<(bool, Vec<String>)> {
    let mut out = vec![];
    let mut rest = code;
    while let Some(i) = find_use(rest) {
        let before = &rest[..i];
        let is_pub = before
            .rsplit('\n')
            .next()
            .is_some_and(|l| l.trim_start().starts_with("pub"));
        let after = &rest[i + 4..];
        let end = after.find(';').unwrap_or(after.len());
        let tree: String = after[..end]
            .replace(" as ", "@")
            .chars()
            .filter(|c| !c.is_whitespace())
            .collect();
        for leaf in expand(&tree) {
            out.push((is_pub, leaf));
        }
        rest = &after[end..];
    }
    out
}

/// Byte offset of the next `use ` that starts an item (at a line start).
fn find_use(s: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(k) = s[from..].find("use ") {
        let i = from + k;
        let line_start = s[..i].rfind('\n').map_or(0, |j| j + 1);
        let head = s[line_start..i].trim();
        if head.is_empty() || head == "pub" || (head.starts_with("pub(") && head.ends_with(')')) {
            return Some(i);
        }
        from = i + 4;
    }
    None
}

/// `a::{b, c::{d, e}}` into `[a, b]`, `[a, c, d]`, `[a, c, e]`.
fn expand(tree: &str) -> Vec<Vec<String>> {
    let Some(open) = tree.find('{') else {
        return vec![tree.split("::").map(|s| s.to_string()).collect()];
    };
    let prefix: Vec<String> = tree[..open]
        .split("::")
        .filter(|s| !s.is_empty())
        .map(|s| s.to_string())
        .collect();
    let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
    let (mut parts, mut depth, mut cur) = (vec![], 0, String::new());
    for c in inner.chars() {
        match c {
            ',' if depth == 0 => parts.push(std::mem::take(&mut cur)),
            '{' => {
                depth += 1;
                cur.push(c)
            }
            '}' => {
                depth -= 1;
                cur.push(c)
            }
            _ => cur.push(c),
        }
    }
    parts.push(cur);
    let mut out = vec![];
    for p in parts.iter().filter(|p| !p.is_empty() && *p != "self") {
        for leaf in expand(p) {
            out.push(prefix.iter().cloned().chain(leaf).collect());
        }
    }
    out
}

/// Inline paths `crate::a::b` and `super::a` outside `use` items.
fn inline_paths(code: &str) -> Vec<Vec<String>> {
    let mut out = vec![];
    for start in ["crate::", "super::"] {
        let mut from = 0;
        while let Some(k) = code[from..].find(start) {
            let i = from + k;
            from = i + start.len();
            if code[..i].chars().last().is_some_and(is_ident) {
                continue;
            }
            let len = code[i..]
                .find(|c: char| !(is_ident(c) || c == ':'))
                .unwrap_or(code.len() - i);
            // `super::{a, b}` and `super::*` are use items, read by `uses`
            if matches!(code[i + len..].chars().next(), Some('{' | '*')) {
                continue;
            }
            let path: Vec<String> = code[i..i + len]
                .split("::")
                .filter(|s| !s.is_empty())
                .map(|s| s.to_string())
                .collect();
            out.push(path);
        }
    }
    out
}

struct Crate {
    files: BTreeMap<Module, PathBuf>,
    code: BTreeMap<Module, String>,
    defs: BTreeMap<Module, BTreeSet<String>>,
    mods: BTreeMap<Module, BTreeSet<String>>,
}

impl Crate {
    /// The crate whose sources are under `src` (relative to the workspace root).
    fn load(src: &str) -> Self {
        let files = modules(&Path::new(env!("CARGO_MANIFEST_DIR")).join(src));
        let code: BTreeMap<Module, String> =
            files.iter().map(|(m, p)| (m.clone(), code(p))).collect();
        let defs = code
            .iter()
            .map(|(m, c)| (m.clone(), definitions(c)))
            .collect();
        let mods = code.iter().map(|(m, c)| (m.clone(), children(c))).collect();
        Self {
            files,
            code,
            defs,
            mods,
        }
    }

    /// The crate-absolute form of `path` written in module `cur`, if it is this crate's.
    fn absolute(&self, cur: &Module, path: &[String]) -> Option<Vec<String>> {
        // `a::B@C` is `use a::B as C`: the path names B
        let path: Vec<String> = path
            .iter()
            .map(|s| s.split('@').next().unwrap_or(s).to_string())
            .collect();
        let first = path.first()?;
        if first == "crate" {
            return Some(path[1..].to_vec());
        }
        let mut base = cur.clone();
        let mut rest = &path[..];
        if first == "super" || first == "self" {
            while let Some(s) = rest.first() {
                match s.as_str() {
                    "super" => {
                        base.pop();
                    }
                    "self" => {}
                    _ => break,
                }
                rest = &rest[1..];
            }
            return Some(base.into_iter().chain(rest.iter().cloned()).collect());
        }
        self.mods[cur]
            .contains(first)
            .then(|| cur.iter().cloned().chain(path.iter().cloned()).collect())
    }

    /// The file module that defines the item at `path` (module prefix then item).
    fn defining(&self, path: &[String], depth: usize) -> Option<Module> {
        if depth > 16 {
            return None;
        }
        let k = (0..=path.len())
            .rev()
            .find(|&k| self.files.contains_key(&path[..k]))?;
        let m = path[..k].to_vec();
        let Some(item) = path.get(k) else {
            return Some(m);
        };
        if self.defs[&m].contains(item) || item == "*" {
            return Some(m);
        }
        for (is_pub, leaf) in uses(&self.code[&m]) {
            let name = leaf.last()?.rsplit('@').next()?.to_string();
            let Some(target) = (is_pub).then(|| self.absolute(&m, &leaf)).flatten() else {
                continue;
            };
            if &name == item {
                let rest: Vec<String> = target.into_iter().chain(path[k + 1..].to_vec()).collect();
                return self.defining(&rest, depth + 1);
            }
            if name == "*" {
                let glob: Vec<String> = target[..target.len() - 1]
                    .iter()
                    .cloned()
                    .chain(path[k..].to_vec())
                    .collect();
                if let Some(d) = self.defining(&glob, depth + 1)
                    && self.defs.get(&d).is_some_and(|s| s.contains(item))
                {
                    return Some(d);
                }
            }
        }
        Some(m)
    }

    /// File -> the files it imports from.
    fn edges(&self) -> BTreeMap<Module, BTreeSet<Module>> {
        let mut out = BTreeMap::new();
        for (m, code) in &self.code {
            let mut paths: Vec<Vec<String>> = uses(code).into_iter().map(|(_, p)| p).collect();
            paths.extend(inline_paths(code));
            let targets = paths
                .iter()
                .filter_map(|p| self.absolute(m, p))
                .filter_map(|a| self.defining(&a, 0))
                .filter(|t| t != m)
                .collect();
            out.insert(m.clone(), targets);
        }
        out
    }
}

fn name(m: &Module) -> String {
    if m.is_empty() {
        "lib.rs".into()
    } else {
        m.join("/")
    }
}

/// Files that reach themselves through the import graph.
fn cycles(edges: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<String> {
    let reach = |from: &Module| {
        let mut seen = BTreeSet::new();
        let mut todo: Vec<&Module> = edges[from].iter().collect();
        while let Some(m) = todo.pop() {
            if seen.insert(m.clone()) {
                todo.extend(edges.get(m).into_iter().flatten());
            }
        }
        seen
    };
    let mut out = vec![];
    for m in edges.keys() {
        let r = reach(m);
        if r.contains(m) {
            let back: Vec<String> = edges[m]
                .iter()
                .filter(|t| reach(t).contains(m))
                .map(name)
                .collect();
            out.push(format!(
                "{} -> {{{}}} -> ... -> itself",
                name(m),
                back.join(", ")
            ));
        }
    }
    out
}

#[test]
fn no_file_imports_a_file_that_imports_it() {
    for src in &CRATES[1..] {
        let edges = Crate::load(src).edges();
        let found = cycles(&edges);
        assert!(
            found.is_empty(),
            "import cycles in {src}:\n{}",
            found.join("\n")
        );
    }
    let krate = Crate::load(CRATES[0]);
    let edges = krate.edges();
    assert!(edges.len() > 50, "found only {} files", edges.len());
    // the resolver sees real imports: the step imports the model, the
    // model's parts nothing above them
    let has = |a: &[&str], b: &[&str]| {
        let key = |p: &[&str]| p.iter().map(|s| s.to_string()).collect::<Module>();
        edges[&key(a)].contains(&key(b))
    };
    assert!(has(&["step"], &["model"]) && has(&["step"], &["model", "parts"]));
    assert!(has(&["sim"], &["winch"]) && !has(&["model", "parts"], &["step"]));
    let found = cycles(&edges);
    assert!(found.is_empty(), "import cycles:\n{}", found.join("\n"));
}

#[test]
fn the_cycle_finder_finds_a_cycle() {
    let m = |s: &str| -> Module { s.split('/').map(|x| x.to_string()).collect() };
    let mut edges = BTreeMap::new();
    edges.insert(m("a"), [m("b")].into());
    edges.insert(m("b"), [m("c")].into());
    edges.insert(m("c"), [m("a")].into());
    edges.insert(m("d"), [m("a")].into());
    let found = cycles(&edges);
    assert_eq!(found.len(), 3, "{found:?}");
    assert!(!found.iter().any(|c| c.starts_with("d ")));
}

/// Function lengths in `code`: (first line, name, lines).
fn functions(code: &str) -> Vec<(usize, String, usize)> {
    let lines: Vec<&str> = code.lines().collect();
    let mut out = vec![];
    let mut i = 0;
    while i < lines.len() {
        let words: Vec<&str> = lines[i].split(|c: char| !is_ident(c)).collect();
        let Some(k) = words.iter().position(|w| *w == "fn") else {
            i += 1;
            continue;
        };
        let name = words[k + 1..]
            .iter()
            .find(|w| !w.is_empty())
            .unwrap_or(&"?");
        let (mut depth, mut opened, mut j) = (0i64, false, i);
        while j < lines.len() {
            let l = lines[j];
            depth += l.matches('{').count() as i64 - l.matches('}').count() as i64;
            opened |= l.contains('{');
            if (opened && depth <= 0) || (!opened && l.trim_end().ends_with(';')) {
                break;
            }
            j += 1;
        }
        if opened {
            out.push((i + 1, name.to_string(), j - i + 1));
        }
        i = j + 1;
    }
    out
}

#[test]
fn every_function_reads_in_a_screen() {
    let bin = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/bin");
    let mut files: Vec<PathBuf> = CRATES
        .iter()
        .flat_map(|src| Crate::load(src).files.into_values())
        .collect();
    // the binaries: single files or directories of modules
    let mut dirs = vec![bin];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(d).expect("src/bin readable") {
            let p = e.expect("entry").path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                files.push(p);
            }
        }
    }
    let mut long = vec![];
    for p in &files {
        for (line, f, n) in functions(&code(p)) {
            if n > MAX_FUNCTION_LINES {
                long.push(format!("{}:{line} {f}: {n} lines", p.display()));
            }
        }
    }
    let probe = functions("fn a() {\n    b();\n}\nfn c();\n");
    assert_eq!(probe, vec![(1, "a".to_string(), 3)]);
    assert!(
        long.is_empty(),
        "over {MAX_FUNCTION_LINES} lines:\n{}",
        long.join("\n")
    );
}
