//! The layers of crates/compare depend only downwards (no import cycle):
//! commands > sweep > plot > report > case, with `output` and `guard`
//! below them all. Read from the sources, so that a new `use crate::...`
//! that points upwards fails here.

use std::path::Path;

/// A top-level module's rank: it may use only modules of lower rank.
fn rank(module: &str) -> Option<usize> {
    Some(match module {
        "output" | "guard" => 0,
        "case" => 1,
        "report" => 2,
        "plot" => 3,
        "sweep" => 4,
        "commands" => 5,
        _ => return None,
    })
}

/// Every `crate::<module>` a file names.
fn uses(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (i, _) in text.match_indices("crate::") {
        let rest = &text[i + "crate::".len()..];
        let name: String = rest
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() {
            out.push(name);
        }
        // `use crate::{a, b}`
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(0);
            out.extend(
                group[..end]
                    .split(',')
                    .map(|s| s.trim().split("::").next().unwrap_or("").to_owned())
                    .filter(|s| !s.is_empty()),
            );
        }
    }
    out
}

fn visit(dir: &Path, f: &mut dyn FnMut(&Path)) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            visit(&p, f);
        } else if p.extension().is_some_and(|e| e == "rs") {
            f(&p);
        }
    }
}

#[test]
fn compare_layers_depend_only_downwards() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut broken = Vec::new();
    let mut checked = 0;
    visit(&src, &mut |file| {
        let rel = file.strip_prefix(&src).unwrap();
        let top = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_owned();
        let Some(own) = rank(&top) else {
            // lib.rs and main.rs sit above every layer.
            assert!(
                top == "lib" || top == "main",
                "{}: a top-level module of no known layer: {top}",
                rel.display()
            );
            return;
        };
        let text = std::fs::read_to_string(file).unwrap();
        for used in uses(&text) {
            if let Some(r) = rank(&used)
                && used != top
                && r >= own
            {
                broken.push(format!("{} ({top}) uses crate::{used}", rel.display()));
            }
        }
        checked += 1;
    });
    assert!(checked > 20, "only {checked} files read");
    assert!(broken.is_empty(), "upward or sideways uses: {broken:#?}");
}

#[test]
fn main_only_parses_and_dispatches() {
    let main =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/main.rs")).unwrap();
    assert!(
        main.lines().count() < 150,
        "main.rs has {} lines",
        main.lines().count()
    );
}
