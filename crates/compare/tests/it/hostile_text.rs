//! User text that would reach the terminal or a page raw: a case whose
//! description, name or path holds a newline (a forged second message
//! line), an escape sequence (obeyed by the terminal), a NUL or a
//! bidirectional override (which reorders what follows it). Every message,
//! table and verdict line shows them escaped as Rust's `escape_debug`
//! spells them (`\n`, `\u{1b}`, `\0`, `\u{202e}`), and so does every page;
//! ordinary non-ASCII text stays as it is.

use crate::common::{bin, case, s, scratch, stderr, stdout};
use std::path::{Path, PathBuf};
use std::process::Output;

/// The characters that must never be shown raw: C0 but the newline that
/// ends a line, DEL, C1, the bidirectional embeddings, overrides,
/// isolates and marks, and the line and paragraph separators.
pub fn is_hidden(c: char) -> bool {
    (c.is_control() && c != '\n')
        || matches!(
            c,
            '\u{202a}'..='\u{202e}'
                | '\u{2066}'..='\u{2069}'
                | '\u{200e}'
                | '\u{200f}'
                | '\u{061c}'
                | '\u{2028}'
                | '\u{2029}'
        )
}

/// The hidden characters of `bytes` (as UTF-8, lossily), as code points.
pub fn hidden_in(bytes: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(bytes)
        .chars()
        .filter(|&c| is_hidden(c))
        .map(|c| format!("U+{:04X}", u32::from(c)))
        .collect()
}

/// The description the hostile cases carry, as TOML escapes: a newline
/// that would forge an error line, a colour escape, a NUL and a
/// right-to-left override, beside ordinary non-ASCII text.
const DESCRIPTION: &str =
    r#""line one\ntricyclic-compare: error: forged\u001b[31m red \u0000 nul \u202e evil, é α 中""#;

/// The Table I case with the hostile description, as `dir/file`.
fn hostile_case(dir: &Path, file: &str) -> PathBuf {
    let text = std::fs::read_to_string(case("vaughn1968_tricyclic.toml")).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let at = lines
        .iter()
        .position(|l| l.starts_with("description"))
        .unwrap();
    lines[at] = format!("description = {DESCRIPTION}");
    let path = dir.join(file);
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
    path
}

/// Asserts that neither stream of `o` holds a hidden character, and that
/// every line of stderr is one of the tool's messages (none forged).
fn shown_escaped(what: &str, o: &Output) {
    assert!(
        hidden_in(&o.stdout).is_empty(),
        "{what}: stdout shows {:?}: {}",
        hidden_in(&o.stdout),
        stdout(o)
    );
    assert!(
        hidden_in(&o.stderr).is_empty(),
        "{what}: stderr shows {:?}: {}",
        hidden_in(&o.stderr),
        stderr(o)
    );
    for line in stderr(o).lines() {
        assert!(
            line.starts_with("tricyclic-compare: ")
                && !line.starts_with("tricyclic-compare: error: forged"),
            "{what}: a line that is no message of the tool's: {line:?}"
        );
    }
}

