//! The committed figures (every `.svg` under results/ and docs/figures/)
//! are readable where the pages show them: at most 600 px wide, and every
//! text at least 12 CSS px when the figure is shown 368 px wide on a phone,
//! `font-size * 368 / width >= 12` (`compare::readable`, which reads the
//! SVG as plotters writes it). `FIGURES_DIRS` (folders, `:`-separated)
//! checks other folders instead, e.g. a run into a scratch folder.

use std::path::{Path, PathBuf};

/// Every `.svg` file under `dir`, in name order.
fn svgs(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    paths.sort();
    for path in paths {
        if path.is_dir() {
            svgs(&path, out);
        } else if path.extension().is_some_and(|e| e == "svg") {
            out.push(path);
        }
    }
}

/// The folders checked: `FIGURES_DIRS`, else the committed figures'.
fn folders() -> Vec<PathBuf> {
    if let Some(dirs) = std::env::var_os("FIGURES_DIRS") {
        return std::env::split_paths(&dirs).collect();
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    vec![root.join("results"), root.join("docs/figures")]
}

#[test]
fn figures_readable_on_a_phone() {
    let mut files = Vec::new();
    for dir in folders() {
        svgs(&dir, &mut files);
    }
    assert!(!files.is_empty(), "no figures under {:?}", folders());
    let mut found = Vec::new();
    for file in &files {
        let svg = std::fs::read_to_string(file).unwrap();
        for problem in compare::readable::problems(&svg) {
            found.push(format!("{}: {problem}", file.display()));
        }
    }
    assert!(
        found.is_empty(),
        "{} problems in {} figures:\n{}",
        found.len(),
        files.len(),
        found.join("\n")
    );
}
