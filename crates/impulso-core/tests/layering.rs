//! The core's modules form layers: no import loop among its top-level modules (docs/architecture.md,
//! "The core (Rust)"), the engine's input in `spec` alone (the only module that reads serde), and
//! `spec` itself on nothing but `error` and `constants`. Read from the source text: every
//! `crate::module` a file names outside comments and its `#[cfg(test)]` part.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The file's code before its tests, comments left out.
fn code(path: &Path) -> String {
    let text = fs::read_to_string(path).unwrap();
    let text = text.split("#[cfg(test)]").next().unwrap();
    text.lines()
        .map(|l| l.split("//").next().unwrap())
        .collect::<Vec<_>>()
        .join("\n")
}

/// Each top-level module (its first path component under src/) and the others it names.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for path in files {
        let rel = path.strip_prefix(&src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_str()
            .unwrap();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" || module == "bin" {
            continue;
        }
        let deps = g.entry(module.clone()).or_default();
        let text = code(&path);
        for (i, _) in text.match_indices("crate::") {
            let name: String = text[i + 7..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() && name != module {
                deps.insert(name);
            }
        }
    }
    g
}

/// A loop through `from`, if any: depth-first from it back to it.
fn loop_through(g: &BTreeMap<String, BTreeSet<String>>, from: &str) -> Option<Vec<String>> {
    fn visit(
        g: &BTreeMap<String, BTreeSet<String>>,
        at: &str,
        goal: &str,
        path: &mut Vec<String>,
        seen: &mut BTreeSet<String>,
    ) -> bool {
        for next in g.get(at).into_iter().flatten() {
            if next == goal {
                path.push(next.clone());
                return true;
            }
            if seen.insert(next.clone()) {
                path.push(next.clone());
                if visit(g, next, goal, path, seen) {
                    return true;
                }
                path.pop();
            }
        }
        false
    }
    let mut path = vec![from.to_string()];
    visit(g, from, from, &mut path, &mut BTreeSet::new()).then_some(path)
}

#[test]
fn no_import_loop_among_the_top_level_modules() {
    let g = graph();
    let loops: Vec<String> = g
        .keys()
        .filter_map(|m| loop_through(&g, m))
        .map(|p| p.join(" -> "))
        .collect();
    assert!(loops.is_empty(), "import loops:\n{}", loops.join("\n"));
}

#[test]
fn the_input_contract_stands_alone() {
    let g = graph();
    let allowed: BTreeSet<String> = ["constants", "error"].map(String::from).into();
    let spec = &g["spec"];
    assert!(spec.is_subset(&allowed), "spec names {spec:?}");
}

#[test]
fn only_spec_reads_serde() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let readers: Vec<_> = files
        .iter()
        .filter(|p| !p.starts_with(src.join("spec")) && !p.starts_with(src.join("bin")))
        .filter(|p| code(p).contains("serde::") || code(p).contains("serde_json::"))
        .collect();
    assert!(readers.is_empty(), "serde outside spec/: {readers:?}");
}
