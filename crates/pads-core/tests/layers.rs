//! The layers of pads-core, enforced: dependencies point one way.
//!
//! leaf modules (units, validation rules, errors, astro, orbit, catalog, gyro, tracker,
//! encoder) → analyses (availability, sweep, covariance, montecarlo, calibration, budget), which
//! take plain typed inputs → `scenario` (the JSON document: defaults, validation, resolution
//! into those inputs) → `analysis` (the composition: the analyses of a resolved scenario).
//!
//! What is checked, on the source text of `src/` (code only: comments are stripped, so a doc
//! link to a higher layer is allowed): (1) no file outside `scenario/`, `analysis/`, `lib.rs`
//! and `prelude.rs` names `crate::scenario`; (2) every top-level module has a layer in
//! [`LAYERS`] (a new module must be placed); (3) every `crate::m` reference goes to the same or
//! a lower layer; (4) the module graph has no cycle (within a layer too). `docs/ARCHITECTURE.md`
//! describes the same table.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Every top-level module of pads-core and its layer (0 = leaf).
const LAYERS: &[(&str, u8)] = &[
    ("units", 0),
    ("rules", 0),
    ("error", 0),
    ("fidelity", 0),
    ("astro", 0),
    ("orbit", 0),
    ("catalog", 0),
    ("gyro", 0),
    ("tracker", 0),
    ("encoder", 0),
    ("hardware", 0),
    ("availability", 1),
    ("sweep", 1),
    ("mounting", 1),
    ("covariance", 1),
    ("montecarlo", 1),
    ("calibration", 1),
    ("budget", 1),
    ("simulation", 1),
    ("scenario", 2),
    ("analysis", 3),
];

const LAYER_NAMES: [&str; 4] = ["leaf", "analysis", "scenario document", "composition"];

fn src_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src is readable") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level module a file belongs to (`None` for the crate root and the prelude).
fn top_module(path: &Path) -> Option<String> {
    let rel = path.strip_prefix(src_dir()).expect("under src");
    let first = rel.components().next()?.as_os_str().to_string_lossy();
    let name = first.trim_end_matches(".rs").to_string();
    (name != "lib" && name != "prelude").then_some(name)
}

/// The code of a file without comments (line comments, doc comments and block comments) and
/// without string literals' contents, so that only real paths remain.
fn code_only(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'/' && b.get(i + 1) == Some(&b'/') {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
            i += 2;
            while i + 1 < b.len() && !(b[i] == b'*' && b[i + 1] == b'/') {
                i += 1;
            }
            i += 2;
        } else if b[i] == b'"' {
            out.push('"');
            i += 1;
            while i < b.len() && b[i] != b'"' {
                if b[i] == b'\\' {
                    i += 1;
                }
                i += 1;
            }
            out.push('"');
            i += 1;
        } else {
            out.push(b[i] as char);
            i += 1;
        }
    }
    out
}

/// Every module named as `crate::m` in `code`.
fn crate_references(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        let before = rest[..i].chars().last();
        rest = &rest[i + "crate::".len()..];
        // `pads_core::` would also end in "crate::" only as part of another identifier.
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        if rest.starts_with('{') {
            // `use crate::{a, b::c}`: the first segment of each item.
            let end = rest.find('}').unwrap_or(rest.len());
            for item in rest[1..end].split(',') {
                let name: String = item
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !name.is_empty() {
                    out.insert(name);
                }
            }
        } else {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() {
                out.insert(name);
            }
        }
    }
    out
}

/// Module → the modules it references, and the files that reference each.
fn graph() -> BTreeMap<String, BTreeMap<String, Vec<String>>> {
    let mut files = Vec::new();
    rust_files(&src_dir(), &mut files);
    let mut g: BTreeMap<String, BTreeMap<String, Vec<String>>> = BTreeMap::new();
    for f in files {
        let Some(module) = top_module(&f) else {
            continue;
        };
        let code = code_only(&std::fs::read_to_string(&f).expect("readable"));
        let rel = f
            .strip_prefix(src_dir())
            .unwrap()
            .to_string_lossy()
            .to_string();
        let deps = g.entry(module.clone()).or_default();
        for r in crate_references(&code) {
            if r != module {
                deps.entry(r).or_default().push(rel.clone());
            }
        }
    }
    g
}

