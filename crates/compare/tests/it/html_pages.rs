//! The HTML pages (`index.html` of a folder, each case's page, a sweep's):
//! one row per case with both verdicts, in the order of the report's error,
//! every link and figure present on disk, user text escaped, the same bytes
//! from the same folder, nothing stale after a case is removed, failures
//! kept on the page with their reasons, and a run, a sweep and an
//! identification into one folder listed together. (The pages in a real
//! browser: tools/browser-check, which `.ci/run` runs.)

use crate::common::{case, run, scratch, stderr, sweep};
use std::path::{Path, PathBuf};

/// The values of every `attr="..."` in `html`, unescaped of `&amp;`.
fn attrs(html: &str, attr: &str) -> Vec<String> {
    let key = format!(" {attr}=\"");
    html.match_indices(&key)
        .map(|(i, _)| {
            let rest = &html[i + key.len()..];
            rest[..rest.find('"').unwrap()].replace("&amp;", "&")
        })
        .collect()
}

/// `%XX` decoded.
fn decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            out.push(u8::from_str_radix(&s[i + 1..i + 3], 16).unwrap());
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).unwrap()
}

/// Every `href` and `src` of the page at `page` that does not resolve: a
/// `#fragment` without its id, a relative path without its file, any
/// absolute URL (the pages must work with no network).
fn broken_links(page: &Path) -> Vec<String> {
    let html = std::fs::read_to_string(page).unwrap();
    let ids = attrs(&html, "id");
    let dir = page.parent().unwrap();
    let mut broken = Vec::new();
    for link in attrs(&html, "href").into_iter().chain(attrs(&html, "src")) {
        if let Some(id) = link.strip_prefix('#') {
            if !ids.iter().any(|i| i == id) {
                broken.push(link);
            }
        } else if link.contains(':') || link.starts_with('/') || !dir.join(decode(&link)).exists() {
            broken.push(link);
        }
    }
    broken
}

/// The rows of the cases' table.
fn table_rows(html: &str) -> Vec<&str> {
    let start = html
        .find("<table class=\"cases\">")
        .expect("a cases' table");
    let body = &html[start..];
    let body = &body[body.find("<tbody>").unwrap()..body.find("</tbody>").unwrap()];
    body.split("<tr").skip(1).collect()
}

