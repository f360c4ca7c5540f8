//! `tugsim waves`: the realised Hs and Tp of 3-hour records against the requested, the JSON
//! contract, the plot, determinism by seed, and the errors.

use super::support::{bin, run, scratch, text};

fn waves(args: &[&str]) -> serde_json::Value {
    let dir = scratch("waves-json");
    let png = dir.join("w.png");
    let mut all = vec!["waves", "--json", "--png", png.to_str().unwrap()];
    all.extend_from_slice(args);
    let o = run(&all);
    assert!(o.status.success(), "{args:?}: {}", text(&o));
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{args:?}: {e}: {}", text(&o)))
}

fn f(v: &serde_json::Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} missing in {v}"))
}

#[test]
fn three_hour_records_realise_the_requested_hs_and_tp() {
    for (spectrum, hs, tp) in [("jonswap", "2", "8"), ("pm", "2", "8"), ("jonswap", "3.5", "11"), ("pm", "1", "6"), ("ittc", "2.5", "9")] {
        for seed in ["1", "2", "3"] {
            let v = waves(&["--hs", hs, "--tp", tp, "--spectrum", spectrum, "--seed", seed]);
            let (hs, tp): (f64, f64) = (hs.parse().unwrap(), tp.parse().unwrap());
            assert_eq!(f(&v, "duration_s"), 10_800.0, "3 hours by default");
            assert!((f(&v, "hs_m") / hs - 1.0).abs() < 0.05, "{spectrum} seed {seed}: {v}");
            assert!((f(&v, "tp_s") / tp - 1.0).abs() < 0.05, "{spectrum} seed {seed}: {v}");
            // The mean period, an integral of the record's spectrum, agrees with the target's.
            assert!((f(&v, "tm01_s") / f(&v, "tm01_target_s") - 1.0).abs() < 0.02, "{spectrum} seed {seed}: {v}");
            // The record's variance is the components' (up to their beating over 3 hours).
            assert!((f(&v, "m0_record_m2") / f(&v, "m0_components_m2") - 1.0).abs() < 0.1, "{v}");
        }
    }
}

#[test]
fn the_json_has_its_keys_and_the_plot_is_written() {
    let dir = scratch("waves-keys");
    let png = dir.join("spectrum.png");
    let o = run(&[
        "waves",
        "--hs",
        "2",
        "--tp",
        "8",
        "--duration-s",
        "3600",
        "--gamma",
        "2",
        "--from-deg",
        "45",
        "--spreading-s",
        "10",
        "--components",
        "150",
        "--seed",
        "9",
        "--png",
        png.to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for k in ["hs_m", "tp_s", "hs_requested_m", "tp_requested_s", "spectrum", "gamma", "seed", "components", "duration_s", "png"] {
        assert!(v.get(k).is_some(), "{k} missing: {v}");
    }
    assert_eq!(v["spectrum"], "jonswap");
    assert_eq!((f(&v, "gamma"), f(&v, "seed"), f(&v, "components"), f(&v, "duration_s")), (2.0, 9.0, 150.0, 3600.0));
    assert_eq!((f(&v, "hs_requested_m"), f(&v, "tp_requested_s"), f(&v, "spreading_s"), f(&v, "from_deg")), (2.0, 8.0, 10.0, 45.0));
    assert_eq!(v["png"].as_str(), Some(png.to_str().unwrap()));
    // The frequency range holds 99.5 % of the target's m0 and brackets the peak.
    let wp = 2.0 * std::f64::consts::PI / 8.0;
    assert!(f(&v, "omega_min_rad_s") < wp && wp < f(&v, "omega_max_rad_s"));
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).expect("the plot")));
    let info = decoder.read_info().expect("a PNG").info().clone();
    assert!(info.width >= 600 && info.height >= 400, "{}x{}", info.width, info.height);
    // The text form names the realised and requested values.
    let o = run(&["waves", "--hs", "2", "--tp", "8", "--spectrum", "pm", "--png", png.to_str().unwrap()]);
    let t = text(&o);
    assert!(o.status.success() && t.contains("hs_m") && t.contains("tp_s") && t.contains("Hs 2 m, Tp 8 s") && t.contains("seed 1"), "{t}");
}

