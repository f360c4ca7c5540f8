//! The standard alerts: thresholds give the right levels and words.

use tugsim_ui::view::{Alert, AlertLevel};
use tugsim_ui::{ConsoleView, derive_alerts};

/// A quiet view: the sample with every condition normal.
fn quiet() -> ConsoleView {
    let mut v = ConsoleView::sample();
    v.towline.tension_t = 100.0;
    v.towline.pct_mbl = 100.0 / v.towline.mbl_t * 100.0;
    v.tug.heel_deg = 5.0;
    v.ship.propulsion_ok = true;
    v.ship.propulsion = "RUNNING 60 rpm".to_string();
    v.pad.connected = true;
    v
}

fn with_tension(t: f64) -> ConsoleView {
    let mut v = quiet();
    v.towline.tension_t = t;
    v.towline.pct_mbl = t / v.towline.mbl_t * 100.0;
    v
}

fn only(v: &ConsoleView) -> Option<Alert> {
    let a = derive_alerts(v);
    assert!(a.len() <= 1, "{a:?}");
    a.into_iter().next()
}

#[test]
fn quiet_view_has_no_alerts() {
    assert!(derive_alerts(&quiet()).is_empty());
}

#[test]
fn towline_thresholds() {
    let v = quiet();
    let (swl, mbl) = (v.towline.swl_t, v.towline.mbl_t);
    assert_eq!(only(&with_tension(swl - 1.0)), None);
    let a = only(&with_tension(swl + 5.0)).expect("above SWL");
    assert_eq!(a.level, AlertLevel::Caution);
    assert_eq!(a.text, format!("TOWLINE {:.0} % MBL — ABOVE SWL", (swl + 5.0) / mbl * 100.0));
    let a = only(&with_tension(0.80 * mbl)).expect("80 %");
    assert_eq!((a.level, a.text.as_str()), (AlertLevel::Warning, "TOWLINE 80 % MBL"));
    let a = only(&with_tension(0.92 * mbl)).expect("92 %");
    assert_eq!((a.level, a.text.as_str()), (AlertLevel::Warning, "TOWLINE 92 % MBL"));
    let a = only(&with_tension(0.95 * mbl)).expect("95 %");
    assert_eq!((a.level, a.text.as_str()), (AlertLevel::Alarm, "TOWLINE 95 % MBL"));
    let mut v = with_tension(0.0);
    v.towline.broken = true;
    let a = only(&v).expect("broken");
    assert_eq!((a.level, a.text.as_str()), (AlertLevel::Alarm, "TOWLINE PARTED"));
}

#[test]
fn heel_thresholds() {
    let mut v = quiet();
    v.tug.deck_edge_deg = 12.2;
    v.tug.heel_limit_deg = 15.0;
    v.tug.heel_deg = 12.0;
    assert_eq!(only(&v), None);
    v.tug.heel_deg = -14.0;
    let a = only(&v).expect("past deck edge");
    assert_eq!((a.level, a.text.as_str()), (AlertLevel::Warning, "HEEL 14° — GIRTING RISK"));
    v.tug.heel_deg = 16.2;
    let a = only(&v).expect("past the limit");
    assert_eq!((a.level, a.text.as_str()), (AlertLevel::Alarm, "HEEL 16° — GIRTING RISK"));
}

#[test]
fn failures_and_states_in_words() {
    type Case = (Box<dyn Fn(&mut ConsoleView)>, AlertLevel, &'static str);
    let cases: Vec<Case> = vec![
        (Box::new(|v| v.ship.propulsion_ok = false), AlertLevel::Warning, "TANKER PROPULSION LOST"),
        (Box::new(|v| v.ship.steering_ok = false), AlertLevel::Warning, "TANKER STEERING FAILURE"),
        (Box::new(|v| v.units[0].engine_running = false), AlertLevel::Alarm, "PORT ENGINE LOST"),
        (Box::new(|v| v.units[1].engine_running = false), AlertLevel::Alarm, "STBD ENGINE LOST"),
        (Box::new(|v| v.winch.brake_failed = true), AlertLevel::Alarm, "WINCH BRAKE FAILURE"),
        (Box::new(|v| v.pad.connected = false), AlertLevel::Warning, "PAD DISCONNECTED — LEVERS HELD"),
        (Box::new(|v| v.running_slow = Some(0.8)), AlertLevel::Caution, "RUNNING SLOW ×0.8"),
    ];
    for (set, level, text) in cases {
        let mut v = quiet();
        set(&mut v);
        let a = only(&v).unwrap_or_else(|| panic!("no alert for {text}"));
        assert_eq!((a.level, a.text.as_str()), (level, text));
    }
    let mut v = quiet();
    v.pad.connected = false;
    v.pad.seen = false;
    assert_eq!(only(&v), None, "keyboard-only sessions are not nagged");
}

#[test]
fn most_urgent_first() {
    let mut v = with_tension(0.97 * quiet().towline.mbl_t);
    v.running_slow = Some(0.5);
    v.ship.steering_ok = false;
    v.units[1].engine_running = false;
    let levels: Vec<AlertLevel> = derive_alerts(&v).iter().map(|a| a.level).collect();
    assert_eq!(levels, vec![AlertLevel::Alarm, AlertLevel::Alarm, AlertLevel::Warning, AlertLevel::Caution]);
    assert_eq!(derive_alerts(&v)[0].text, "TOWLINE 97 % MBL");
}

/// Another tug's dangers are named after it, at the trainee's own thresholds.
#[test]
fn another_tugs_alerts_are_named() {
    let mut v = quiet();
    let mut t = tugsim_ui::view::TugPanelView {
        name: "tug_stbd".into(),
        ai: true,
        towline: tugsim_ui::view::TowlineView { tension_t: 50.0, swl_t: 165.0, mbl_t: 412.0, pct_mbl: 50.0 / 412.0 * 100.0, broken: false },
        heel_deg: 3.0,
        deck_edge_deg: 12.0,
        heel_limit_deg: 15.0,
        drives: vec![(0.0, 100.0, true), (0.0, 100.0, true)],
        ..Default::default()
    };
    v.other_tugs.push(t.clone());
    assert!(derive_alerts(&v).is_empty(), "{:?}", derive_alerts(&v));
    t.towline.tension_t = 0.85 * 412.0;
    t.towline.pct_mbl = 85.0;
    t.heel_deg = -16.0;
    t.drives[1].2 = false;
    v.other_tugs[0] = t.clone();
    let texts: Vec<(AlertLevel, String)> = derive_alerts(&v).into_iter().map(|a| (a.level, a.text)).collect();
    assert!(texts.contains(&(AlertLevel::Warning, "TUG_STBD TOWLINE 85 % MBL".into())), "{texts:?}");
    assert!(texts.contains(&(AlertLevel::Alarm, "TUG_STBD HEEL 16° — GIRTING RISK".into())), "{texts:?}");
    assert!(texts.contains(&(AlertLevel::Alarm, "TUG_STBD STBD ENGINE LOST".into())), "{texts:?}");
    t.capsized = true;
    v.other_tugs[0] = t;
    let texts: Vec<String> = derive_alerts(&v).into_iter().map(|a| a.text).collect();
    assert_eq!(texts, vec!["TUG_STBD CAPSIZED".to_string()]);
}
