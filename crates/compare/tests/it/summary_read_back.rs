//! `summary.json` is read back (by the page, for the cases of earlier runs)
//! through the type that writes it, `CaseSummary`: what it reads must be
//! what was written, so that writing it again gives the same bytes, for
//! every committed summary and for the summaries with what is rarest in
//! them (undefined numbers written as `null`, methods that do not apply, a
//! fit that failed, a comparison against a reference history).

use crate::common::{case, run, s, scratch, stderr, variant};
use case::ValidCase;
use compare::report::comparison::Comparison;
use compare::report::summary::CaseSummary;
use std::path::Path;
use tricyclic::Method;

/// `text` read as a CaseSummary and written again as `run` writes it.
fn written_again(text: &str) -> String {
    let summary: CaseSummary = serde_json::from_str(text).unwrap();
    serde_json::to_string_pretty(&summary).unwrap() + "\n"
}

#[test]
fn every_committed_summary_reads_back_as_written() {
    let results = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../results");
    let mut read = 0;
    for entry in std::fs::read_dir(&results).unwrap() {
        let file = entry.unwrap().path().join("summary.json");
        let Ok(text) = std::fs::read_to_string(&file) else {
            continue;
        };
        assert_eq!(written_again(&text), text, "{}", file.display());
        read += 1;
    }
    assert!(read >= 16, "only {read} summaries in results/");
}

#[test]
fn undefined_numbers_and_methods_that_do_not_apply_read_back_as_written() {
    let dir = scratch("summary-read-back");
    // Statically unstable and not rolling: the roots are real (w1 = 0, so
    // p / w1 is undefined), Vaughn's forms do not apply, and the motion
    // grows (so quickly that the 6-DOF is stopped at 0.3 s, before it
    // tumbles).
    let file = variant(
        &dir,
        "unstable.toml",
        "vaughn1968_epicyclic_nogravity.toml",
        &[
            ("cm_alpha = -30.0 ", "cm_alpha = 30.0 "),
            ("spin_rad_s = 37.7", "spin_rad_s = 0.0"),
            ("t_end_s = 1.1", "t_end_s = 0.3"),
        ],
    );
    let case = ValidCase::load(&file).unwrap();
    let cmp = Comparison::sixdof(&case, Method::Exact, *case.grid()).unwrap();
    let text = serde_json::to_string_pretty(&CaseSummary::with_fit(&cmp)).unwrap() + "\n";
    assert!(text.contains(": null"), "{text}");
    assert!(text.contains("\"error\": \""), "{text}");
    assert_eq!(written_again(&text), text);
    // Without the fit, as `check` computes it.
    let text = serde_json::to_string_pretty(&CaseSummary::new(&cmp)).unwrap() + "\n";
    assert_eq!(written_again(&text), text);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_reference_comparison_reads_back_as_written() {
    let dir = scratch("summary-read-back-reference");
    let o = run(&[
        "run",
        s(&case("vaughn1968_epicyclic.toml")),
        "--reference",
        s(&case("reference/vaughn1968_appendix_a_theory.csv")),
        "--out",
        s(&dir),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(dir.join("vaughn1968-epicyclic/summary.json")).unwrap();
    assert!(text.contains("\"reference\": "), "{text}");
    assert_eq!(written_again(&text), text);
    std::fs::remove_dir_all(dir).unwrap();
}
