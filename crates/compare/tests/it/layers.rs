//! The module structure, read from the sources so that a new `use` that
//! breaks it fails here:
//!
//! - the crates depend only downwards: flight below the two models, which
//!   know nothing of each other, the case format above both, the harness
//!   (compare) above it, and the Python package above that, through
//!   compare's API alone;
//! - the layers of crates/compare depend only downwards (no import cycle):
//!   commands, api > folder > identify > sweep > plot, page > report, with `output`,
//!   `guard`, `lock`, `files` and `cancel` below them all, `terminal` (what
//!   is printed, and the outputs not written) below those, and `text` (user
//!   text shown escaped) at the bottom;
//! - in every crate, no two modules of one folder import each other (a
//!   circle of siblings is one module split in two, or a missing leaf).

use std::path::Path;

/// A top-level module's rank: it may use only modules of lower rank.
fn rank(module: &str) -> Option<usize> {
    Some(match module {
        "text" => 0,
        "terminal" => 1,
        "output" | "guard" | "lock" | "files" | "cancel" => 2,
        "report" => 3,
        "plot" | "page" => 4,
        "sweep" => 5,
        "identify" => 6,
        "folder" => 7,
        "commands" | "api" => 8,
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

/// The workspace's crates, from the bottom up.
const CRATES: [&str; 5] = ["flight", "tricyclic", "sixdof", "case", "compare"];

/// The project crates a crate may depend on: only those below it, and
/// neither model on the other.
fn allowed(name: &str) -> &'static [&'static str] {
    match name {
        "flight" => &[],
        "tricyclic" | "sixdof" => &["flight"],
        "case" => &["flight", "tricyclic", "sixdof"],
        "compare" => &["flight", "tricyclic", "sixdof", "case"],
        "python" => &["compare"],
        _ => panic!("a crate of no known layer: {name}"),
    }
}

/// The project crates a manifest's `[dependencies]` names.
fn project_dependencies(manifest: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_deps = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_deps = line == "[dependencies]";
            continue;
        }
        let name = line.split(['=', '.', ' ']).next().unwrap_or("");
        if in_deps && (CRATES.contains(&name) || name == "python") {
            out.push(name.to_owned());
        }
    }
    out
}

#[test]
fn crates_depend_only_downwards() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut broken = Vec::new();
    for name in CRATES.iter().copied().chain(["python"]) {
        let manifest = std::fs::read_to_string(crates.join(name).join("Cargo.toml")).unwrap();
        for dep in project_dependencies(&manifest) {
            if !allowed(name).contains(&dep.as_str()) {
                broken.push(format!("{name} depends on {dep}"));
            }
        }
    }
    assert!(broken.is_empty(), "upward or sideways crates: {broken:?}");
    // The Python package names no crate but compare in its code either.
    let mut named = Vec::new();
    visit(&crates.join("python/src"), &mut |file| {
        let text = code(&std::fs::read_to_string(file).unwrap());
        for other in CRATES.iter().filter(|&&c| c != "compare") {
            let path = format!("{other}::");
            if text
                .match_indices(&path)
                .any(|(i, _)| !text[..i].ends_with(|c: char| c.is_ascii_alphanumeric() || c == '_'))
            {
                named.push(format!("{}: {other}::", file.display()));
            }
        }
    });
    assert!(
        named.is_empty(),
        "the Python package past compare's API: {named:?}"
    );
    // The check reads what it should: compare names case.
    let compare = std::fs::read_to_string(crates.join("compare/Cargo.toml")).unwrap();
    assert!(project_dependencies(&compare).contains(&"case".to_owned()));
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

/// A file's code outside comments and outside its `#[cfg(test)]` part.
fn code(text: &str) -> String {
    let text = text.find("#[cfg(test)]").map_or(text, |i| &text[..i]);
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find("/*") {
        out.push_str(&rest[..i]);
        rest = rest[i..].find("*/").map_or("", |j| &rest[i + j + 2..]);
    }
    out.push_str(rest);
    out.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The modules of the folder `dir`: each `x.rs` (but `mod.rs`, `lib.rs`,
/// `main.rs`) and each subfolder `x/`, with the files that make it up.
fn modules(dir: &Path) -> std::collections::BTreeMap<String, Vec<std::path::PathBuf>> {
    let mut out = std::collections::BTreeMap::new();
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            let mut files = Vec::new();
            visit(&p, &mut |f| files.push(f.to_owned()));
            if !files.is_empty() {
                out.insert(name, files);
            }
        } else if let Some(stem) = name.strip_suffix(".rs")
            && !matches!(stem, "mod" | "lib" | "main")
        {
            out.insert(stem.to_owned(), vec![p]);
        }
    }
    out
}

