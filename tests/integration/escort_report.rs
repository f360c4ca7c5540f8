//! `tugsim escort report`: the numbers agree with `escort polar` (same solver, same sweep), the
//! usable maxima respect the heel limit, the SWL and dynamic stability, the envelope grows with
//! speed, and the page renders in headless Chromium with nothing loaded.

use super::report::{ink_fraction, render};
use super::support::{asset, json, run, scratch, text};

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn escort_report_matches_the_polar_and_respects_the_limits() {
    let dir = scratch("escort-report");
    let tug = asset("vessels/tugs/rastar_3200w.toml");
    let out = dir.join("report");
    let o = run(&["escort", "report", "--tug", tug.to_str().unwrap(), "--speeds", "8,10", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let r = json(&out.join("report.json"));
    assert_eq!(r["format"], "tugsim-escort-report-1");
    let speeds = r["speeds"].as_array().expect("speeds");
    assert_eq!(speeds.iter().map(|s| f(&s["speed_kn"])).collect::<Vec<_>>(), vec![8.0, 10.0]);
    let (heel_limit, swl, mbl) = (f(&r["limits"]["heel_deg"]), f(&r["limits"]["swl_t"]), f(&r["limits"]["mbl_t"]));
    assert!((heel_limit - 15.0).abs() < 1e-9 && swl > 0.0 && mbl > swl, "limits {}", r["limits"]);

    for s in speeds {
        let v = f(&s["speed_kn"]);
        // The capability maxima are the polar's at the same speed, to the last digit.
        let p_out = dir.join(format!("polar{v}"));
        let o = run(&[
            "escort",
            "polar",
            "--tug",
            tug.to_str().unwrap(),
            "--speed-kn",
            &v.to_string(),
            "--out",
            p_out.to_str().unwrap(),
            "--quiet",
        ]);
        assert!(o.status.success(), "{}", text(&o));
        let polar = json(&p_out.join("summary.json"));
        assert_eq!(f(&s["max_steering"]["force_t"]), f(&polar["max_steering_force_t"]), "{v} kn steering");
        assert_eq!(f(&s["max_braking"]["force_t"]), f(&polar["max_braking_force_t"]), "{v} kn braking");
        assert_eq!(s["capability_points"], polar["capability_points"]);
        assert_eq!(f(&s["max_steering"]["azimuth_deg"]), f(&polar["azimuth_at_max_steering_deg"]));

        // The usable maxima: inside the limits, stable, and no more than the capability's.
        for (usable, cap) in [("max_steering_usable", "max_steering"), ("max_braking_usable", "max_braking")] {
            let u = &s[usable];
            assert!(f(&u["heel_deg"]).abs() <= heel_limit, "{v} kn {usable}: heel {}", u["heel_deg"]);
            assert!(f(&u["tension_t"]) <= swl, "{v} kn {usable}: tension {}", u["tension_t"]);
            assert_eq!(u["dynamically_stable"], true, "{v} kn {usable}");
            assert!(u["exceeds"].as_array().is_some_and(Vec::is_empty));
            assert!(f(&u["force_t"]) <= f(&s[cap]["force_t"]) + 1e-12);
            assert!((f(&u["tension_over_swl"]) - f(&u["tension_t"]) / swl).abs() < 1e-12);
            assert!((f(&u["tension_over_mbl"]) - f(&u["tension_t"]) / mbl).abs() < 1e-12);
            // Steering is across the ship, braking along it: the reported force is that component.
            let component = if usable.contains("steering") { f(&u["steering_t"]).abs() } else { f(&u["braking_t"]) };
            assert_eq!(component, f(&u["force_t"]));
        }
        let usable_points = s["usable_points"].as_u64().expect("usable_points");
        assert!(usable_points > 0 && usable_points <= s["capability_points"].as_u64().unwrap());
        let unstable = s["unstable_points"].as_array().expect("unstable_points");
        assert_eq!(unstable.len() as u64, s["unstable_equilibria"].as_u64().unwrap());
        assert!(unstable.iter().all(|u| f(&u["max_growth_rate_1_s"]) > 0.0), "an unstable point has a growing mode");
    }
    // The hull's lift and drag grow with the square of the speed: so does the envelope.
    for k in ["max_steering", "max_braking"] {
        assert!(f(&speeds[1][k]["force_t"]) > f(&speeds[0][k]["force_t"]), "{k} at 10 kn above 8 kn");
    }
    // The tug's GZ-based angles are ordered as a righting-arm curve is.
    let t = &r["tug"];
    assert!(f(&t["angle_of_max_gz_deg"]) < f(&t["vanishing_stability_deg"]));
    assert_eq!(f(&t["gz_heel_limit_deg"]), f(&t["angle_of_max_gz_deg"]).min(f(&t["downflooding_deg"])));
    assert!(t["sources"].as_str().is_some_and(|s| s.contains("[S]")), "the tug file's sources are carried");

    let html = std::fs::read_to_string(out.join("report.html")).expect("report.html");
    for needle in
        [r#"id="speed-8""#, r#"id="speed-10""#, "Escort force diagram at 8 kn", "Escort force diagram at 10 kn", "Dynamically unstable"]
    {
        assert!(html.contains(needle), "the page lacks {needle}");
    }
    assert!(!html.contains("<script") && !html.contains("src="), "self-contained: no script, nothing loaded");
    let shot = render(&out.join("report.html"), &dir, (1100, 2400));
    let ink = ink_fraction(&shot.png);
    assert!(ink > 0.02, "screenshot nearly blank ({:.2} % drawn)", 100.0 * ink);
    assert!(shot.console.is_empty(), "console messages: {:?}", shot.console);
    assert!(shot.requests.is_empty(), "network requests: {:?}", shot.requests);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn escort_report_refuses_bad_speeds_and_names_a_missing_file() {
    let dir = scratch("escort-report-bad");
    let tug = asset("vessels/tugs/rastar_3200w.toml");
    let out = dir.join("r");
    let o = run(&["escort", "report", "--tug", tug.to_str().unwrap(), "--speeds", "-5", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("(0, 30] kn"), "{}", text(&o));
    let o = run(&["escort", "report", "--tug", "no/such/tug.toml", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("no/such/tug.toml"), "{}", text(&o));
    assert!(!out.join("report.json").exists(), "nothing written on an error");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_speed_without_equilibria_is_said_not_printed_as_nan() {
    // At 3 kn the RAstar has no escort equilibrium abaft the ship (its thrust outweighs the
    // hull's lift): the report says so and its maxima are null, beside a speed that has them.
    let dir = scratch("escort-report-none");
    let tug = asset("vessels/tugs/rastar_3200w.toml");
    let out = dir.join("r");
    let o = run(&["escort", "report", "--tug", tug.to_str().unwrap(), "--speeds", "3,10", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let said = text(&o);
    assert!(!said.contains("NaN") && !said.contains("inf"), "{said}");
    assert!(said.contains("3 kn: no equilibrium"), "{said}");
    let r = json(&out.join("report.json"));
    assert_eq!(r["speeds"][0]["capability_points"], 0);
    assert!(r["speeds"][0]["max_steering"].is_null() && r["speeds"][0]["max_braking_usable"].is_null());
    assert!(r["speeds"][1]["max_steering"]["force_t"].as_f64().is_some_and(|x| x > 0.0));
    let html = std::fs::read_to_string(out.join("report.html")).expect("report.html");
    assert!(!html.contains("NaN"), "no NaN on the page");
    // Only speeds without any equilibrium: an error, the files still written.
    let o = run(&["escort", "report", "--tug", tug.to_str().unwrap(), "--speeds", "3", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("no equilibrium found"), "{}", text(&o));
    let _ = std::fs::remove_dir_all(&dir);
}