fn layer(module: &str) -> Option<u8> {
    LAYERS.iter().find(|(m, _)| *m == module).map(|(_, l)| *l)
}

#[test]
fn only_the_document_and_composition_layers_name_the_scenario() {
    let mut files = Vec::new();
    rust_files(&src_dir(), &mut files);
    let mut offenders = Vec::new();
    for f in files {
        let module = top_module(&f);
        if matches!(
            module.as_deref(),
            None | Some("scenario") | Some("analysis")
        ) {
            continue;
        }
        let code = code_only(&std::fs::read_to_string(&f).unwrap());
        if crate_references(&code).contains("scenario") {
            offenders.push(f.strip_prefix(src_dir()).unwrap().display().to_string());
        }
    }
    assert!(
        offenders.is_empty(),
        "files below the document layer import crate::scenario: {offenders:?}"
    );
}

#[test]
fn every_module_has_a_layer_and_dependencies_point_down() {
    let g = graph();
    let mut errors = Vec::new();
    for (module, deps) in &g {
        let Some(l) = layer(module) else {
            errors.push(format!(
                "module `{module}` has no layer: add it to LAYERS in tests/layers.rs and to docs/ARCHITECTURE.md"
            ));
            continue;
        };
        for (dep, files) in deps {
            match layer(dep) {
                // `crate::X` where X is an item re-exported at the root (e.g. `Scenario`): the
                // root re-exports only; such a path is a reference to its module, checked there.
                None => {}
                Some(d) if d > l => errors.push(format!(
                    "`{module}` ({}) uses `{dep}` ({}) in {files:?}",
                    LAYER_NAMES[l as usize], LAYER_NAMES[d as usize]
                )),
                Some(_) => {}
            }
        }
    }
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}

#[test]
fn the_module_graph_has_no_cycle() {
    let g = graph();
    let modules: BTreeSet<&str> = g.keys().map(String::as_str).collect();
    // Depth-first search for a back edge; the cycle is reported as a path.
    fn visit<'a>(
        m: &'a str,
        g: &'a BTreeMap<String, BTreeMap<String, Vec<String>>>,
        modules: &BTreeSet<&str>,
        stack: &mut Vec<&'a str>,
        done: &mut BTreeSet<&'a str>,
    ) -> Option<Vec<String>> {
        if let Some(i) = stack.iter().position(|s| *s == m) {
            let mut cycle: Vec<String> = stack[i..].iter().map(|s| s.to_string()).collect();
            cycle.push(m.to_string());
            return Some(cycle);
        }
        if done.contains(m) {
            return None;
        }
        stack.push(m);
        for dep in g.get(m).map(|d| d.keys()).into_iter().flatten() {
            if modules.contains(dep.as_str()) {
                if let Some(c) = visit(dep, g, modules, stack, done) {
                    return Some(c);
                }
            }
        }
        stack.pop();
        done.insert(m);
        None
    }
    let mut done = BTreeSet::new();
    for m in &modules {
        let mut stack = Vec::new();
        if let Some(cycle) = visit(m, &g, &modules, &mut stack, &mut done) {
            panic!("dependency cycle: {}", cycle.join(" → "));
        }
    }
}

/// The checker itself: references in comments and strings do not count, `use crate::{…}`
/// lists do.
#[test]
fn the_scanner_reads_paths_not_comments() {
    let code = code_only(
        "// crate::scenario\n/* crate::analysis */ let s = \"crate::budget\";\n\
         use crate::{orbit::Orbit, error};\nuse crate::astro::sun;\nx.pads_core::y",
    );
    let refs = crate_references(&code);
    assert_eq!(
        refs.into_iter().collect::<Vec<_>>(),
        ["astro", "error", "orbit"]
    );
}