#[test]
fn the_default_plot_goes_to_the_runs_folder() {
    let dir = scratch("waves-default");
    let o = bin().current_dir(&dir).args(["waves", "--hs", "1.5", "--tp", "7", "--duration-s", "600", "--json"]).output().unwrap();
    assert!(o.status.success(), "{}", text(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["png"].as_str(), Some("runs/waves_jonswap_hs1.5_tp7.png"));
    assert!(dir.join("runs/waves_jonswap_hs1.5_tp7.png").is_file());
}

#[test]
fn the_same_seed_gives_the_same_sea_and_another_seed_another() {
    let dir = scratch("waves-seed");
    let png = dir.join("s.png");
    let go = |seed: &str| {
        let o = run(&["waves", "--hs", "2", "--tp", "8", "--spreading-s", "20", "--seed", seed, "--png", png.to_str().unwrap(), "--json"]);
        assert!(o.status.success(), "{}", text(&o));
        o.stdout
    };
    assert_eq!(go("5"), go("5"));
    let (a, b): (serde_json::Value, serde_json::Value) =
        (serde_json::from_slice(&go("5")).unwrap(), serde_json::from_slice(&go("6")).unwrap());
    assert_ne!(f(&a, "hs_m"), f(&b, "hs_m"));
    // A short-crested sea keeps its Hs at a point.
    assert!((f(&a, "hs_m") / 2.0 - 1.0).abs() < 0.05, "{a}");
}

#[test]
fn bad_input_is_refused_with_the_option_and_what_was_expected() {
    let dir = scratch("waves-bad");
    let png = dir.join("b.png");
    let png = png.to_str().unwrap();
    for (args, needle) in [
        (vec!["--hs", "0", "--tp", "8"], "--hs 0: expected a significant wave height above 0 m"),
        (vec!["--hs", "-2", "--tp", "8"], "--hs -2"),
        (vec!["--hs", "2", "--tp", "0"], "--tp 0: expected a peak period above 0 s"),
        (vec!["--hs", "2", "--tp", "-8"], "--tp -8"),
        (vec!["--hs", "2", "--tp", "8", "--gamma", "0.5"], "--gamma 0.5: expected a JONSWAP peak enhancement factor in [1, 7]"),
        (vec!["--hs", "2", "--tp", "8", "--gamma", "12"], "--gamma 12"),
        (vec!["--hs", "2", "--tp", "8", "--spectrum", "pm", "--gamma", "3.3"], "--gamma applies to the JONSWAP spectrum only"),
        (vec!["--hs", "2", "--tp", "8", "--components", "0"], "--components 0: expected a number of wave components"),
        (vec!["--hs", "2", "--tp", "8", "--duration-s", "30"], "--duration-s 30: expected a record of at least 10 peak periods (80 s)"),
        (vec!["--hs", "2", "--tp", "8", "--dt-s", "3"], "--dt-s 3: expected a sampling step"),
        (vec!["--hs", "2", "--tp", "8", "--dt-s", "0"], "--dt-s 0"),
        (vec!["--hs", "2", "--tp", "8", "--spreading-s", "-1"], "--spreading-s -1: expected a cos-2s spreading exponent"),
        (vec!["--hs", "2", "--tp", "8", "--from-deg", "1000"], "--from-deg 1000"),
    ] {
        let mut all = vec!["waves", "--png", png];
        all.extend_from_slice(&args);
        let o = run(&all);
        let t = text(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {t}");
        assert!(t.contains(needle) && !t.contains("panicked"), "{args:?}: {t}");
    }
    // An unknown spectrum is the parser's: it names the option and the choices.
    let o = run(&["waves", "--hs", "2", "--tp", "8", "--spectrum", "bretschneider", "--png", png]);
    let t = text(&o);
    assert!(!o.status.success() && t.contains("--spectrum") && t.contains("jonswap") && t.contains("pm") && t.contains("ittc"), "{t}");
    assert!(!std::path::Path::new(png).exists(), "no plot for a refused sea");
}
