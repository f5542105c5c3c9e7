//! Case files: the bundled ones load and reproduce the report's inputs; bad
//! ones fail with one message naming the file, the field and the rule.

use case::{CaseError, Units, ValidCase};
use std::path::{Path, PathBuf};

fn cases_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases")
}

fn tricyclic_text() -> String {
    std::fs::read_to_string(cases_dir().join("vaughn1968_tricyclic.toml")).unwrap()
}

fn parse_err(text: &str) -> String {
    crate::common::case_error_without_line(text)
}

/// Replaces the whole line that starts with `key =` by `key = value`.
fn with(text: &str, key: &str, value: &str) -> String {
    let mut found = false;
    let out = text
        .lines()
        .map(|l| {
            if l.split('=').next().map(str::trim) == Some(key) && !found {
                found = true;
                format!("{key} = {value}")
            } else {
                l.to_owned()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert!(found, "no key {key}");
    out
}

#[test]
fn bundled_cases_hold_the_report_table1_inputs() {
    let tri = ValidCase::load(cases_dir().join("vaughn1968_tricyclic.toml")).unwrap();
    let epi = ValidCase::load(cases_dir().join("vaughn1968_epicyclic.toml")).unwrap();
    for c in [&tri, &epi] {
        assert_eq!(c.units, Units::FtSlugS);
        assert_eq!((c.vehicle.ix, c.vehicle.i), (3.37, 101.0));
        assert_eq!(
            (c.vehicle.reference_area, c.vehicle.reference_length),
            (0.442, 0.75)
        );
        assert_eq!(
            (c.aero.cm_alpha, c.aero.cm_q_plus_alphadot),
            (Some(-30.0), -1400.0)
        );
        assert_eq!((c.aero.cm_pbeta, c.aero.cm_delta), (0.0, 30.0));
        assert_eq!(
            (c.flight.dynamic_pressure, c.flight.speed),
            (Some(400.35), 5000.0)
        );
        assert_eq!(c.flight.spin_rad_s, 37.7);
        assert_eq!(c.flight.flight_path_deg, 1.0);
        assert!(c.flight.gravity);
        assert_eq!(c.initial.alpha_deg, 10.0);
        assert_eq!((c.run.t_end_s, c.run.dt_s), (1.1, 0.05));
    }
    assert_eq!(tri.aero.delta_deg, 2.0);
    assert_eq!(epi.aero.delta_deg, 0.0);
    assert_ne!(tri.name, epi.name);
    let grid = tri.grid_with(None, None).unwrap();
    assert_eq!(grid.len(), 23);
}

#[test]
fn optional_fields_take_documented_defaults() {
    let text = r#"
name = "minimal"
units = "m-kg-s"
[vehicle]
ix = 0.02
i = 0.2
reference_area = 0.01
reference_length = 0.1
[aero]
cm_alpha = 3.0
[flight]
dynamic_pressure = 5e5
speed = 800.0
[run]
t_end_s = 1.0
dt_s = 0.01
"#;
    let c = ValidCase::parse(text, Path::new("minimal.toml")).unwrap();
    assert_eq!(c.aero.cm_q_plus_alphadot, 0.0);
    assert_eq!(c.aero.delta_deg, 0.0);
    assert_eq!(c.flight.spin_rad_s, 0.0);
    assert!(c.flight.gravity);
    assert_eq!(c.initial.alpha_deg, 0.0);
    assert_eq!(c.description, "");
    assert!((c.units.gravity() - 9.80665).abs() < 1e-12);
    assert!((Units::FtSlugS.gravity() - 32.174).abs() < 1e-3);
}

#[test]
fn missing_file_names_the_file() {
    let e = ValidCase::load("cases/does_not_exist.toml").unwrap_err();
    assert!(matches!(e.error, CaseError::Read { .. }));
    assert_eq!(
        e.to_string(),
        "cases/does_not_exist.toml: cannot read the case file: No such file or directory (os error 2)"
    );
}

#[test]
fn unknown_key_names_the_key_and_its_table() {
    let text = tricyclic_text().replace("reference_area =", "reference_aera =");
    let e = parse_err(&text);
    assert!(e.starts_with("cases/x.toml: line "), "{e}");
    assert!(e.contains("in [vehicle]"), "{e}");
    assert!(e.contains("unknown field `reference_aera`"), "{e}");
    assert!(e.contains("`reference_area`"), "{e}");
    let text = tricyclic_text().replace("[run]", "[runn]");
    let e = parse_err(&text);
    assert!(e.contains("unknown field `runn`"), "{e}");
}

#[test]
fn malformed_toml_is_located() {
    let text = tricyclic_text().replace("ix = 3.37", "ix = 3.37.1");
    let e = parse_err(&text);
    assert!(e.starts_with("cases/x.toml: line 9, column"), "{e}");
}

#[test]
fn missing_required_key_is_named() {
    let text = tricyclic_text().replace("speed = 5000.0", "");
    let e = parse_err(&text);
    assert!(e.contains("missing field `speed`"), "{e}");
}

#[test]
fn wrong_type_and_unknown_units_are_named() {
    let e = parse_err(&with(&tricyclic_text(), "ix", "\"heavy\""));
    assert!(e.contains("invalid type"), "{e}");
    let e = parse_err(&with(
        &tricyclic_text(),
        "units",
        "\"furlong-stone-fortnight\"",
    ));
    assert!(
        e.contains("unknown variant `furlong-stone-fortnight`"),
        "{e}"
    );
    assert!(e.contains("`ft-slug-s`") && e.contains("`m-kg-s`"), "{e}");
}

#[test]
fn invalid_values_name_file_field_and_rule() {
    let cases = [
        (
            "ix",
            "-3.37",
            "cases/x.toml: vehicle.ix must be finite and > 0, got -3.37",
        ),
        (
            "i",
            "0.0",
            "cases/x.toml: vehicle.i must be finite and > 0, got 0",
        ),
        (
            "ix",
            "250.0",
            "cases/x.toml: vehicle.ix = 250 and vehicle.i = 101: each principal moment of inertia must be at most the sum of the other two (the triangle inequality of the inertia tensor), and vehicle.ix is more than 202",
        ),
        (
            "reference_area",
            "-0.442",
            "cases/x.toml: vehicle.reference_area must be finite and > 0, got -0.442",
        ),
        (
            "reference_length",
            "nan",
            "cases/x.toml: vehicle.reference_length must be finite and > 0, got not a number",
        ),
        (
            "cm_alpha",
            "inf",
            "cases/x.toml: aero.cm_alpha must be finite, got beyond the range of a double",
        ),
        (
            "cm_q_plus_alphadot",
            "nan",
            "cases/x.toml: aero.cm_q_plus_alphadot must be finite, got not a number",
        ),
        (
            "delta_deg",
            "95.0",
            "cases/x.toml: aero.delta_deg must be finite and within +-90 deg, got 95",
        ),
        (
            "dynamic_pressure",
            "0.0",
            "cases/x.toml: flight.dynamic_pressure must be finite and > 0, got 0",
        ),
        (
            "speed",
            "-5000.0",
            "cases/x.toml: flight.speed must be finite and > 0, got -5000",
        ),
        (
            "spin_rad_s",
            "nan",
            "cases/x.toml: flight.spin_rad_s must be finite, got not a number",
        ),
        (
            "flight_path_deg",
            "90.0",
            "cases/x.toml: flight.flight_path_deg must be finite and within +-90 deg, got 90",
        ),
        (
            "alpha_deg",
            "120.0",
            "cases/x.toml: initial.alpha_deg must be finite and within +-90 deg, got 120",
        ),
        (
            "beta_dot_deg_s",
            "nan",
            "cases/x.toml: initial.beta_dot_deg_s must be finite, got not a number",
        ),
        (
            "t_end_s",
            "0.0",
            "cases/x.toml: run.t_end_s must be > 0, got 0",
        ),
        (
            "dt_s",
            "-0.05",
            "cases/x.toml: run.dt_s must be > 0, got -0.05",
        ),
        (
            "dt_s",
            "2.0",
            "cases/x.toml: run.dt_s = 2 and run.t_end_s = 1.1: the spacing must be at most the window (run.dt_s <= run.t_end_s)",
        ),
        (
            "dt_s",
            "1e-9",
            "cases/x.toml: run.dt_s = 1e-9 makes 1100000001 grid points over run.t_end_s = 1.1; at most 1000000 are allowed",
        ),
        (
            "name",
            "\"../evil\"",
            "cases/x.toml: name must be 1 to 255 letters, digits, '.', '_' and '-', not starting with '.', got \"../evil\"",
        ),
    ];
    for (key, value, message) in cases {
        assert_eq!(
            parse_err(&with(&tricyclic_text(), key, value)),
            message,
            "{key} = {value}"
        );
    }
}

#[test]
fn grid_overrides_are_named_as_options() {
    let c = ValidCase::parse(&tricyclic_text(), Path::new("cases/x.toml")).unwrap();
    let e = c
        .grid_with(Some(-1.0), None)
        .unwrap_err()
        .in_file("cases/x.toml");
    assert_eq!(e.to_string(), "cases/x.toml: --t-end must be > 0, got -1");
    let e = c
        .grid_with(Some(3.0), Some(0.0))
        .unwrap_err()
        .in_file("cases/x.toml");
    assert_eq!(e.to_string(), "cases/x.toml: --dt must be > 0, got 0");
    let g = c.grid_with(Some(3.0), Some(0.01)).unwrap();
    assert_eq!(g.len(), 301);
}

#[test]
fn a_case_without_solution_names_the_reason() {
    // Statically unstable and too slowly spun for Vaughn's approximations.
    let text = with(&tricyclic_text(), "cm_alpha", "30.0");
    let c = ValidCase::parse(&text, Path::new("cases/x.toml")).unwrap();
    let reason = c.solve(tricyclic::Method::VaughnFull).unwrap_err();
    let e = CaseError::Theory { reason }.in_file("cases/x.toml");
    // The reason is in the message itself, stated once, with no separate
    // source to repeat it.
    assert!(std::error::Error::source(&e).is_none());
    let chain = e.to_string();
    assert!(
        chain.starts_with(
            "cases/x.toml: the tricyclic theory has no solution for this case: Vaughn's"
        ),
        "{chain}"
    );
    assert!(c.solve(tricyclic::Method::Exact).is_ok());
}

/// Appends a `[sixdof]` table (or other text) to the tricyclic case.
fn with_table(extra: &str) -> String {
    format!("{}\n{extra}\n", tricyclic_text())
}

#[test]
fn sixdof_table_defaults_reproduce_the_report_run() {
    let c = ValidCase::parse(&tricyclic_text(), Path::new("cases/x.toml")).unwrap();
    let sim = c.simulation();
    assert_eq!(sim.integrator.method, sixdof::IntegrationMethod::Dop853);
    assert_eq!(sim.aero.angle_law, sixdof::AngleLaw::LinearTotalAngle);
    assert!(matches!(
        sim.environment.dynamic_pressure,
        sixdof::DynamicPressure::Constant { dynamic_pressure, speed, .. } if dynamic_pressure == 400.35 && speed == 5000.0
    ));
    assert!(sim.environment.gravity);
    assert_eq!(sim.initial.flight_path_rad, 1f64.to_radians());
    assert_eq!(
        (
            sim.aero.tabled.scalars.cn_alpha,
            sim.aero.tabled.scalars.c_axial,
            sim.aero.cm_alpha3
        ),
        (0.0, 0.0, 0.0)
    );
    assert_eq!(
        sim.vehicle.inertia,
        sixdof::InertiaTensor::axisymmetric(3.37, 101.0)
    );
}

#[test]
fn sixdof_fields_are_read() {
    let text = with_table(
        "[sixdof]\nmethod = \"rk4\"\nrk4_steps_per_output = 32\nangle_law = \"sine\"\nrtol = 1e-9",
    );
    let c = ValidCase::parse(&text, Path::new("cases/x.toml")).unwrap();
    let sim = c.simulation();
    assert_eq!(sim.integrator.method, sixdof::IntegrationMethod::Rk4);
    assert_eq!(sim.integrator.rk4_steps_per_output, 32);
    assert_eq!(sim.integrator.rtol, 1e-9);
    assert_eq!(sim.aero.angle_law, sixdof::AngleLaw::Sine);
}

#[test]
fn sixdof_errors_name_file_field_and_rule() {
    let cases = [
        (
            "[sixdof]\nrtol = 0.0",
            "cases/x.toml: sixdof.rtol must be between 1e-14 and 0.1, got 0",
        ),
        (
            "[sixdof]\natol = -1.0",
            "cases/x.toml: sixdof.atol must be > 0 and <= 1, got -1",
        ),
        (
            "[sixdof]\nmax_steps = 0",
            "cases/x.toml: sixdof.max_steps must be between 1 and 10000000 (sixdof::MAX_STEPS), got 0",
        ),
    ];
    for (extra, message) in cases {
        assert_eq!(parse_err(&with_table(extra)), message, "{extra}");
    }
    let e = parse_err(&with_table("[sixdof]\nangle_law = \"cosine\""));
    assert!(
        e.contains("unknown variant `cosine`") && e.contains("`linear-total-angle`"),
        "{e}"
    );
    let e = parse_err(&with_table("[sixdof]\nrtoll = 1e-9"));
    assert!(
        e.contains("in [sixdof]") && e.contains("unknown field `rtoll`"),
        "{e}"
    );
    // Forces need a mass.
    let e = parse_err(&with(&tricyclic_text(), "cm_pbeta", "0.0\ncn_alpha = 10.0"));
    assert_eq!(
        e,
        "cases/x.toml: vehicle.mass must be given (> 0) when aero.cn_alpha or aero.c_axial is non-zero, got nothing"
    );
    // The atmosphere computes q' itself.
    let e = parse_err(&with_table("[sixdof]\ndynamic_pressure = \"atmosphere\""));
    assert!(
        e.starts_with(
            "cases/x.toml: flight.dynamic_pressure must be omitted when sixdof.dynamic_pressure"
        ),
        "{e}"
    );
    let text = with_table("[sixdof]\ndynamic_pressure = \"atmosphere\"")
        .replace("dynamic_pressure = 400.35", "altitude = 80000.0");
    assert_eq!(
        parse_err(&text),
        "cases/x.toml: flight.altitude must be within the ISA 1976 model's -3281 ft to 65617 ft, got 80000"
    );
    let text = tricyclic_text().replace("dynamic_pressure = 400.35", "");
    assert!(parse_err(&text).contains("flight.dynamic_pressure must be given (> 0)"));
}

#[test]
fn atmosphere_mode_gives_the_theory_the_launch_dynamic_pressure() {
    let text = with_table("[sixdof]\ndynamic_pressure = \"atmosphere\"")
        .replace("dynamic_pressure = 400.35", "altitude = 0.0");
    let c = ValidCase::parse(&text, Path::new("cases/x.toml")).unwrap();
    // Sea level, 0.0023769 slug/ft^3, at 5000 ft/s.
    assert!(
        (c.theory().flight().launch_dynamic_pressure() / (0.5 * 0.002_376_9 * 5000.0 * 5000.0)
            - 1.0)
            .abs()
            < 1e-4
    );
}

#[test]
fn unphysical_inertia_tensor_is_named() {
    let e = ValidCase::parse(
        &with(&tricyclic_text(), "i", "101.0\nixz = 60.0"),
        Path::new("cases/x.toml"),
    )
    .unwrap_err();
    // The reason is in the message itself, stated once, with no separate
    // source to repeat it.
    assert!(std::error::Error::source(&e).is_none());
    let chain = e.to_string();
    assert!(
        chain.starts_with("cases/x.toml: vehicle: the 6-DOF inertia tensor"),
        "{chain}"
    );
    assert!(chain.contains("must be positive definite"), "{chain}");
    assert_eq!(
        parse_err(&with(&tricyclic_text(), "i", "101.0\niyy = -5.0")),
        "cases/x.toml: vehicle.iyy must be finite and > 0, got -5"
    );
}

#[test]
fn missing_key_is_blamed_on_its_own_table() {
    // [run] follows [initial]: the parser reports the missing key at the
    // start of [run], which must not be read as the end of [initial].
    let text = tricyclic_text().replace("dt_s = 0.05", "");
    let e = parse_err(&text);
    assert!(e.contains("in [run]: missing field `dt_s`"), "{e}");
    assert!(!e.contains("[initial]"), "{e}");
}

#[test]
fn enum_of_wrong_type_names_the_field_and_the_allowed_values() {
    for (extra, field, allowed) in [
        (
            "[sixdof]\nmethod = 3",
            "sixdof.method",
            "`dop853`, `dopri5`, `rk4`",
        ),
        (
            "[sixdof]\nangle_law = true",
            "sixdof.angle_law",
            "`linear-total-angle`, `sine`",
        ),
        (
            "[sixdof]\ndynamic_pressure = [1]",
            "sixdof.dynamic_pressure",
            "`constant`, `atmosphere`",
        ),
    ] {
        let e = parse_err(&with_table(extra));
        assert!(e.contains(&format!("{field}: invalid type")), "{e}");
        assert!(e.contains(allowed), "{e}");
        assert!(!e.contains("wanted string or table"), "{e}");
    }
    let text = with(&tricyclic_text(), "units", "3");
    let e = parse_err(&text);
    assert!(
        e.contains("units: invalid type") && e.contains("`ft-slug-s`, `m-kg-s`"),
        "{e}"
    );
}

/// The tricyclic case with an `[aero.mach_table]` of Mach numbers 3, 4.5, 6
/// (the launch Mach number is 5000 / 1116.45 = 4.48) and the given columns,
/// `cm_alpha` removed from `[aero]` when the table has that column.
fn with_mach_table(columns: &str) -> String {
    let mut text = tricyclic_text();
    if columns.contains("cm_alpha =") {
        text = text.replace("cm_alpha = -30.0              # per rad\n", "");
    }
    format!("{text}\n[aero.mach_table]\nmach = [3.0, 4.5, 6.0]\n{columns}\n")
}

#[test]
fn a_good_mach_table_loads_and_both_models_start_from_its_launch_values() {
    let text = with_mach_table("cm_alpha = [-26.0, -30.0, -34.0]\ncl_p = [-0.1, -0.2, -0.3]");
    let c = ValidCase::parse(&text, Path::new("cases/x.toml")).unwrap();
    assert_eq!(c.aero.cm_alpha, None);
    let m = c.theory().flight().launch_mach();
    let a = sixdof::atmosphere::speed_of_sound(Units::FtSlugS, 0.0).unwrap();
    assert!(
        (m - 5000.0 / a).abs() < 1e-12 && (m - 4.478).abs() < 1e-3,
        "{m}"
    );
    // Linear between 3 and 4.5: -26 + (-4)(m - 3)/1.5.
    let want = -26.0 - 4.0 * (m - 3.0) / 1.5;
    let got = c.theory().coefficient(flight::Coefficient::CmAlpha);
    assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    let sim = c.simulation();
    let table = sim.aero.tabled.mach_table.as_ref().unwrap();
    assert_eq!(table.mach(), &[3.0, 4.5, 6.0]);
    assert_eq!(sim.aero.tabled.scalars.cm_alpha, 0.0);
    // The theory sees the table's launch value, as a scalar case would.
    let scalar_text = with(&tricyclic_text(), "cm_alpha", &format!("{want:?}"));
    let scalar = ValidCase::parse(&scalar_text, Path::new("cases/y.toml")).unwrap();
    let (t, s) = (c.theory().coefficients(), scalar.theory().coefficients());
    assert!(
        (t.n2() - s.n2()).norm() <= 1e-12 * s.n2().norm(),
        "{t:?} vs {s:?}"
    );
    // In constant q' the 6-DOF reads the table at the launch Mach number
    // throughout: the same run as the scalar case with cl_p at its value.
    let grid = c.grid_with(Some(0.3), None).unwrap();
    let mut scalar_sim = scalar.simulation().clone();
    scalar_sim.aero.tabled.scalars.cl_p = c.theory().coefficient(flight::Coefficient::ClP);
    let (a, b) = (sim.run(&grid).unwrap(), scalar_sim.run(&grid).unwrap());
    for (x, y) in a.samples.iter().zip(&b.samples) {
        assert!((x.xi - y.xi).norm() <= 1e-12, "t = {}", x.t_s);
        assert!((x.rates_rad_s[0] - y.rates_rad_s[0]).abs() <= 1e-9);
    }
}

#[test]
fn bad_mach_tables_give_one_error_naming_file_field_and_rule() {
    let cases: [(String, &str); 9] = [
        (
            with_mach_table("cm_alpha = [-26.0, -30.0, -34.0]")
                .replace("[3.0, 4.5, 6.0]", "[3.0, 4.5, 4.5]"),
            "cases/x.toml: aero.mach_table.mach[2] must be greater than the Mach number before it \
             (strictly increasing), got 4.5",
        ),
        (
            with_mach_table("cm_alpha = [-26.0, -30.0, -34.0]")
                .replace("[3.0, 4.5, 6.0]", "[-1.0, 4.5, 6.0]"),
            "cases/x.toml: aero.mach_table.mach[0] must be finite and >= 0, got -1",
        ),
        (
            with_mach_table("cl_p = [-0.1, -0.2]"),
            "cases/x.toml: aero.mach_table.cl_p must be as long as aero.mach_table.mach \
             (3 values), got 2 values",
        ),
        (
            with_mach_table("cl_p = [-0.1, nan, -0.2]"),
            "cases/x.toml: aero.mach_table.cl_p[1] must be finite, got not a number",
        ),
        (
            with_mach_table("cl_p = [-0.1]").replace("[3.0, 4.5, 6.0]", "[3.0]"),
            "cases/x.toml: aero.mach_table.mach must be at least 2 Mach numbers long, got 1 value",
        ),
        (
            format!(
                "{}\n[aero.mach_table]\nmach = [3.0, 4.5, 6.0]\ncm_alpha = [-26.0, -30.0, -34.0]\n",
                tricyclic_text()
            ),
            "cases/x.toml: aero.cm_alpha and aero.mach_table.cm_alpha: give one, got \
             aero.cm_alpha = -30 and a column",
        ),
        (
            with_mach_table("cm_delta = [30.0, 30.0, 30.0]"),
            "cases/x.toml: aero.cm_delta and aero.mach_table.cm_delta: give one, got \
             aero.cm_delta = 30 and a column",
        ),
        (
            with_mach_table("c_axial = [0.3, 0.3, 0.3]"),
            "cases/x.toml: vehicle.mass must be given (> 0) when aero.mach_table.c_axial is \
             given, got nothing",
        ),
        (
            tricyclic_text().replace("cm_alpha = -30.0              # per rad\n", ""),
            "cases/x.toml: aero.cm_alpha must be given (per rad), unless aero.mach_table has \
             a cm_alpha column, aero.alpha_table gives Cm or aero.deck has a cm column, got \
             nothing",
        ),
    ];
    for (text, want) in cases {
        assert_eq!(parse_err(&text), want);
    }
    // A scalar at its default alongside a column is no conflict.
    let text = with_mach_table("cm_pbeta = [0.1, 0.2, 0.3]");
    assert!(text.contains("cm_pbeta = 0.0"));
    ValidCase::parse(&text, Path::new("cases/x.toml")).unwrap();
}

#[test]
fn a_mach_table_refuses_unknown_columns_and_needs_a_launch_altitude_in_the_atmosphere() {
    let e = parse_err(&with_mach_table("cm_alfa = [-26.0, -30.0, -34.0]"));
    assert!(e.contains("unknown field `cm_alfa`"), "{e}");
    assert!(e.contains("`cl_delta`"), "{e}");
    // Constant q': the table's Mach number is V / a(flight.altitude).
    let text = with_mach_table("cl_p = [-0.1, -0.2, -0.3]")
        .replace("gravity = true", "gravity = true\naltitude = 1e6");
    assert_eq!(
        parse_err(&text),
        "cases/x.toml: flight.altitude must be within the ISA 1976 model's -3281 ft to 65617 ft, \
         got 1000000"
    );
    // Without a table the altitude is not used in constant q', as before.
    let text = tricyclic_text().replace("gravity = true", "gravity = true\naltitude = 1e6");
    ValidCase::parse(&text, Path::new("cases/x.toml")).unwrap();
}

#[test]
fn an_extreme_mach_table_is_refused_by_the_size_of_its_moment() {
    let text =
        with_mach_table("cm_alpha = [-1.7976931348623157e308, 1.7976931348623157e308, -1.0]");
    assert_eq!(
        parse_err(&text),
        "cases/x.toml: Cm_alpha q'S d |J^-1| (the static moment over the inertia) (from \
         aero.mach_table.cm_alpha, flight.dynamic_pressure, vehicle.reference_area, \
         vehicle.reference_length, vehicle.ix, vehicle.i) must be at most 1e150 in size \
         (flight::check::DERIVED_MAX), got beyond the range of a double"
    );
    let text = with_mach_table("cm_alpha = [-30.0, -30.0, -30.0]")
        .replace("[3.0, 4.5, 6.0]", "[0.0, 1e-300, 1.7976931348623157e308]");
    ValidCase::parse(&text, Path::new("cases/x.toml")).unwrap();
}

/// Every element of a Mach table set in turn to an extreme value, in both
/// dynamic-pressure modes: the case loads or gives one error naming a
/// field of `[aero]`, `[aero.mach_table]` or the vehicle, never a panic;
/// a case that loads runs both models (to an error or a result).
#[test]
fn extreme_mach_table_elements_give_an_error_or_a_run_never_a_panic() {
    const EXTREMES: [&str; 12] = [
        "0.0",
        "-0.0",
        "5e-324",
        "1e-300",
        "-1e300",
        "1e300",
        "1.7976931348623157e308",
        "nan",
        "inf",
        "-inf",
        "-1.0",
        "4.4781",
    ];
    let mach = ["3.0", "4.5", "6.0"];
    let column = ["-26.0", "-30.0", "-34.0"];
    let atmosphere = |t: String| {
        t.replace("dynamic_pressure = 400.35     # psf\n", "")
            .replace(
                "[check]",
                "[sixdof]\ndynamic_pressure = \"atmosphere\"\n\n[check]",
            )
            .replace("gravity = true", "gravity = true\naltitude = 30000.0")
    };
    let grid = tricyclic::TimeGrid::new(0.0, 0.02, 0.01).unwrap();
    let mut loaded = 0;
    for which in 0..2 {
        for k in 0..3 {
            for x in EXTREMES {
                let (mut m, mut c) = (mach, column);
                if which == 0 {
                    m[k] = x;
                } else {
                    c[k] = x;
                }
                let base =
                    tricyclic_text().replace("cm_alpha = -30.0              # per rad\n", "");
                let table = format!(
                    "\n[aero.mach_table]\nmach = [{}]\ncm_alpha = [{}]\ncn_alpha = [{}]\n",
                    m.join(", "),
                    c.join(", "),
                    c.join(", ")
                );
                let text = format!("{base}{table}").replace(
                    "reference_length = 0.75       # ft",
                    "reference_length = 0.75\nmass = 2.0",
                );
                for text in [text.clone(), atmosphere(text)] {
                    match ValidCase::parse(&text, Path::new("cases/x.toml")) {
                        Ok(case) => {
                            loaded += 1;
                            let _ = case.simulator().run(&grid);
                            let _ = case.solve(tricyclic::Method::Exact);
                        }
                        Err(e) => {
                            let e = e.to_string();
                            assert!(e.starts_with("cases/x.toml: "), "{e}");
                            assert!(
                                e.contains("aero.")
                                    || e.contains("vehicle")
                                    || e.contains("theory"),
                                "{e}"
                            );
                        }
                    }
                }
            }
        }
    }
    assert!(loaded > 10, "{loaded}");
}

#[test]
fn agreement_percent_is_the_reports_unless_the_check_sets_it() {
    let c = ValidCase::parse(&tricyclic_text(), Path::new("cases/x.toml")).unwrap();
    assert_eq!(c.case().agreement_percent(), case::REPORT_AGREEMENT_PERCENT);
    assert_eq!(case::REPORT_AGREEMENT_PERCENT, 1.5);
    let text = tricyclic_text().replace("[check]\n", "[check]\nagreement_percent = 0.5\n");
    let c = ValidCase::parse(&text, Path::new("cases/x.toml")).unwrap();
    assert_eq!(c.case().agreement_percent(), 0.5);
    let text = tricyclic_text().replace("[check]\n", "[check]\nagreement_percent = -2.0\n");
    let e = parse_err(&text);
    assert!(
        e.contains("cases/x.toml: check.agreement_percent must be > 0, got -2"),
        "{e}"
    );
}