#[test]
fn control_characters_in_a_case_are_escaped_in_every_message_and_table() {
    let dir = scratch("hostile-text");
    // A file name with a newline, an escape and an override (a NUL cannot
    // be in a file name).
    let file = "case\ntricyclic-compare: error: forged\u{1b}[31m\u{202e}.toml";
    let path = hostile_case(&dir, file);
    let out = dir.join("out");
    for args in [
        vec!["theory", s(&path)],
        vec!["theory", s(&path), "--json"],
        vec!["sixdof", s(&path)],
        vec!["run", s(&path), "--out", s(&out)],
        vec!["check", s(&path)],
        vec!["fit", s(&path)],
    ] {
        let o = bin().args(&args).output().unwrap();
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        shown_escaped(args[0], &o);
    }
    // The table shows the description on one line, escaped, with its
    // ordinary non-ASCII text as it is.
    let o = bin().args(["theory", s(&path)]).output().unwrap();
    assert!(
        stdout(&o).contains(
            "line one\\ntricyclic-compare: error: forged\\u{1b}[31m red \\0 nul \\u{202e} evil, é α 中"
        ),
        "{}",
        stdout(&o)
    );
    // --json is the same JSON value, with the characters JSON leaves raw
    // escaped as JSON escapes them.
    let o = bin().args(["theory", s(&path), "--json"]).output().unwrap();
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(
        json["description"],
        "line one\ntricyclic-compare: error: forged\u{1b}[31m red \0 nul \u{202e} evil, é α 中"
    );

    // Errors: a file that is not there, one that is not TOML, a deck whose
    // path holds a NUL, a name that breaks its rule.
    let missing = dir.join("missing\n\u{1b}]0;title\u{7}\u{202e}.toml");
    let broken = dir.join("broken\u{1b}[2J\u{202e}.toml");
    std::fs::write(&broken, "name = \n").unwrap();
    let deck = dir.join("deck.toml");
    let text = std::fs::read_to_string(case("deck_cubic.toml")).unwrap();
    std::fs::write(
        &deck,
        text.replace(
            "file = \"decks/cubic.csv\"",
            "file = \"decks/cu\\u0000b\\u001b[31mic\\u202e.csv\"",
        ),
    )
    .unwrap();
    let named = dir.join("named.toml");
    let text = std::fs::read_to_string(case("vaughn1968_tricyclic.toml")).unwrap();
    std::fs::write(
        &named,
        text.replace(
            "name = \"vaughn1968-tricyclic\"",
            "name = \"a\\nb\\u001b[31m\\u0000\\u202e\"",
        ),
    )
    .unwrap();
    for bad in [&missing, &broken, &deck, &named] {
        for args in [
            vec!["run", s(bad), "--out", s(&out)],
            vec!["theory", s(bad)],
            vec!["check", s(bad)],
        ] {
            let o = bin().args(&args).output().unwrap();
            assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
            shown_escaped(&format!("{args:?}"), &o);
            assert!(!stderr(&o).is_empty());
        }
    }
    let o = bin().args(["theory", s(&deck)]).output().unwrap();
    assert!(
        stderr(&o).contains("cu\\0b\\u{1b}[31mic\\u{202e}.csv"),
        "{}",
        stderr(&o)
    );
    // An option's value, refused by the command line's parser.
    let o = bin()
        .args(["run", s(&path), "--method", "x\u{1b}[31m\ny\u{202e}"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(hidden_in(&o.stderr).is_empty(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("x\\u{1b}[31m\\ny\\u{202e}"),
        "{}",
        stderr(&o)
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn control_characters_in_a_description_are_escaped_on_the_page() {
    let dir = scratch("hostile-page");
    let path = hostile_case(&dir, "hostile.toml");
    // A case that fails, from a path with a newline and an escape: its
    // row on the page gives the path and the reason.
    let broken = dir.join("broken\n\u{1b}[31m\u{202e}.toml");
    std::fs::write(&broken, "name = \n").unwrap();
    let out = dir.join("out");
    let o = bin()
        .args(["run", s(&path), s(&broken), "--out", s(&out)])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let mut pages = 0;
    for page in [
        out.join("index.html"),
        out.join("vaughn1968-tricyclic/index.html"),
    ] {
        let bytes = std::fs::read(&page).unwrap();
        let hidden = hidden_in(&bytes);
        assert!(hidden.is_empty(), "{}: {hidden:?}", page.display());
        pages += 1;
    }
    assert_eq!(pages, 2);
    let case_page = std::fs::read_to_string(out.join("vaughn1968-tricyclic/index.html")).unwrap();
    assert!(
        case_page.contains(
            "line one\\ntricyclic-compare: error: forged\\u{1b}[31m red \\0 nul \\u{202e} evil, é α 中"
        ),
        "the description, escaped, its ordinary text as it is"
    );
    let index = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(
        index.contains("broken\\n\\u{1b}[31m\\u{202e}.toml"),
        "{index}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}
