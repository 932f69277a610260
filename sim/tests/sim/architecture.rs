//! The layout shows the architecture: within each crate of the workspace (and within the
//! `kirchhoff` command), the files depend on each other without a cycle. A file's dependencies
//! are the `crate::…` paths in its code (its `use` lines and inline paths, comments left out),
//! each taken to the file of the longest module that names it; the crate root depends on the
//! modules it re-exports.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The files of a crate's source folder by module path (`""` the root, `emit`, `bin::kirchhoff`).
fn modules(src: &Path) -> BTreeMap<String, PathBuf> {
    fn walk(dir: &Path, src: &Path, out: &mut BTreeMap<String, PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, src, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let rel = p.strip_prefix(src).unwrap().with_extension("");
                let mut parts: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                if matches!(
                    parts.last().map(String::as_str),
                    Some("lib" | "main" | "mod")
                ) {
                    parts.pop();
                }
                out.insert(parts.join("::"), p);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(src, src, &mut out);
    out
}

/// The code of a file without its comments (line comments and doc comments).
fn code(path: &Path) -> String {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.trim_start().starts_with("//"))
        .map(|l| match l.find("// ") {
            Some(i) if !l[..i].contains('"') => &l[..i],
            _ => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Each module's dependencies on the crate's other modules.
fn dependencies(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mods = modules(src);
    let mut deps = BTreeMap::new();
    for (m, file) in &mods {
        let text = code(file);
        let mut to = BTreeSet::new();
        for (at, _) in text.match_indices("crate::") {
            // not `$crate::` (a macro's path) nor `my_crate::`
            if text[..at]
                .chars()
                .next_back()
                .is_some_and(|c| c == '$' || is_ident(c))
            {
                continue;
            }
            let path: Vec<&str> = text[at + "crate::".len()..]
                .split(|c: char| !(is_ident(c) || c == ':'))
                .next()
                .unwrap_or("")
                .split("::")
                .filter(|s| !s.is_empty())
                .collect();
            let target = (0..=path.len())
                .rev()
                .map(|k| path[..k].join("::"))
                .find(|c| mods.contains_key(c))
                .unwrap_or_default();
            to.insert(target);
        }
        if m.is_empty() {
            // the root's `use module::…` and `pub use module::…` re-exports
            for (at, _) in text.match_indices("use ") {
                let head = text[at + 4..].split("::").next().unwrap_or("").trim();
                if mods.contains_key(head) {
                    to.insert(head.to_string());
                }
            }
        }
        to.remove(m);
        deps.insert(m.clone(), to);
    }
    deps
}

/// A cycle of modules, if there is one.
fn cycle(deps: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        m: &str,
        deps: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(m.to_string(), 1);
        stack.push(m.to_string());
        for d in deps.get(m).into_iter().flatten() {
            match state.get(d) {
                Some(1) => {
                    let from = stack.iter().position(|s| s == d).unwrap();
                    let mut c = stack[from..].to_vec();
                    c.push(d.clone());
                    return Some(c);
                }
                Some(_) => {}
                None => {
                    if let Some(c) = visit(d, deps, state, stack) {
                        return Some(c);
                    }
                }
            }
        }
        stack.pop();
        state.insert(m.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for m in deps.keys() {
        if !state.contains_key(m)
            && let Some(c) = visit(m, deps, &mut state, &mut Vec::new())
        {
            return Some(c);
        }
    }
    None
}

#[test]
fn no_crate_has_an_import_cycle_between_its_files() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let crates = [
        "lie/src",
        "dynamics/src",
        "codegen/src",
        "sim/src",
        "sim/src/bin/kirchhoff",
        "generated/src",
        "generated/functions/src",
        "proofs-tests/src",
        "python/src",
    ];
    for src in crates {
        let deps = dependencies(&root.join(src));
        assert!(deps.len() > 1 || src == "generated/src", "{src}: {deps:?}");
        if let Some(c) = cycle(&deps) {
            let name = |m: &String| {
                if m.is_empty() {
                    "the root".to_string()
                } else {
                    m.clone()
                }
            };
            panic!(
                "{src}: the files form a cycle: {}",
                c.iter().map(name).collect::<Vec<_>>().join(" -> ")
            );
        }
    }
}

/// The check finds a cycle where there is one: two modules using each other, and a module
/// using an item the root re-exports from it.
#[test]
fn the_cycle_check_finds_cycles() {
    let deps = |pairs: &[(&str, &str)]| {
        let mut d: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (a, b) in pairs {
            d.entry(a.to_string()).or_default().insert(b.to_string());
            d.entry(b.to_string()).or_default();
        }
        d
    };
    assert!(cycle(&deps(&[("a", "b"), ("b", "c")])).is_none());
    assert_eq!(
        cycle(&deps(&[("a", "b"), ("b", "a")])),
        Some(vec!["a".into(), "b".into(), "a".into()])
    );
    // and on real files: a scratch crate whose `emit` uses `function` and back
    let dir = std::env::temp_dir().join(format!("kirchhoff-cycles-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("lib.rs"),
        "pub mod emit;\npub mod function;\npub use function::F;\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("emit.rs"),
        "use crate::function::F;\n// crate::nothing\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("function.rs"),
        "pub struct F;\nfn f() { crate::emit::g() }\n",
    )
    .unwrap();
    let found = cycle(&dependencies(&dir));
    std::fs::write(
        dir.join("function.rs"),
        "pub struct F;\n/// [`g`](crate::emit::g)\n",
    )
    .unwrap();
    let none = cycle(&dependencies(&dir));
    let _ = std::fs::remove_dir_all(&dir);
    assert!(found.is_some_and(|c| c.contains(&"emit".to_string()) && c.contains(&"function".to_string())));
    assert!(none.is_none(), "{none:?}");
}
