//! Bundles the repository's `cases/` folder into the extension, so that the
//! package's `tricyclic_compare.cases` has the bundled cases (and the decks,
//! histories and fit files they name) wherever it is installed: writes
//! `$OUT_DIR/bundled.rs`, a list of (path under cases/, bytes) in path order.

use std::path::{Path, PathBuf};

fn files(dir: &Path, under: &Path, out: &mut Vec<(String, PathBuf)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: cannot read: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .expect("a UTF-8 name");
        if name.starts_with('.') {
            continue;
        }
        let rel = under.join(name);
        if path.is_dir() {
            files(&path, &rel, out);
        } else {
            out.push((rel.to_str().expect("a UTF-8 path").replace('\\', "/"), path));
        }
    }
}

fn main() {
    let cases = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let cases = cases
        .canonicalize()
        .expect("the repository's cases/ folder");
    println!("cargo:rerun-if-changed={}", cases.display());
    let mut list = Vec::new();
    files(&cases, Path::new(""), &mut list);
    let mut code =
        String::from("/// The bundled cases/ folder: (path under cases/, bytes), in path order.\n");
    code.push_str("pub(crate) static BUNDLED: &[(&str, &[u8])] = &[\n");
    for (rel, path) in &list {
        println!("cargo:rerun-if-changed={}", path.display());
        code.push_str(&format!(
            "    ({rel:?}, include_bytes!({:?})),\n",
            path.display().to_string()
        ));
    }
    code.push_str("];\n");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("bundled.rs");
    std::fs::write(&out, code).unwrap_or_else(|e| panic!("{}: cannot write: {e}", out.display()));
}
