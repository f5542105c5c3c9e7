//! `tricyclic-compare sixdof` end to end: JSON keys and step statistics, the
//! CSV history on the run grid, and a failing run's message.

use crate::common::{case, history, run, scratch};

#[test]
fn sixdof_json_has_the_final_state_and_step_statistics() {
    let out = run(&[
        "sixdof",
        case("vaughn1968_tricyclic.toml").to_str().unwrap(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["rhs_evals", "accepted_steps", "rejected_steps"] {
        assert!(
            v[key].as_u64().unwrap() > 0 || key == "rejected_steps",
            "{key}"
        );
    }
    let f = &v["final"];
    assert_eq!(f["t_s"].as_f64(), Some(22.0 * 0.05));
    // Constant q' and no forces: the speed changes only by gravity.
    assert!((f["speed"].as_f64().unwrap() - 5000.0).abs() < 1.0);
    assert_eq!(f["dynamic_pressure"].as_f64(), Some(400.35));
    assert_eq!(f["p_rad_s"].as_f64(), Some(37.7));
    assert!((f["x"].as_f64().unwrap() - 5000.0 * 1.1 * 1f64.to_radians().cos()).abs() < 1.0);
    assert_eq!(
        v["max_total_angle_deg"]
            .as_f64()
            .map(|a| (a - 10.0).abs() < 1e-9),
        Some(true)
    );
}

#[test]
fn sixdof_csv_columns_and_grid() {
    let (header, rows) = history("sixdof", "vaughn1968_epicyclic.toml", "0.5", "0.01");
    assert!(header.starts_with(
        "t_s,alpha_deg,beta_deg,total_angle_deg,p_rad_s,q_rad_s,r_rad_s,speed_fps,dynamic_pressure_psf,x_ft,y_ft,z_ft"
    ));
    assert_eq!(rows.len(), 51);
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0], k as f64 * 0.01);
    }
    assert!((rows[0][1] - 10.0).abs() < 1e-12 && rows[0][2].abs() < 1e-12);
    // docs/model.md §2: from alpha = 10 deg, beta = 0, beta first grows positive.
    assert!(rows[1][2] > 0.0, "beta(0.01) = {}", rows[1][2]);
}

#[test]
fn tumbling_run_fails_with_time_and_reason() {
    let dir = scratch("sixdof-tumble");
    let bad = dir.join("unstable.toml");
    let text = std::fs::read_to_string(case("vaughn1968_epicyclic.toml")).unwrap();
    let text = text
        .replace("cm_alpha = -30.0", "cm_alpha = 30.0")
        .replace("spin_rad_s = 37.7", "spin_rad_s = 0.0")
        .replace("t_end_s = 1.1", "t_end_s = 5.0");
    std::fs::write(&bad, text).unwrap();
    let out = run(&["sixdof", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("unstable.toml: the 6-DOF run"), "{err}");
    assert!(err.contains("the body tumbled"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}
