//! The repository's Markdown renders as intended: README.md and every `.md`
//! file under docs/, cases/ and examples/, parsed by pulldown-cmark (a
//! CommonMark parser, with GitHub's tables, strikethrough, task lists and
//! footnotes), must have
//!
//! - no fenced code block left open (a missing closing fence swallows the
//!   rest of the file, or of its list item or quote, into code);
//! - no line outside code that starts with `#` and a space but is not
//!   parsed as a heading (in an HTML block, past six `#`, ...);
//! - no relative link or image whose target does not exist, and no
//!   `#fragment` (on the same page or on another `.md` page) that is none of
//!   the target's headings, as GitHub makes their anchors (lower case,
//!   punctuation dropped, spaces as `-`, `-1`, `-2` for repeats).
//!
//! Links with a scheme (`https:`, `mailto:`) are not followed.

use crate::common::scratch;
use pulldown_cmark::{CodeBlockKind, Event, LinkType, Options, Parser, Tag, TagEnd};
use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;
use std::path::{Component, Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

fn options() -> Options {
    Options::ENABLE_TABLES
        | Options::ENABLE_STRIKETHROUGH
        | Options::ENABLE_TASKLISTS
        | Options::ENABLE_FOOTNOTES
}

/// README.md and every `.md` below docs/, cases/ and examples/, sorted.
fn markdown_files(root: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if name.starts_with('.') || name == "node_modules" || name == "target" {
                continue;
            }
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "md") {
                out.push(path);
            }
        }
    }
    let mut files = vec![root.join("README.md")];
    for dir in ["docs", "cases", "examples"] {
        walk(&root.join(dir), &mut files);
    }
    files.sort();
    files
}

/// The byte offset at which each line starts.
fn line_starts(text: &str) -> Vec<usize> {
    std::iter::once(0)
        .chain(text.match_indices('\n').map(|(at, _)| at + 1))
        .collect()
}

/// The 1-based line of byte `offset`.
fn line_of(starts: &[usize], offset: usize) -> usize {
    starts.partition_point(|&s| s <= offset)
}

/// GitHub's anchor of a heading's text.
fn slug(text: &str) -> String {
    text.to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || *c == '-' || *c == '_' || *c == ' ')
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// What one file's parse gives: its problems, its headings' anchors and
/// its links (line, destination).
struct Parsed {
    problems: Vec<String>,
    anchors: BTreeSet<String>,
    links: Vec<(usize, String)>,
}

/// Whether the last line of a fenced block's source closes its opening
/// fence (`fence`: the run of backticks or tildes that opened it).
fn closes(source: &str, fence: &str) -> bool {
    let Some(last) = source.trim_end_matches(['\n', '\r']).lines().last() else {
        return false;
    };
    // The closing fence may sit in a quote or a list item, after spaces.
    let last = last.trim_start_matches([' ', '>', '\t']);
    let last = last.trim_end();
    let mark = fence.chars().next().unwrap();
    last.len() >= fence.len() && last.chars().all(|c| c == mark)
}

fn parse(label: &str, text: &str) -> Parsed {
    let starts = line_starts(text);
    let mut problems = Vec::new();
    let mut code_lines = BTreeSet::new();
    let mut heading_lines = BTreeSet::new();
    let mut headings = Vec::new();
    let mut links = Vec::new();
    let mut heading: Option<String> = None;
    for (event, range) in Parser::new_ext(text, options()).into_offset_iter() {
        let Range { start, end } = range;
        match event {
            Event::Start(Tag::CodeBlock(kind)) => {
                let (first, last) = (line_of(&starts, start), line_of(&starts, end.max(1) - 1));
                code_lines.extend(first..=last);
                if let CodeBlockKind::Fenced(_) = kind {
                    let source = &text[start..end];
                    let fence: String = source
                        .trim_start()
                        .chars()
                        .take_while(|&c| c == '`' || c == '~')
                        .collect();
                    let lines = source.trim_end_matches(['\n', '\r']).lines().count();
                    if lines < 2 || !closes(source, &fence) {
                        problems.push(format!(
                            "{label}:{first}: the fenced code block opened here is never closed \
                             (it runs to line {last}, the end of the file or of its container)"
                        ));
                    }
                }
            }
            Event::Start(Tag::Heading { .. }) => {
                heading_lines.insert(line_of(&starts, start));
                heading = Some(String::new());
            }
            Event::End(TagEnd::Heading(_)) => headings.push(heading.take().unwrap_or_default()),
            Event::Text(t) | Event::Code(t) => {
                if let Some(h) = heading.as_mut() {
                    h.push_str(&t);
                }
            }
            Event::Start(
                Tag::Link {
                    link_type,
                    dest_url,
                    ..
                }
                | Tag::Image {
                    link_type,
                    dest_url,
                    ..
                },
            ) if !matches!(link_type, LinkType::Autolink | LinkType::Email) => {
                links.push((line_of(&starts, start), dest_url.into_string()));
            }
            _ => {}
        }
    }
    for (k, line) in text.lines().enumerate() {
        let n = k + 1;
        let hashes = line.chars().take_while(|&c| c == '#').count();
        let spaced = hashes > 0 && line[hashes..].starts_with([' ', '\t']);
        if spaced && !code_lines.contains(&n) && !heading_lines.contains(&n) {
            problems.push(format!(
                "{label}:{n}: `{line}` starts like a heading but is not parsed as one"
            ));
        }
    }
    let mut anchors = BTreeSet::new();
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    for h in &headings {
        let base = slug(h);
        let count = seen.entry(base.clone()).or_insert(0);
        anchors.insert(if *count == 0 {
            base.clone()
        } else {
            format!("{base}-{count}")
        });
        *count += 1;
    }
    Parsed {
        problems,
        anchors,
        links,
    }
}

