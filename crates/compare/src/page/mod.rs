//! HTML pages: one page to look at for a folder of results.
//!
//! | module | page |
//! |---|---|
//! | [`index`] | `index.html` of a folder of cases (or of more than one sweep or identification): the verdicts, the sweeps' and identifications' headlines |
//! | [`case`] | `NAME/index.html`: one case, its verdicts first |
//! | [`sweep`] | a sweep's page: its axes, where the theory holds, figures and failed points |
//! | [`identify`] | an identification's page: its coefficients with their standard errors, its flights |
//! | [`folder`] | a case of a folder as its pages show it: its summary (this run's, or an earlier run's read back) and files |
//!
//! Which of them a folder gets is decided above this module, where the folder is read.
//!
//! The pages are static files with no script and nothing fetched from the
//! network: the style sheet is inline, the figures are the SVG files
//! already drawn beside them, linked by relative paths, so that a page
//! reads the same from `file://`, from a CI artefact and from a web server.
//! They are written with maud's templates, which escape every value they
//! are given (case names, descriptions and warnings are user input), and
//! hold no date or path of the machine: the same folder gives the same
//! bytes. A control character or bidirectional override in what a page
//! shows (a description, a path, a message) is shown escaped, as the
//! terminal shows it (`\n`, `\u{1b}`, `\u{202e}`: `crate::text`), never as
//! the character, once for every page ([`page`]). A verdict is given in words ("holds", "does not hold"; the
//! regression check's "within limits", "outside limits") as well as in
//! colour; a number that is undefined is `n/a`, as in `summary.md`.

pub(crate) mod case;
pub(crate) mod folder;
pub(crate) mod identify;
pub(crate) mod index;
pub(crate) mod sweep;

pub(crate) use crate::report::cells::percent;
use crate::report::cells::text;
use maud::{DOCTYPE, Markup, PreEscaped, html};
use std::path::Path;

/// The style sheet of every page (inline: no file to lose, no network).
const STYLE: &str = include_str!("page.css");

/// A whole page: `title` in the head and as the first heading, then `body`.
/// Every hidden character of the title and the body (which are user text
/// and the tool's own markup, which has none) is shown escaped.
pub(crate) fn page(title: &str, body: Markup) -> String {
    let title = crate::text::shown(title);
    let body = PreEscaped(crate::text::shown(&body.into_string()).into_owned());
    html! {
        (DOCTYPE)
        html lang="en" {
            head {
                meta charset="utf-8";
                meta name="viewport" content="width=device-width, initial-scale=1";
                meta name="generator" content=(concat!("tricyclic-compare ", env!("CARGO_PKG_VERSION")));
                title { (title) }
                style { (PreEscaped(STYLE)) }
            }
            body {
                main {
                    h1 { (title) }
                    (body)
                }
            }
        }
    }
    .into_string()
        + "\n"
}

/// A number with `digits` significant digits, or `n/a` where undefined.
pub(crate) fn number(x: Option<f64>, digits: usize) -> String {
    text(x, |v| {
        if v == 0.0 {
            return "0".to_owned();
        }
        let magnitude = v.abs().log10().floor() as i32;
        if (-4..6).contains(&magnitude) {
            let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
            format!("{v:.decimals$}")
        } else {
            format!("{v:.prec$e}", prec = digits.saturating_sub(1))
        }
    })
}

/// A path relative to the page, for `href` and `src`: each segment
/// percent-encoded but for letters, digits and `-._~`, joined by `/`.
pub(crate) fn href(segments: &[&str]) -> String {
    segments
        .iter()
        .map(|s| {
            s.bytes()
                .map(|b| {
                    if b.is_ascii_alphanumeric() || b"-._~".contains(&b) {
                        (b as char).to_string()
                    } else {
                        format!("%{b:02X}")
                    }
                })
                .collect::<String>()
        })
        .collect::<Vec<_>>()
        .join("/")
}

/// The names in `dir` that are not hidden (temporaries are) and whose
/// type `keep` accepts (symlinks are neither files nor folders here), by
/// name; none where it cannot be read.
fn names_in(dir: &Path, keep: fn(&std::fs::FileType) -> bool) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .filter(|e| e.file_type().is_ok_and(|t| keep(&t)))
        .filter_map(|e| e.file_name().into_string().ok())
        .filter(|n| !n.starts_with('.'))
        .collect();
    names.sort();
    names
}

/// The regular files of `dir` that are not hidden, by name.
pub(crate) fn files_in(dir: &Path) -> Vec<String> {
    names_in(dir, std::fs::FileType::is_file)
}