/// `run CASES... --out DIR`, which must succeed.
fn run_into(dir: &Path, cases: &[PathBuf]) {
    let mut args = vec!["run".to_owned()];
    args.extend(cases.iter().map(|c| c.display().to_string()));
    args.extend(["--out".to_owned(), dir.display().to_string()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// `run-all --cases CASES --out DIR`.
fn run_all_into(dir: &Path, cases: &Path) -> std::process::Output {
    run(&[
        "run-all",
        "--cases",
        cases.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ])
}

/// A copy of a bundled case with its name and description replaced.
fn renamed(dir: &Path, from: &str, name: &str, description: &str) -> PathBuf {
    let text = std::fs::read_to_string(case(from)).unwrap();
    let mut out = String::new();
    for line in text.lines() {
        if line.starts_with("name = ") {
            out.push_str(&format!("name = {name:?}\n"));
        } else if line.starts_with("description = ") {
            out.push_str(&format!("description = {description:?}\n"));
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, out).unwrap();
    file
}

/// The case pages of `out` that the rows link to, each with no broken link.
fn case_pages(out: &Path, names: &[&str]) -> Vec<String> {
    names
        .iter()
        .map(|name| {
            let page = out.join(name).join("index.html");
            assert_eq!(broken_links(&page), Vec::<String>::new(), "{name}");
            std::fs::read_to_string(&page).unwrap()
        })
        .collect()
}

#[test]
fn run_all_page_has_one_row_per_case_file_and_every_link_resolves() {
    let dir = scratch("page-run-all");
    let cases = dir.join("cases");
    std::fs::create_dir_all(&cases).unwrap();
    for name in [
        "vaughn1968_tricyclic.toml",
        "vaughn1968_epicyclic_nogravity.toml",
        "deck_rocket.toml",
    ] {
        std::fs::copy(case(name), cases.join(name)).unwrap();
    }
    let out = dir.join("out");
    let run_all = || {
        let o = run_all_into(&out, &cases);
        assert!(o.status.success(), "{}", stderr(&o));
    };
    run_all();
    let page = out.join("index.html");
    let html = std::fs::read_to_string(&page).unwrap();
    let rows = table_rows(&html);
    assert_eq!(rows.len(), 3, "{html}");
    // By the report's error, largest first (README: 27.526 %, 0.624 %,
    // 0.080 %), each with both verdicts in words.
    let names = [
        "deck-rocket",
        "vaughn1968-tricyclic",
        "vaughn1968-epicyclic-nogravity",
    ];
    for (row, name) in rows.iter().zip(names) {
        assert!(
            row.contains(&format!("href=\"{name}/index.html\"")),
            "{row}"
        );
        assert!(row.contains("data-verdict=\"theory\""), "{row}");
        assert!(row.contains(">within limits<"), "{row}");
    }
    assert!(rows[0].contains(">does not hold<") && rows[0].contains("27.526%"));
    assert!(
        rows[0].contains("the nonlinear coefficients: 1.126% once followed"),
        "{}",
        rows[0]
    );
    assert!(rows[1].contains(">holds<") && rows[1].contains("0.624%"));
    assert!(
        html.contains(
            "The report's theory holds for <strong>2 of 3</strong> cases at 1.5 % of the peak angle; \
             the extended theory for <strong>3 of 3</strong>; regression: 3 within limits."
        ),
        "{html}"
    );
    // The index draws only the patterns; each case's page its own figures,
    // every one with alt text, every link and figure on disk.
    assert_eq!(html.matches("<img ").count(), 2);
    assert_eq!(broken_links(&page), Vec::<String>::new());
    let pages = case_pages(&out, &names);
    // deck-rocket's quasi-linear step adds the amplitude plane and the arms.
    for (p, figures) in pages.iter().zip([5, 3, 3]) {
        assert_eq!(p.matches("<img ").count(), figures, "{p}");
        assert_eq!(p.matches(" alt=\"").count(), figures);
        assert!(p.contains("data-verdict=\"regression\""));
    }
    assert!(pages[1].contains("(0.624%)"), "{}", pages[1]);
    assert!(!html.contains("<script"), "no script on the page");
    // The same folder gives the same bytes.
    run_all();
    assert_eq!(std::fs::read_to_string(&page).unwrap(), html);
    assert_eq!(case_pages(&out, &names), pages);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn user_text_is_escaped_on_the_page() {
    let dir = scratch("page-escape");
    let hostile = "<script>alert('x')</script> & \"quoted\" <img src=x onerror=alert(1)>";
    let file = renamed(&dir, "vaughn1968_tricyclic.toml", "x.y_z-1", hostile);
    let out = dir.join("out");
    run_into(&out, &[file]);
    for page in [
        out.join("index.html"),
        out.join("x.y_z-1").join("index.html"),
    ] {
        let html = std::fs::read_to_string(page).unwrap();
        assert!(!html.contains("<script"), "{html}");
        assert!(!html.contains("<img src=x"), "{html}");
    }
    let html = std::fs::read_to_string(out.join("x.y_z-1").join("index.html")).unwrap();
    assert!(html.contains("&lt;script&gt;alert('x')&lt;/script&gt; &amp; &quot;quoted&quot;"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_run_shows_every_case_of_its_folder_and_none_that_was_removed() {
    let dir = scratch("page-merge");
    let out = dir.join("out");
    run_into(&out, &[case("vaughn1968_tricyclic.toml")]);
    run_into(&out, &[case("vaughn1968_epicyclic.toml")]);
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let rows = table_rows(&html);
    assert_eq!(rows.len(), 2);
    // 0.645 % before 0.624 %.
    assert!(rows[0].contains("vaughn1968-epicyclic"));
    assert!(rows[1].contains("vaughn1968-tricyclic"));
    // A folder removed by hand: the next run's page has no row of it, and
    // no link to it.
    std::fs::remove_dir_all(out.join("vaughn1968-tricyclic")).unwrap();
    run_into(&out, &[case("vaughn1968_epicyclic.toml")]);
    let page = out.join("index.html");
    let html = std::fs::read_to_string(&page).unwrap();
    assert_eq!(table_rows(&html).len(), 1);
    assert!(!html.contains("vaughn1968-tricyclic"), "{html}");
    assert_eq!(broken_links(&page), Vec::<String>::new());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn failed_and_unreadable_cases_keep_their_rows_with_why() {
    let dir = scratch("page-failed");
    let cases = dir.join("cases");
    std::fs::create_dir_all(&cases).unwrap();
    std::fs::copy(case("vaughn1968_tricyclic.toml"), cases.join("a_good.toml")).unwrap();
    let bad = std::fs::read_to_string(case("vaughn1968_epicyclic.toml"))
        .unwrap()
        .replace("ix = 3.37", "ix = -3.37");
    assert!(bad.contains("ix = -3.37"));
    std::fs::write(cases.join("b_bad.toml"), bad).unwrap();
    let out = dir.join("out");
    let o = run_all_into(&out, &cases);
    assert!(!o.status.success());
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let rows = table_rows(&html);
    assert_eq!(rows.len(), 2, "{html}");
    assert!(rows[0].contains(">within limits<"));
    assert!(rows[1].contains("b_bad.toml"), "{}", rows[1]);
    assert!(rows[1].contains(">not compared<"), "{}", rows[1]);
    assert!(
        rows[1].contains("vehicle.ix must be finite and &gt; 0, got -3.37"),
        "{}",
        rows[1]
    );
    assert!(
        html.contains("regression: 1 within limits, 1 not compared."),
        "{html}"
    );

    // A summary.json edited by hand into another case's: named, not fatal.
    let summary = out.join("vaughn1968-tricyclic").join("summary.json");
    let text = std::fs::read_to_string(&summary).unwrap();
    std::fs::write(
        &summary,
        text.replacen("\"vaughn1968-tricyclic\"", "\"someone-else\"", 1),
    )
    .unwrap();
    run_into(&out, &[case("vaughn1968_epicyclic_nogravity.toml")]);
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    let rows = table_rows(&html);
    assert_eq!(rows.len(), 2, "{html}");
    // The case that reads comes first: the other has no error to order by.
    assert!(rows[0].contains(">within limits<"), "{}", rows[0]);
    assert!(
        rows[1].contains("summary.json is of the case &quot;someone-else&quot;"),
        "{}",
        rows[1]
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn sweep_page_gives_its_axes_figures_and_failed_points_with_why() {
    let dir = scratch("page-sweep");
    let base = case("vaughn1968_epicyclic_nogravity.toml");
    let file = dir.join("fail.toml");
    std::fs::write(
        &file,
        format!(
            "name = \"fail\"\ndescription = \"a <b>bold</b> sweep\"\nbase = {:?}\n\
             [[axes]]\npath = \"aero.cm_alpha\"\nvalues = [-30.0, 30.0, -20.0]\n\
             [[axes]]\npath = \"flight.spin_rad_s\"\nvalues = [0.0]\n\
             [[axes]]\npath = \"run.t_end_s\"\nvalues = [5.0]\n",
            base.display().to_string()
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let o = sweep(&file, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = out.join("index.html");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains("a &lt;b&gt;bold&lt;/b&gt; sweep"), "{html}");
    assert!(html.contains("3 points, 2 ran, 1 failed."), "{html}");
    // Where the theory holds, in words: both points that ran.
    assert!(
        html.contains("the report's theory (exact) holds at 2 of 2 points (100 %)"),
        "{html}"
    );
    assert!(html.contains("1 of 3 points failed"), "{html}");
    assert!(html.contains("<code>aero.cm_alpha</code>"), "{html}");
    assert!(html.contains("-30 to 30, 3 values"), "{html}");
    // The failed point: its index, axis values and the reason.
    let failed = &html[html
        .find("<table class=\"failed\">")
        .expect("a table of failed points")..];
    assert!(failed.contains("tumbled"), "{failed}");
    assert!(failed.contains("<td class=\"num\">1</td>"), "{failed}");
    assert!(html.contains("href=\"points.csv\""));
    // Every figure the sweep drew is on the page.
    let svgs = std::fs::read_dir(&out)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "svg")
        })
        .count();
    assert_eq!(html.matches("<img ").count(), svgs, "{html}");
    assert_eq!(broken_links(&page), Vec::<String>::new());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_run_a_sweep_and_an_identification_share_one_folder_index() {
    let dir = scratch("page-shared");
    let out = dir.join("out");
    run_into(&out, &[case("vaughn1968_tricyclic.toml")]);
    let file = dir.join("spin.toml");
    std::fs::write(
        &file,
        format!(
            "name = \"spin\"\nbase = {:?}\n[[axes]]\npath = \"flight.spin_rad_s\"\nvalues = [0.0, 10.0, 20.0]\n",
            case("vaughn1968_tricyclic_nogravity.toml").display().to_string()
        ),
    )
    .unwrap();
    let o = sweep(&file, &out, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run(&[
        "identify",
        case("reference/vaughn1968_appendix_a_fit.toml")
            .to_str()
            .unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = out.join("index.html");
    let html = std::fs::read_to_string(&page).unwrap();
    // The case keeps its row; the sweep's and the identification's pages
    // are beside the index, and it links all three.
    assert_eq!(table_rows(&html).len(), 1, "{html}");
    for link in [
        "href=\"vaughn1968-tricyclic/index.html\"",
        "href=\"sweep.html\"",
        "href=\"identify.html\"",
    ] {
        assert!(html.contains(link), "{link}: {html}");
    }
    assert!(html.contains("holds at 3 of 3 points"), "{html}");
    // The identified coefficients, each path breakable at its dots.
    assert!(html.contains("<code>aero.<wbr>cm_alpha</code>"), "{html}");
    for p in ["index.html", "sweep.html", "identify.html"] {
        assert_eq!(broken_links(&out.join(p)), Vec::<String>::new(), "{p}");
    }
    // A later run keeps the sweep's and the identification's entries.
    run_into(&out, &[case("vaughn1968_epicyclic.toml")]);
    let html = std::fs::read_to_string(&page).unwrap();
    assert_eq!(table_rows(&html).len(), 2, "{html}");
    assert!(html.contains("href=\"sweep.html\"") && html.contains("href=\"identify.html\""));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_reference_comparison_joins_the_page_after_the_folders_cases() {
    let dir = scratch("page-reference");
    let out = dir.join("out");
    run_into(&out, &[case("vaughn1968_tricyclic.toml")]);
    let appendix_a = case("reference/vaughn1968_appendix_a_theory.csv");
    let o = run(&[
        "run",
        case("vaughn1968_epicyclic.toml").to_str().unwrap(),
        "--reference",
        appendix_a.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let page = out.join("index.html");
    let html = std::fs::read_to_string(&page).unwrap();
    let rows = table_rows(&html);
    assert_eq!(rows.len(), 2, "{html}");
    let reference = rows
        .iter()
        .find(|r| r.contains("data-case=\"vaughn1968-epicyclic\""))
        .expect("the reference comparison's row");
    // Held to its [check.reference] limits (cases/reference/README.md).
    assert!(reference.contains(">within limits<"), "{reference}");
    let pages = case_pages(&out, &["vaughn1968-epicyclic", "vaughn1968-tricyclic"]);
    assert!(pages[0].contains("the history <code>"), "{}", pages[0]);
    assert!(pages[0].contains("max_abs_deg"), "{}", pages[0]);
    // Each figure is captioned with what it draws: the reference history's
    // markers for the comparison, the 6-DOF's line for the folder's case
    // (in the alt text and the caption).
    assert_eq!(
        pages[0].matches("the reference history (markers)").count(),
        2
    );
    assert_eq!(pages[1].matches("the 6-DOF (line)").count(), 2);
    // A later run keeps it.
    run_into(&out, &[case("vaughn1968_tricyclic.toml")]);
    assert_eq!(std::fs::read_to_string(&page).unwrap(), html);
    assert_eq!(broken_links(&page), Vec::<String>::new());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_case_is_judged_at_its_own_agreement_percent() {
    let dir = scratch("page-agreement");
    let text = std::fs::read_to_string(case("vaughn1968_tricyclic.toml"))
        .unwrap()
        .replace("[check]\n", "[check]\nagreement_percent = 0.5\n");
    let file = dir.join("tight.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.join("out");
    run_into(&out, &[file]);
    // 0.624 % (README) is beyond 0.5 %; gravity's turn takes it to 0.025 %.
    let html =
        std::fs::read_to_string(out.join("vaughn1968-tricyclic").join("index.html")).unwrap();
    assert!(html.contains("at 0.5 % of the peak angle"), "{html}");
    assert!(
        html.contains("(0.624%): gravity: 0.025% once included."),
        "{html}"
    );
    let index = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(
        index.contains("<strong>0 of 1</strong> cases at 0.5 % of the peak angle"),
        "{index}"
    );
    let summary =
        std::fs::read_to_string(out.join("vaughn1968-tricyclic").join("summary.json")).unwrap();
    assert!(summary.contains("\"holds_from\": \"gravity\""), "{summary}");
    std::fs::remove_dir_all(dir).unwrap();
}