/// `%XX` escapes decoded (a link to a file name with a space).
fn percent_decoded(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        let escaped = (bytes[k] == b'%' && k + 2 < bytes.len())
            .then(|| std::str::from_utf8(&bytes[k + 1..k + 3]).ok())
            .flatten()
            .and_then(|hex| u8::from_str_radix(hex, 16).ok());
        match escaped {
            Some(b) => {
                out.push(b);
                k += 3;
            }
            None => {
                out.push(bytes[k]);
                k += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// A link with a scheme (`https:`, `mailto:`) or a protocol-relative one.
fn is_external(dest: &str) -> bool {
    if dest.starts_with("//") {
        return true;
    }
    let scheme: String = dest
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || "+.-".contains(*c))
        .collect();
    !scheme.is_empty() && dest[scheme.len()..].starts_with(':')
}

/// `a/b/../c` as `a/c`, without touching the file system.
fn normalised(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

/// The pages read so far, each parsed once.
struct Pages<'a> {
    root: &'a Path,
    parsed: BTreeMap<PathBuf, Option<Parsed>>,
}

impl Pages<'_> {
    fn label(&self, path: &Path) -> String {
        path.strip_prefix(self.root)
            .unwrap_or(path)
            .to_string_lossy()
            .into_owned()
    }

    /// The parse of `path`, None where it cannot be read.
    fn get(&mut self, path: &Path) -> Option<&Parsed> {
        if !self.parsed.contains_key(path) {
            let label = self.label(path);
            let parsed = std::fs::read_to_string(path)
                .ok()
                .map(|text| parse(&label, &text));
            self.parsed.insert(path.to_path_buf(), parsed);
        }
        self.parsed[path].as_ref()
    }
}

/// The problems of every file of `files`: its own, and its relative links'.
/// `root` is the repository's folder (a link starting with `/`, as GitHub
/// reads it, is from there); links may not leave it.
fn problems_of(root: &Path, files: &[PathBuf]) -> Vec<String> {
    links_checked(root, files).0
}

/// The problems, and how many relative links and anchors were checked.
fn links_checked(root: &Path, files: &[PathBuf]) -> (Vec<String>, usize, usize) {
    let (mut links_seen, mut anchors_seen) = (0, 0);
    let mut pages = Pages {
        root,
        parsed: BTreeMap::new(),
    };
    let mut problems = Vec::new();
    for file in files {
        let (own, links) = {
            let p = pages
                .get(file)
                .unwrap_or_else(|| panic!("{}: cannot read", file.display()));
            (p.problems.clone(), p.links.clone())
        };
        problems.extend(own);
        for (line, dest) in links {
            if is_external(&dest) {
                continue;
            }
            links_seen += 1;
            let at = format!("{}:{line}: link `{dest}`", pages.label(file));
            let (path, fragment) = match dest.split_once('#') {
                Some((p, f)) => (p, Some(f)),
                None => (dest.as_str(), None),
            };
            let path = percent_decoded(path);
            let target = if path.is_empty() {
                file.clone()
            } else if let Some(from_root) = path.strip_prefix('/') {
                root.join(from_root)
            } else {
                file.parent().unwrap().join(&path)
            };
            let target = normalised(&target);
            if !target.starts_with(root) {
                problems.push(format!("{at}: leaves the repository"));
                continue;
            }
            if !target.exists() {
                let label = pages.label(&target);
                problems.push(format!("{at}: {label} does not exist"));
                continue;
            }
            let Some(fragment) = fragment.filter(|f| !f.is_empty()) else {
                continue;
            };
            let page = if target.is_dir() {
                target.join("README.md")
            } else {
                target
            };
            if page.extension().is_none_or(|e| e != "md") {
                continue; // an anchor in another kind of file is not checked
            }
            anchors_seen += 1;
            let label = pages.label(&page);
            let fragment = percent_decoded(fragment);
            match pages.get(&page) {
                Some(p) if p.anchors.contains(&fragment) => {}
                Some(p) => problems.push(format!(
                    "{at}: {label} has no heading with the anchor #{fragment} (it has: {})",
                    p.anchors.iter().cloned().collect::<Vec<_>>().join(", ")
                )),
                None => problems.push(format!("{at}: {label} cannot be read")),
            }
        }
    }
    (problems, links_seen, anchors_seen)
}

#[test]
fn markdown_renders_as_commonmark() {
    let root = root();
    let files = markdown_files(&root);
    assert!(
        files.iter().any(|f| f.ends_with("docs/guide.md"))
            && files
                .iter()
                .any(|f| f.ends_with("docs/reference/outputs.md")),
        "the documents are found: {files:?}"
    );
    let (problems, links, anchors) = links_checked(&root, &files);
    // Not a vacuous pass: the documents link to each other and to headings.
    assert!(
        links >= 40 && anchors >= 20,
        "{links} links, {anchors} anchors"
    );
    assert!(
        problems.is_empty(),
        "{} Markdown problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn the_markdown_checks_catch_what_they_are_for() {
    let dir = scratch("markdown-checks");
    let dir = dir.canonicalize().unwrap();
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, text).unwrap();
        path
    };
    let check = |files: &[PathBuf]| problems_of(&dir, files);

    let good = write(
        "good.md",
        "# Title\n\n## A `run` and `run-all`: here\n\n## Repeat\n\n## Repeat\n\n\
         ```sh\n# a comment, in code\necho\n```\n\n- item\n\n  ```text\n  x\n  ```\n\n\
         > ```\n> quoted\n> ```\n\n    # indented code\n\n\
         [self](#a-run-and-run-all-here), [again](#repeat-1), [other](other.md#other-page), \
         [dir](sub/), [web](https://example.org/#x), ![img](pic.svg)\n",
    );
    write("other.md", "Other page\n==========\n");
    write("sub/README.md", "# Sub\n");
    write("pic.svg", "<svg/>");
    assert_eq!(check(std::slice::from_ref(&good)), Vec::<String>::new());

    let unclosed = write("unclosed.md", "# T\n\n```sh\necho\n\n# not a heading\n");
    let found = check(&[unclosed]);
    assert!(
        found.len() == 1 && found[0].contains("unclosed.md:3: the fenced code block"),
        "{found:?}"
    );
    let in_item = write(
        "in_item.md",
        "# T\n\n- item\n\n  ```sh\n  echo\n\n# After\n",
    );
    let found = check(&[in_item]);
    assert!(
        found.iter().any(|p| p.contains("in_item.md:5: the fenced")),
        "{found:?}"
    );

    let not_heading = write(
        "not_heading.md",
        "# T\n\n<div>\n# inside HTML\n</div>\n\n####### seven\n",
    );
    let found = check(&[not_heading]);
    assert!(
        found.len() == 2
            && found[0].contains("not_heading.md:4:")
            && found[1].contains("not_heading.md:7:"),
        "{found:?}"
    );

    let links = write(
        "links.md",
        "# T\n\n[a](missing.md) [b](other.md#nowhere) [c](#t) [d](#nope) \
         [e](../../outside.md) ![f](gone.svg)\n",
    );
    let found = check(&[links]);
    assert_eq!(found.len(), 5, "{found:?}");
    assert!(found[0].contains("`missing.md`") && found[0].contains("does not exist"));
    assert!(found[1].contains("#nowhere") && found[1].contains("no heading"));
    assert!(found[2].contains("`#nope`"));
    assert!(found[3].contains("leaves the repository"));
    assert!(found[4].contains("`gone.svg`"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn anchors_are_github_s() {
    assert_eq!(
        slug("A measured history: fit and --reference"),
        "a-measured-history-fit-and---reference"
    );
    assert_eq!(slug("tricyclic-compare theory"), "tricyclic-compare-theory");
    assert_eq!(
        slug("Sweeps on a cluster (Slurm)"),
        "sweeps-on-a-cluster-slurm"
    );
    assert_eq!(slug("[aero.deck]: a deck"), "aerodeck-a-deck");
    assert_eq!(slug("The report's own 6-DOF"), "the-reports-own-6-dof");
}
