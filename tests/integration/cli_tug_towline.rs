//! `tugsim trial ...` and `tugsim towline solve` contracts and bad input.

use crate::support::*;

#[test]
fn bollard_and_speed_trials_print_json() {
    let tug = asset("vessels/tugs/rastar_3200w.toml");
    let o = run(&["trial", "bollard", "--tug", tug.to_str().expect("path"), "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object");
    for k in ["bollard_pull_t", "engine_rpm", "propeller_rpm", "shaft_power_kw"] {
        assert!(v[k].as_f64().is_some_and(f64::is_finite), "{k} in {v}");
    }
    let bp = v["bollard_pull_t"].as_f64().expect("number");
    assert!(bp > 80.0 && bp < 130.0, "bollard pull {bp} t");
    let o = run(&["trial", "speed", "--tug", tug.to_str().expect("path"), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object");
    assert!(v["speed_kn"].as_f64().is_some_and(|s| s > 8.0 && s < 18.0), "{v}");
}

#[test]
fn drift_trial_writes_csv_and_png() {
    let dir = scratch("drift");
    let tug = asset("vessels/tugs/rastar_3200w.toml");
    let o =
        run(&["trial", "drift", "--tug", tug.to_str().expect("path"), "--speed-kn", "10", "--out", dir.to_str().expect("path"), "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let csv = std::fs::read_to_string(dir.join("drift.csv")).expect("csv");
    assert_eq!(csv.lines().count(), 182, "header + 181 drift angles");
    let png = std::fs::read(dir.join("drift.png")).expect("png");
    assert_eq!(&png[1..4], b"PNG");
}

#[test]
fn crash_stop_reports_a_stop() {
    let tug = asset("vessels/tugs/damen_asd_3212.toml");
    let o = run(&["trial", "crash-stop", "--tug", tug.to_str().expect("path"), "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let t = v["time_to_stop_s"].as_f64().expect("time");
    assert!(t > 5.0 && t < 120.0, "{v}");
}

#[test]
fn a_tanker_is_not_a_tug() {
    let o = run(&["trial", "bollard", "--tug", asset("vessels/kvlcc2.toml").to_str().expect("path")]);
    assert!(!o.status.success());
    assert!(text(&o).contains("not a tug"));
}

#[test]
fn towline_solve_single_case() {
    let o = run(&["towline", "solve", "--span", "90", "--height", "2", "--length", "100", "--weight", "30", "--ea", "2e8", "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let (th, tv, va) = (v["TH_N"].as_f64().expect("TH"), v["TV_B_N"].as_f64().expect("TV"), v["V_A_N"].as_f64().expect("VA"));
    assert!(th > 0.0 && (tv - va - 30.0 * 100.0).abs() < 1e-6 * 3000.0, "V_A = TV_B − W L: {v}");
    // Negative height and weight (buoyant) are accepted as numbers on the command line.
    let o = run(&["towline", "solve", "--span", "90", "--height", "-3", "--length", "100", "--weight", "-1.6", "--ea", "2e8"]);
    assert!(o.status.success(), "{}", text(&o));
}

#[test]
fn towline_cases_file_solves_good_rows_and_reports_bad_ones() {
    let dir = scratch("cases");
    let input = dir.join("in.csv");
    std::fs::write(&input, "id,EA_N,W_N_per_m,L_m,h_m,l_m,note\n1,2e8,30,100,2,90,first\n2,2e8,30,0,2,90,zero length\n3,-1e8,30,100,2,90,negative EA\n4,2e8,nan,100,2,90,nan weight\n5,2e8,-1.6,100,-3,99,buoyant\n").expect("write");
    let out = dir.join("out.csv");
    let o = run(&["towline", "solve", "--cases", input.to_str().expect("path"), "--out", out.to_str().expect("path")]);
    let t = text(&o);
    assert!(!o.status.success(), "bad rows should give a non-zero exit");
    assert!(t.contains("in.csv:3:") && t.contains("in.csv:4:") && t.contains("in.csv:5:"), "{t}");
    let mut r = csv::Reader::from_path(&out).expect("out");
    let h = r.headers().expect("header").clone();
    for c in ["id", "note", "TH_N", "TV_B_N", "V_A_N", "iterations", "converged"] {
        assert!(h.iter().any(|x| x == c), "missing {c}");
    }
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.expect("row")).collect();
    assert_eq!(rows.len(), 5);
    let col = |name: &str| h.iter().position(|x| x == name).expect("column");
    assert_eq!(&rows[0][col("converged")], "true");
    assert_eq!(&rows[4][col("converged")], "true");
    for bad in &rows[1..4] {
        assert_eq!(&bad[col("converged")], "false");
        assert!(!bad[col("error")].is_empty());
    }
    assert_eq!(&rows[0][col("note")], "first", "other columns pass through");
}
