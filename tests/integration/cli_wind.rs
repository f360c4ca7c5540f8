//! `tugsim loads wind`: the JSON contract, the closed form of a beam wind on the file's areas,
//! the sign conventions, and the errors.

use super::support::{asset, run, text};

fn loads(vessel: &str, speed_kn: &str, angle_deg: &str) -> serde_json::Value {
    let v = asset(vessel);
    let o = run(&["loads", "wind", "--vessel", v.to_str().unwrap(), "--speed-kn", speed_kn, "--angle-deg", angle_deg, "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    serde_json::from_slice(&o.stdout).expect("JSON")
}

fn f(v: &serde_json::Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} missing in {v}"))
}

#[test]
fn wind_loads_follow_the_closed_form_and_the_body_frame_signs() {
    for vessel in ["vessels/kvlcc2.toml", "vessels/tugs/rastar_3200w.toml"] {
        let beam = loads(vessel, "40", "90");
        for k in ["X_N", "Y_N", "N_Nm", "K_Nm", "CX", "CY", "CN", "A_F_m2", "A_L_m2"] {
            assert!(beam[k].is_number(), "{vessel}: {k}");
        }
        assert!(beam["model"].as_str().is_some_and(|m| m.contains("Blendermann")));
        // A beam wind from starboard: Y = ½ρ_a V² C_Y A_L, pushing to port and heeling to port.
        let v = 40.0 * 1852.0 / 3600.0;
        let q = 0.5 * 1.224 * v * v;
        assert!((f(&beam, "Y_N") - q * f(&beam, "CY") * f(&beam, "A_L_m2")).abs() < 1e-9 * f(&beam, "Y_N").abs());
        assert!(f(&beam, "Y_N") < 0.0 && f(&beam, "K_Nm") < 0.0, "{vessel}: {beam}");
        assert!(f(&beam, "X_N").abs() < 1e-6 * f(&beam, "Y_N").abs());
        // Head wind pushes astern; from astern it pushes ahead; from port it mirrors starboard.
        assert!(f(&loads(vessel, "40", "0"), "X_N") < 0.0);
        assert!(f(&loads(vessel, "40", "180"), "X_N") > 0.0);
        let (s, p) = (loads(vessel, "40", "60"), loads(vessel, "40", "-60"));
        assert_eq!(f(&s, "Y_N"), -f(&p, "Y_N"));
        assert_eq!(f(&s, "X_N"), f(&p, "X_N"));
        // Twice the wind, four times the load.
        let double = loads(vessel, "80", "60");
        assert!((f(&double, "Y_N") - 4.0 * f(&s, "Y_N")).abs() < 1e-9 * f(&s, "Y_N").abs());
    }
    // The tanker's freeboard and accommodation take far more wind than the tug.
    assert!(f(&loads("vessels/kvlcc2.toml", "40", "90"), "Y_N") < 10.0 * f(&loads("vessels/tugs/rastar_3200w.toml", "40", "90"), "Y_N"));
}

#[test]
fn wind_loads_refuse_bad_input_and_a_vessel_without_windage() {
    let v = asset("vessels/kvlcc2.toml");
    let o = run(&["loads", "wind", "--vessel", v.to_str().unwrap(), "--speed-kn", "-5", "--angle-deg", "0"]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("[0, 200] knots"), "{}", text(&o));
    let model = asset("vessels/kvlcc2_l7.toml");
    let o = run(&["loads", "wind", "--vessel", model.to_str().unwrap(), "--speed-kn", "10", "--angle-deg", "0"]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("no [windage] table"), "{}", text(&o));
}