/// Whether `code` names the word `name` right after `prefix`.
fn names_after(code: &str, prefix: &str, name: &str) -> bool {
    code.match_indices(prefix).any(|(i, _)| {
        let rest = &code[i + prefix.len()..];
        rest.strip_prefix(name).is_some_and(|after| {
            !after.starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_')
        }) && (i == 0 || !code[..i].ends_with(|c: char| c.is_ascii_alphanumeric() || c == '_'))
    })
}

/// Whether `code` names `name` inside a group `prefix{...}`.
fn names_in_group(code: &str, prefix: &str, name: &str) -> bool {
    code.match_indices(&format!("{prefix}{{")).any(|(i, m)| {
        let group = &code[i + m.len()..];
        let group = &group[..group.find('}').unwrap_or(group.len())];
        group
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .any(|w| w == name)
    })
}

/// Every circle of sibling modules in `src` and its folders: two or more
/// modules of one folder that import each other, outside tests and
/// comments (`crate::path::module`, `crate::path::{.., module, ..}`, or
/// `super::module` from a file of the folder itself).
fn sibling_circles(src: &Path) -> Vec<String> {
    let mut folders = vec![src.to_owned()];
    let mut k = 0;
    while k < folders.len() {
        let mut subs: Vec<_> = std::fs::read_dir(&folders[k])
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.is_dir())
            .collect();
        subs.sort();
        folders.extend(subs);
        k += 1;
    }
    let mut circles = Vec::new();
    for dir in folders {
        let mods = modules(&dir);
        let rel = dir.strip_prefix(src).unwrap();
        let prefix = if rel.as_os_str().is_empty() {
            "crate::".to_owned()
        } else {
            let path: Vec<String> = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            format!("crate::{}::", path.join("::"))
        };
        let names: Vec<&String> = mods.keys().collect();
        let n = names.len();
        // reach[a][b]: module a imports module b, then its closure.
        let mut reach = vec![vec![false; n]; n];
        for (a, files) in mods.values().enumerate() {
            for f in files {
                let text = code(&std::fs::read_to_string(f).unwrap());
                let in_dir = f.parent() == Some(dir.as_path());
                for (b, name) in names.iter().enumerate() {
                    if a != b
                        && (names_after(&text, &prefix, name)
                            || names_in_group(&text, &prefix, name)
                            || (in_dir && names_after(&text, "super::", name)))
                    {
                        reach[a][b] = true;
                    }
                }
            }
        }
        for m in 0..n {
            for a in 0..n {
                for b in 0..n {
                    reach[a][b] |= reach[a][m] && reach[m][b];
                }
            }
        }
        let mut seen = vec![false; n];
        for a in 0..n {
            if seen[a] {
                continue;
            }
            let circle: Vec<&str> = (0..n)
                .filter(|&b| b == a || (reach[a][b] && reach[b][a]))
                .map(|b| names[b].as_str())
                .collect();
            if circle.len() > 1 {
                for b in (0..n).filter(|&b| reach[a][b] && reach[b][a]) {
                    seen[b] = true;
                }
                circles.push(format!("{}: {}", dir.display(), circle.join(" <-> ")));
            }
        }
    }
    circles
}

#[test]
fn no_two_modules_of_one_folder_import_each_other() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut checked = 0;
    let mut circles = Vec::new();
    for name in CRATES {
        circles.extend(sibling_circles(&crates.join(name).join("src")));
        checked += 1;
    }
    assert_eq!(checked, 5);
    assert!(
        circles.is_empty(),
        "sibling modules that import each other: {circles:#?}"
    );
}

/// The circle finder finds a circle: two modules that name each other.
#[test]
fn the_circle_finder_finds_a_circle() {
    let dir = std::env::temp_dir().join(format!("compare-circles-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("deep")).unwrap();
    std::fs::write(dir.join("a.rs"), "use super::b::X;\n").unwrap();
    std::fs::write(dir.join("b.rs"), "use crate::{a, c};\n// crate::d\n").unwrap();
    std::fs::write(
        dir.join("c.rs"),
        "pub struct C;\n#[cfg(test)]\nuse crate::b;\n",
    )
    .unwrap();
    std::fs::write(dir.join("deep/mod.rs"), "use crate::deep::e::E;\n").unwrap();
    std::fs::write(dir.join("deep/e.rs"), "use crate::deep::f;\n").unwrap();
    std::fs::write(dir.join("deep/f.rs"), "use super::e;\n").unwrap();
    let circles = sibling_circles(&dir);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(circles.len(), 2, "{circles:?}");
    assert!(circles[0].ends_with(": a <-> b"), "{circles:?}");
    assert!(circles[1].ends_with("deep: e <-> f"), "{circles:?}");
}
