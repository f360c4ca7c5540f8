//! `tugsim trial gz` contract and bad input; capsize recorded in a run's summary and event log.

use crate::support::*;

fn gz_json(tug: &std::path::Path) -> serde_json::Value {
    let o = run(&["trial", "gz", "--tug", tug.to_str().expect("path"), "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    serde_json::from_slice(&o.stdout).expect("one JSON object")
}

fn num(v: &serde_json::Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} missing or not a number in {v}"))
}

/// The JSON keys are a contract; their values agree with each other and with the curve.
#[test]
fn trial_gz_prints_the_curve_and_consistent_angles() {
    let v = gz_json(&asset("vessels/tugs/rastar_3200w.toml"));
    let heel: Vec<f64> = v["heel_deg"].as_array().expect("heel_deg").iter().map(|x| x.as_f64().expect("n")).collect();
    let gz: Vec<f64> = v["gz_m"].as_array().expect("gz_m").iter().map(|x| x.as_f64().expect("n")).collect();
    assert_eq!(heel.len(), gz.len());
    assert_eq!((heel[0], heel[1]), (0.0, 1.0));
    let (gm, de, df, van, max, at) = (
        num(&v, "gm_m"),
        num(&v, "deck_edge_deg"),
        num(&v, "downflooding_deg"),
        num(&v, "vanishing_deg"),
        num(&v, "max_gz_m"),
        num(&v, "angle_of_max_gz_deg"),
    );
    // Slope at upright: GM.
    assert!((gz[1] / 1f64.to_radians().sin() / gm - 1.0).abs() < 0.01, "GZ(1°) {} vs GM {gm}", gz[1]);
    assert!(gm > 1.0 && gm < 4.0, "GM {gm}");
    assert!(0.0 < de && de < df && at < van && van <= 180.0, "{v}");
    // The largest GZ and its angle.
    assert!(gz.iter().all(|&g| g <= max + 1e-3), "max_gz_m {max} below a tabulated value");
    assert!((gz[at.round() as usize] - max).abs() < 0.01, "GZ at {at}° is {} not {max}", gz[at.round() as usize]);
    // Vanishing where GZ changes sign.
    let k = van.floor() as usize;
    assert!(gz[k] > 0.0 && gz[(k + 1).min(180)] <= 0.0 + 1e-9 || van >= 180.0, "GZ around {van}°: {} {}", gz[k], gz[(k + 1).min(180)]);
    // The human table says the same.
    let o = run(&["trial", "gz", "--tug", asset("vessels/tugs/rastar_3200w.toml").to_str().expect("path")]);
    let t = text(&o);
    assert!(o.status.success() && t.contains("downflooding") && t.contains(&format!("{df:.1}")), "{t}");
}

fn variant_tug(dir: &std::path::Path, edit: impl Fn(String) -> String) -> std::path::PathBuf {
    let src = std::fs::read_to_string(asset("vessels/tugs/rastar_3200w.toml")).expect("read");
    let abs = asset("").display().to_string();
    let p = dir.join("tug.toml");
    std::fs::write(&p, edit(src.replace("\"../../", &format!("\"{abs}/")))).expect("write");
    p
}

#[test]
fn trial_gz_reports_a_bad_downflooding_point_with_its_place() {
    let dir = scratch("gz-bad");
    let tug = variant_tug(&dir, |s| {
        let a = s.find("downflooding_position_m = [").expect("point");
        let b = a + s[a..].find('\n').expect("eol");
        format!("{}downflooding_position_m = [-1.983, 4.206, 0.5]{}", &s[..a], &s[b..])
    });
    let o = run(&["trial", "gz", "--tug", tug.to_str().expect("path"), "--json"]);
    let t = text(&o);
    assert!(!o.status.success(), "{t}");
    assert!(t.contains("tug.toml:") && t.contains("stability.downflooding_position_m") && t.contains("above the waterline"), "{t}");
    let tug = variant_tug(&dir, |s| s.replace("bulwark_height_m = 1.0", "bulwark_height_m = \"1 m\""));
    let t = text(&run(&["trial", "gz", "--tug", tug.to_str().expect("path")]));
    assert!(t.contains("stability.bulwark_height_m") && t.contains("expected a number"), "{t}");
    let tug = variant_tug(&dir, |s| s.replace("downflooding_point = \"engine-room air intake\"\n", ""));
    let t = text(&run(&["trial", "gz", "--tug", tug.to_str().expect("path")]));
    assert!(t.contains("stability.downflooding_point") && t.contains("missing"), "{t}");
}

/// A tug girted on a bollard line made fast 8 m above the waterline abreast of the units, both units
/// thrusting to starboard at full power against it: it capsizes, and the run says so.
fn girting_scenario(dir: &std::path::Path, power: bool) -> std::path::PathBuf {
    let tug = variant_tug(dir, |s| {
        s.replace(
            "[towing_points]",
            "[towing_points]\nhook = [-12.0, 0.0, -8.0]   # test rig: a hook 8 m above the waterline, abreast of the units (no yaw couple)",
        )
    });
    let line = asset("towlines/hmpe_80mm.toml");
    let events = if power {
        "[[event]]\nt_s = 0.0\ntype = \"set_azimuth\"\nvessel = \"tug\"\nunit = 0\ndeg = 90.0\n\
         [[event]]\nt_s = 0.0\ntype = \"set_azimuth\"\nvessel = \"tug\"\nunit = 1\ndeg = 90.0\n\
         [[event]]\nt_s = 8.0\ntype = \"set_throttle\"\nvessel = \"tug\"\nunit = 0\nfrac = 1.0\n\
         [[event]]\nt_s = 8.0\ntype = \"set_throttle\"\nvessel = \"tug\"\nunit = 1\nfrac = 1.0\n"
    } else {
        ""
    };
    let body = format!(
        "[scenario]\nname = \"girting\"\nduration_s = {}\ndt_s = 0.02\n\n[[vessel]]\nname = \"tug\"\nfile = \"{}\"\n[vessel.initial]\nspeed_kn = 0.0\npropeller_rpm = 110.0\n\n\
         [[towline]]\nname = \"line\"\nfile = \"{}\"\nfrom = {{ point_ned_m = [-12.0, -59.8, -8.0] }}\nto = {{ vessel = \"tug\", point = \"hook\" }}\n\
         length_m = 60.0\nmodel = \"catenary\"\nweight = \"air\"\nwinch = false\n\n{events}",
        if power { 150.0 } else { 10.0 },
        tug.display(),
        line.display()
    );
    let p = dir.join("girting.toml");
    std::fs::write(&p, body).expect("write scenario");
    p
}

#[test]
fn a_capsize_is_in_the_summary_and_the_event_log() {
    let dir = scratch("gz-capsize");
    let out = dir.join("out");
    let o = run(&["run", girting_scenario(&dir, true).to_str().expect("path"), "--headless", "--out", out.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let s = json(&out.join("summary.json"));
    assert_eq!(s["capsized"], true, "{s}");
    assert!(s["capsized_at_s"].as_f64().is_some_and(|t| t > 8.0 && t < 150.0), "{s}");
    let log = std::fs::read_to_string(out.join("events.log")).expect("events.log");
    assert!(log.contains("tug: TUG CAPSIZED at "), "{log}");
    assert!(log.contains("line: released"), "{log}");
    assert_eq!(log.matches("deck edge immersed").count(), 1, "{log}");
    // Without power nothing happens, and the keys are still there.
    let out = dir.join("calm");
    let o = run(&["run", girting_scenario(&dir, false).to_str().expect("path"), "--headless", "--out", out.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let s = json(&out.join("summary.json"));
    assert_eq!(s["capsized"], false, "{s}");
    assert!(s["capsized_at_s"].is_null(), "{s}");
}
