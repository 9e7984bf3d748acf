//! The core's modules form no cycle: every `crate::…` and `super::…` path of a module's
//! production code (before its `#[cfg(test)]`) is an edge to the module the path names,
//! and the graph of those edges is acyclic. A cycle makes two modules one in all but name
//! (neither can be understood, tested or moved without the other).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Module path (`road::psd`; the crate root is "") to its production source.
fn modules() -> BTreeMap<String, String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = BTreeMap::new();
    let mut pending = vec![root.clone()];
    while let Some(dir) = pending.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let relative = path.strip_prefix(&root).unwrap().with_extension("");
                let name = relative
                    .components()
                    .map(|c| c.as_os_str().to_str().unwrap())
                    .collect::<Vec<_>>()
                    .join("::");
                let name = if name == "lib" { String::new() } else { name };
                out.insert(
                    name,
                    production_code(&std::fs::read_to_string(&path).unwrap()),
                );
            }
        }
    }
    out
}

/// The text before the test module, without line comments (whose paths are links).
fn production_code(source: &str) -> String {
    source
        .lines()
        .take_while(|line| line.trim() != "#[cfg(test)]")
        .map(|line| line.split("//").next().unwrap())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The paths after each `prefix` in `code`, as segments: `crate::road::psd::RoadPsd` gives
/// `[road, psd, RoadPsd]`; a group `crate::model::{A, B}` gives `[model]`.
fn paths_after<'a>(code: &'a str, prefix: &str) -> Vec<Vec<&'a str>> {
    let mut out = Vec::new();
    for (start, _) in code.match_indices(prefix) {
        let before = code[..start].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        let rest = &code[start + prefix.len()..];
        let end = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
            .unwrap_or(rest.len());
        let segments: Vec<&str> = rest[..end].split("::").filter(|s| !s.is_empty()).collect();
        out.push(segments);
    }
    out
}

/// Names the crate root re-exports, to the module each comes from (`pub use model::Signal`).
fn root_reexports(root: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for statement in root.split(';') {
        let Some(used) = statement.trim().strip_prefix("pub use ") else {
            continue;
        };
        let Some((module, names)) = used.split_once("::") else {
            continue;
        };
        for name in names.trim_matches(|c| c == '{' || c == '}').split(',') {
            out.insert(name.trim().to_string(), module.to_string());
        }
    }
    out
}

/// Every edge from a module to another that its production code names.
fn edges(modules: &BTreeMap<String, String>) -> BTreeMap<String, BTreeSet<String>> {
    let reexports = root_reexports(&modules[""]);
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (name, code) in modules.iter().filter(|(name, _)| !name.is_empty()) {
        let parent: Vec<&str> = name.split("::").collect();
        let parent = &parent[..parent.len() - 1];
        let absolute = paths_after(code, "crate::").into_iter().chain(
            paths_after(code, "super::")
                .into_iter()
                .map(|path| parent.iter().copied().chain(path).collect()),
        );
        for path in absolute {
            let target = (1..=path.len())
                .rev()
                .map(|n| path[..n].join("::"))
                .find(|prefix| modules.contains_key(prefix))
                .or_else(|| {
                    path.first()
                        .and_then(|first| reexports.get(*first).cloned())
                });
            if let Some(target) = target
                && target != *name
                && !target.is_empty()
            {
                out.entry(name.clone()).or_default().insert(target);
            }
        }
    }
    out
}

/// A cycle of `graph` as the modules along it, if it has one.
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|n| n == node) {
            let mut cycle = path[at..].to_vec();
            cycle.push(node.to_string());
            return Some(cycle);
        }
        if done.contains(node) {
            return None;
        }
        path.push(node.to_string());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(cycle) = visit(next, graph, path, done) {
                return Some(cycle);
            }
        }
        path.pop();
        done.insert(node.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|node| visit(node, graph, &mut Vec::new(), &mut done))
}

#[test]
fn the_modules_of_the_core_form_no_cycle() {
    let graph = edges(&modules());
    if let Some(cycle) = find_cycle(&graph) {
        panic!("the core's modules form a cycle: {}", cycle.join(" -> "));
    }
}

/// The reading of paths sees the edges the test is for, so that an empty graph cannot
/// pass for an acyclic one.
#[test]
fn the_edges_are_read_from_crate_and_super_paths() {
    let graph = edges(&modules());
    assert!(graph["simulation"].contains("stepper"), "{graph:?}");
    assert!(graph["road::synthesis"].contains("road::psd"), "{graph:?}");
    assert!(graph["vocabulary"].contains("model"), "{graph:?}");
    let cyclic: BTreeMap<String, BTreeSet<String>> = [("a", "b"), ("b", "c"), ("c", "a")]
        .into_iter()
        .map(|(from, to)| (from.to_string(), BTreeSet::from([to.to_string()])))
        .collect();
    assert_eq!(
        find_cycle(&cyclic),
        Some(vec!["a".into(), "b".into(), "c".into(), "a".into()])
    );
}