/// The subfolders of `dir` that are not hidden, by name.
pub(crate) fn folders_in(dir: &Path) -> Vec<String> {
    names_in(dir, std::fs::FileType::is_dir)
}

/// The regression verdict: the case against the limits of its own
/// `[check]` table, in words and in colour. It says whether the numbers
/// moved, not whether the theory holds ([`theory_badge`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Regression {
    /// Every limit holds.
    Within,
    /// A limit is broken.
    Outside,
    /// The case has no limits to hold.
    NoLimits,
    /// The case could not be compared.
    NotCompared,
}

impl Regression {
    /// The words shown.
    pub(crate) fn word(self) -> &'static str {
        match self {
            Self::Within => "within limits",
            Self::Outside => "outside limits",
            Self::NoLimits => "no limits",
            Self::NotCompared => "not compared",
        }
    }

    /// The badge: the words on their colour.
    pub(crate) fn badge(self) -> Markup {
        let class = match self {
            Self::Within => "badge pass",
            Self::Outside => "badge fail",
            Self::NoLimits => "badge none",
            Self::NotCompared => "badge error",
        };
        html! { span class=(class) { (self.word()) } }
    }
}

/// Whether a theory holds, as a badge: "holds", "does not hold" or
/// "undefined" on its colour.
pub(crate) fn theory_badge(holds: Option<bool>) -> Markup {
    let (class, word) = match holds {
        Some(true) => ("badge holds", "holds"),
        Some(false) => ("badge fails", "does not hold"),
        None => ("badge none", "undefined"),
    };
    html! { span class=(class) { (word) } }
}

/// A page's table of contents: `(fragment, title)` links.
pub(crate) fn contents(entries: &[(&str, &str)]) -> Markup {
    html! {
        nav.toc aria-label="contents" {
            span.muted { "Contents: " }
            @for (i, (id, title)) in entries.iter().enumerate() {
                @if i > 0 { " · " }
                a href={ "#" (id) } { (title) }
            }
        }
    }
}

/// A figure: the SVG at `src`, linked to itself at full size, with its
/// alt text and a caption.
pub(crate) fn figure(src: &str, alt: &str, caption: &str) -> Markup {
    html! {
        figure {
            a href=(src) {
                img src=(src) alt=(alt) loading="lazy";
            }
            figcaption { (caption) }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn user_text_is_escaped_everywhere() {
        let page = page(
            "<script>alert(1)</script> & \"q\"",
            html! { p title=("\"><img src=x onerror=alert(1)>") { ("<b>") } },
        );
        assert!(!page.contains("<script>alert"), "{page}");
        assert!(!page.contains("<img src=x"), "{page}");
        assert!(!page.contains("<b>"), "{page}");
        assert!(page.contains("&lt;script&gt;alert(1)&lt;/script&gt; &amp;"));
        assert!(page.contains("&quot;&gt;&lt;img src=x"));
    }

    #[test]
    fn control_characters_and_overrides_are_shown_escaped() {
        let page = page(
            "name\u{1b}[31m",
            html! { p { ("line\nforged \0 \u{202e}txt é α 中") } p title=("\u{7}") { "x" } },
        );
        let body = &page[page.find("<body>").unwrap()..];
        assert!(
            !body.chars().any(|c| c != '\n' && crate::text::is_hidden(c)),
            "{body:?}"
        );
        assert!(
            body.contains("line\\nforged \\0 \\u{202e}txt é α 中"),
            "{body}"
        );
        assert!(body.contains("title=\"\\u{7}\""), "{body}");
        assert!(page.contains("<title>name\\u{1b}[31m</title>"), "{page}");
    }

    #[test]
    fn hrefs_encode_everything_but_unreserved_bytes() {
        assert_eq!(href(&["a b", "c.svg"]), "a%20b/c.svg");
        assert_eq!(href(&["\"><x", "#?%"]), "%22%3E%3Cx/%23%3F%25");
        assert_eq!(href(&["é"]), "%C3%A9");
    }

    #[test]
    fn undefined_numbers_read_n_a() {
        assert_eq!(percent(None), "n/a");
        assert_eq!(percent(Some(f64::NAN)), "n/a");
        assert_eq!(percent(Some(0.006240196)), "0.624%");
        assert_eq!(number(Some(f64::INFINITY), 4), "n/a");
        assert_eq!(number(Some(-0.0759), 4), "-0.07590");
        assert_eq!(number(Some(37.7), 4), "37.70");
        assert_eq!(number(Some(-3981.48), 4), "-3981");
        assert_eq!(number(Some(1.25e-7), 3), "1.25e-7");
        assert_eq!(number(Some(0.0), 3), "0");
    }
}
