//! Identification from the angles a range measures: the same synthetic
//! flights written as the non-rolling aerodynamic angles, the total-angle
//! form and the body axis's pitch and yaw (with the same noise) must give
//! the same coefficients within their standard errors, each within 3 of
//! them of the truth; positions must make the drag, the lift and the
//! launch velocity identifiable.

use crate::common::{case, scratch};
use case::ValidCase;
use case::history::AngleForm;
use compare::identify::synthetic::{Sampling, history};
use compare::identify::{IdentifyReport, Options, Spec, identify};
use std::path::Path;

/// The cubic case's truth.
const TRUTH: [(&str, f64); 3] = [
    ("aero.cm_alpha", -30.0),
    ("aero.cm_alpha3", -100.0),
    ("aero.cm_q_plus_alphadot", -1400.0),
];

/// The cubic case's flights at 5, 10 and 20 deg in `form`, identified from
/// a case without the cubic term.
fn cubic_in(dir: &Path, form: AngleForm) -> IdentifyReport {
    let text = std::fs::read_to_string(case("cubic_static_moment.toml")).unwrap();
    std::fs::write(
        dir.join("case.toml"),
        text.replacen("cm_alpha3 = -100.0", "cm_alpha3 = 0.0", 1),
    )
    .unwrap();
    let free: Vec<String> = TRUTH.iter().map(|(p, _)| format!("{p:?}")).collect();
    let mut fit = format!("name = \"forms\"\nfree = [{}]\n", free.join(", "));
    for (k, a) in [5.0, 10.0, 20.0].into_iter().enumerate() {
        let mut truth = ValidCase::load(case("cubic_static_moment.toml"))
            .unwrap()
            .into_case();
        truth.initial.alpha_deg = a;
        let truth = ValidCase::new(truth).unwrap();
        let s = Sampling {
            form,
            ..Sampling::angles(1.5, 0.01, 0.5, 0.02, 0.05, 70 + k as u64)
        };
        let h = format!("flight{k}.csv");
        std::fs::write(dir.join(&h), history(&truth, &s).unwrap()).unwrap();
        fit += &format!(
            "\n[[flight]]\ncase = \"case.toml\"\nhistory = \"{h}\"\nset = {{ \"initial.alpha_deg\" = {:?} }}\n",
            a + 1.0
        );
    }
    std::fs::write(dir.join("fit.toml"), fit).unwrap();
    identify(
        &Spec::load(&dir.join("fit.toml")).unwrap(),
        Options::default(),
    )
    .unwrap()
}

#[test]
fn the_same_flights_in_each_angle_form_give_the_same_coefficients_within_one_se() {
    let dir = scratch("identify_forms");
    let reports: Vec<(AngleForm, IdentifyReport)> = AngleForm::ALL
        .into_iter()
        .map(|f| (f, cubic_in(&dir, f)))
        .collect();
    for (form, r) in &reports {
        eprintln!("{form}:\n{}", r.table());
        assert!(r.converged, "{form}: {}", r.stop_reason);
        assert!(r.flights.iter().all(|f| f.form_name() == form.name()));
        for (path, want) in TRUTH {
            let c = r.coefficients.iter().find(|c| c.path == path).unwrap();
            let se = c.se.unwrap();
            assert!(
                (c.value - want).abs() <= 3.0 * se,
                "{form}: {path} = {} +- {se}, truth {want}",
                c.value
            );
        }
    }
    let (_, aero) = &reports[0];
    for (form, r) in &reports[1..] {
        for (a, b) in aero.coefficients.iter().zip(&r.coefficients) {
            let se = a.se.unwrap();
            assert!(
                (a.value - b.value).abs() <= se,
                "{}: aerodynamic {} +- {se}, {form} {}",
                a.path,
                a.value,
                b.value
            );
        }
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// The bundled range example's flights (cases/range): launch alpha (deg)
/// and seed of each.
const RANGE_FLIGHTS: [(f64, u64); 3] = [(2.0, 2001), (4.0, 2002), (6.0, 2003)];

/// How the example's flights are sampled (cases/range/README.md).
fn range_sampling(seed: u64) -> Sampling {
    Sampling {
        form: AngleForm::Body,
        position_noise: Some(0.01),
        ..Sampling::angles(1.5, 0.005, 0.5, 0.02, 0.02, seed)
    }
}

/// The example's histories are its truth case's 6-DOF sampled as its README
/// says, byte for byte (`REGENERATE_RANGE=1` writes them).
#[test]
fn the_bundled_range_example_is_its_truth_case_sampled() {
    let dir = case("range");
    for (k, (alpha, seed)) in RANGE_FLIGHTS.into_iter().enumerate() {
        let mut truth = ValidCase::load(dir.join("shell_truth.toml"))
            .unwrap()
            .into_case();
        truth.initial.alpha_deg = alpha;
        let truth = ValidCase::new(truth).unwrap();
        let header = format!(
            "# SYNTHETIC (cases/range/README.md): cases/range/shell_truth.toml at alpha0 = {alpha} deg, \
             its 6-DOF's body-axis pitch and yaw (noise 0.02 deg) and position (noise 0.01 m) \
             at stations every 5 ms jittered by half of it, 2 % of them missing an angle, seed {seed}\n"
        );
        let csv = header + &history(&truth, &range_sampling(seed)).unwrap();
        let path = dir.join(format!("flight{k}.csv"));
        if std::env::var_os("REGENERATE_RANGE").is_some() {
            std::fs::write(&path, &csv).unwrap();
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == csv,
            "{} is not its truth case sampled: REGENERATE_RANGE=1 rewrites it",
            path.display()
        );
    }
}

/// The bundled range example identifies its truth: every coefficient
/// within 3 standard errors of shell_truth.toml's, the launch speeds and
/// flight paths too, from body-axis angles and positions weighted by their
/// given noise.
#[test]
fn the_bundled_range_example_identifies_its_truth_within_three_standard_errors() {
    let spec = Spec::load(&case("range/shell_fit.toml")).unwrap();
    let r = identify(&spec, Options::default()).unwrap();
    eprintln!("{}", r.table());
    assert!(r.converged, "{}", r.stop_reason);
    assert!(r.observed_positions > 0 && r.flights.iter().all(|f| f.form_name() == "body"));
    let truth = [
        ("aero.c_axial", 0.30),
        ("aero.cn_alpha", 2.5),
        ("aero.cm_alpha", 3.0),
        ("aero.cm_q_plus_alphadot", -16.0),
        ("aero.deck.add.cm_magnus[1]", 40.0),
    ];
    for (path, want) in truth {
        let c = r.coefficients.iter().find(|c| c.path == path).unwrap();
        let se =
            c.se.unwrap_or_else(|| panic!("{path} has no standard error"));
        assert!(c.determined, "{path}: {c:?}");
        assert!(
            (c.value - want).abs() <= 3.0 * se,
            "{path} = {} +- {se}, truth {want}",
            c.value
        );
    }
    let json = serde_json::to_value(&r).unwrap();
    for f in json["flights"].as_array().unwrap() {
        for i in f["initial"].as_array().unwrap() {
            let want = match i["name"].as_str().unwrap() {
                "speed" => 600.0,
                "flight_path_deg" => 5.0,
                _ => continue,
            };
            let (v, se) = (i["value"].as_f64().unwrap(), i["se"].as_f64().unwrap());
            assert!((v - want).abs() <= 3.0 * se, "{i}");
        }
    }
}
