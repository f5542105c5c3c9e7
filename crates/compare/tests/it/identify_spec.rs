//! The fit file of identification from flights (`compare::identify::spec`):
//! a valid file loads every flight with its `set` values applied; each
//! broken rule is one error naming the fit file, the flight and the field.

use crate::common::{case, s, scratch};
use compare::identify::{InitialParameter, Spec};

/// A fit file in `dir` over the bundled epicyclic case and the report's
/// Appendix A 6-DOF columns, with `extra` appended to its flight.
fn fit_file(dir: &std::path::Path, free: &str, extra: &str) -> std::path::PathBuf {
    let path = dir.join("fit.toml");
    std::fs::write(
        &path,
        format!(
            "name = \"appendix-a\"\nfree = {free}\n\n[[flight]]\ncase = \"{}\"\nhistory = \"{}\"\n{extra}",
            s(&case("vaughn1968_epicyclic.toml")),
            s(&case("reference/vaughn1968_appendix_a_6dof.csv"))
        ),
    )
    .unwrap();
    path
}

#[test]
fn a_fit_file_loads_its_flights_with_their_set_values() {
    let dir = scratch("identify_spec_ok");
    let path = fit_file(
        &dir,
        "[\"aero.cm_alpha\", \"aero.cm_q_plus_alphadot\", \"aero.cn_alpha\"]",
        "set = { \"flight.speed\" = 4900.0, \"vehicle.mass\" = 5.0 }\n",
    );
    let spec = Spec::load(&path).unwrap();
    assert_eq!(spec.flights.len(), 1);
    let f = &spec.flights[0];
    assert_eq!(f.case.flight.speed, 4900.0);
    assert_eq!(f.history.records.len(), 23);
    assert_eq!(
        f.free_initial,
        [
            InitialParameter::AlphaDeg,
            InitialParameter::BetaDeg,
            InitialParameter::AlphaDotDegS,
            InitialParameter::BetaDotDegS
        ]
    );
}

#[test]
fn bad_fit_files_name_the_file_the_flight_and_the_field() {
    let dir = scratch("identify_spec_bad");
    let cases: [(&str, &str, &str); 9] = [
        ("[]", "", "free must name at least one coefficient"),
        (
            "[\"aero.cm_alpha\", \"aero.cm_alpha\"]",
            "",
            "free names aero.cm_alpha twice",
        ),
        (
            "[\"initial.alpha_deg\"]",
            "",
            "free names initial.alpha_deg, which is each flight's own initial state: give it in the flights' free_initial (\"alpha_deg\")",
        ),
        (
            "[\"aero.cm_alfa\"]",
            "",
            "free path aero.cm_alfa is not a number field of the case",
        ),
        (
            "[\"vehicle.mass\"]",
            "",
            "free path vehicle.mass has no value in the case: give the case a start value for it",
        ),
        (
            "[\"sixdof.method\"]",
            "",
            "free path sixdof.method is not a number field of the case",
        ),
        (
            "[\"aero.cm_alpha\"]",
            "free_initial = [\"alpha_deg\", \"alpha_deg\"]\n",
            "flight[0].free_initial names initial.alpha_deg twice",
        ),
        (
            "[\"aero.cm_alpha\"]",
            "set = { \"aero.cm_alpha\" = -31.0 }\n",
            "flight[0].set sets aero.cm_alpha, which free shares",
        ),
        (
            "[\"aero.cm_alpha\"]",
            "free_initial = [\"gamma_deg\"]\n",
            "unknown variant `gamma_deg`",
        ),
    ];
    for (free, extra, want) in cases {
        let path = fit_file(&dir, free, extra);
        let e = format!("{:#}", Spec::load(&path).unwrap_err());
        eprintln!("{e}");
        assert!(e.contains("fit.toml"), "{e}");
        assert!(e.contains(want), "{free} {extra}:\n{e}");
    }
    // A missing history names the flight and the file.
    let path = dir.join("fit.toml");
    std::fs::write(
        &path,
        format!(
            "name = \"x\"\nfree = [\"aero.cm_alpha\"]\n[[flight]]\ncase = \"{}\"\nhistory = \"nowhere.csv\"\n",
            s(&case("vaughn1968_epicyclic.toml"))
        ),
    )
    .unwrap();
    let e = format!("{:#}", Spec::load(&path).unwrap_err());
    assert!(e.contains("flight[0]") && e.contains("nowhere.csv"), "{e}");
}
