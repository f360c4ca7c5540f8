//! The debrief: the timeline shows any step of a recorded run bit for bit (keyframes plus the
//! journal replayed, whatever order the cursor moves in), and the whole window driven by
//! egui_kittest: a marker clicked moves the cursor there and the instruments show the recorded
//! values; "take control here" goes on live from that step in a new attempt whose first rows
//! are the parent's.

use std::path::{Path, PathBuf};
use std::time::Duration;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use tugsim::debrief::Timeline;
use tugsim::headless::{load, read_record};
use tugsim::trainer::{AppOptions, MappingSource, Pacing, TrainerApp};
use tugsim_sim::run::Run;
use tugsim_ui::MarkerKind;
use tugsim_ui::instruments::clock::format_sim_time;

use crate::support::{self, asset, json, run, text};

const SYNC: Duration = Duration::from_secs(300);

/// The arrest exercise run headless with no trainee input (the tanker fails at a seeded time).
fn idle_arrest(dir: &Path) -> PathBuf {
    let out = dir.join("arrest");
    let ex = asset("exercises/propulsion_failure_arrest.toml");
    let db = dir.join("records.sqlite");
    let o = run(&["exercise", "run", ex.to_str().unwrap(), "--headless", "--out", out.to_str().unwrap(), "--db", db.to_str().unwrap()]);
    assert!(out.join("assessment.json").exists(), "{}", text(&o));
    out
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn the_timeline_shows_any_step_bit_for_bit_in_any_order() {
    let d = support::scratch("debrief-timeline");
    let parent = idle_arrest(&d);
    let record = read_record(&parent).unwrap();
    let scenario = load(Path::new(&record.scenario)).unwrap();
    let mut timeline = Timeline::open(&parent).unwrap();
    assert_eq!(timeline.last_step, scenario.total_steps());
    assert!(timeline.keyframes() > 100, "{} keyframes", timeline.keyframes());
    // The world stepped straight through, state kept at these steps.
    let mut steps = vec![0, 1, 499, 500, 501, 11_381, 11_382, 47_000, 47_123, 89_999, timeline.last_step];
    steps.sort_unstable();
    let mut direct = Run::replay(&scenario, &record.journal).unwrap();
    let mut expected = Vec::new();
    for &s in &steps {
        while direct.world.step_index() < s {
            direct.step().unwrap();
        }
        expected.push((0..direct.world.vessels().len()).map(|i| bits(direct.world.vessel_state(i))).collect::<Vec<_>>());
    }
    // The cursor jumps back and forth, and steps forward from where it is.
    for k in [5, 0, 10, 3, 2, 4, 7, 6, 1, 9, 8, 10, 0] {
        timeline.seek(steps[k]).unwrap();
        assert_eq!(timeline.step(), steps[k]);
        let got: Vec<_> = (0..timeline.run().world.vessels().len()).map(|i| bits(timeline.run().world.vessel_state(i))).collect();
        assert_eq!(got, expected[k], "the state at step {} differs from the run's", steps[k]);
    }
    // Beyond the end is the end.
    timeline.seek(u64::MAX).unwrap();
    assert_eq!(timeline.step(), timeline.last_step);
}

/// The value of a CSV column at the row of time `t`, if there is one.
fn csv_value(run_dir: &Path, column: &str, t: f64) -> Option<f64> {
    let mut r = csv::Reader::from_path(run_dir.join("timeseries.csv")).unwrap();
    let k = r.headers().unwrap().iter().position(|h| h == column).unwrap();
    for row in r.records() {
        let row = row.unwrap();
        let tr: f64 = row[0].parse().unwrap();
        if (tr - t).abs() < 1e-6 {
            return Some(row[k].parse().unwrap());
        }
    }
    None
}

#[test]
fn a_marker_clicked_shows_the_recorded_state_and_take_control_goes_on_from_there() {
    let d = support::scratch("debrief-app");
    let parent = idle_arrest(&d);
    let options = AppOptions {
        pacing: Pacing::Manual,
        mapping: MappingSource::Builtin,
        gamepad: false,
        debrief: Some(parent.clone()),
        db: Some(d.join("records.sqlite")),
        ..AppOptions::new(PathBuf::new(), PathBuf::new())
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_step_dt(1.0 / 20.0)
        .with_render_cursor(false)
        .wgpu()
        .build_eframe(move |cc| TrainerApp::new(cc, options).expect("trainer app in debrief mode"));
    h.run_steps(3);
    let debrief = h.state().debrief().expect("debrief mode");
    assert!(h.state().physics().is_none(), "a debrief runs no physics");
    let markers = debrief.markers().to_vec();
    assert!(markers.iter().any(|m| m.kind == MarkerKind::Trigger), "{markers:?}");
    // A criterion on the recorded rows breaches at a row's time (a contact's, between rows).
    let breach = markers
        .iter()
        .find(|m| m.kind == MarkerKind::Breach && csv_value(&parent, "t_s", m.t_s).is_some())
        .cloned()
        .expect("the idle run breaches the arrest criterion");
    let label = format!("{} {}", breach.kind.label(), format_sim_time(breach.t_s));
    // The marker row scrolls: bring the button into view, then click it as a user would.
    h.get_all_by_label(&label).next().expect("the marker's button").scroll_to_me();
    h.run_steps(3);
    h.get_all_by_label(&label).next().expect("the marker's button").click();
    h.run_steps(2);
    let v = h.state().view().clone();
    assert!((v.sim_time_s - breach.t_s).abs() < 1e-9, "cursor at {} s, the breach at {} s", v.sim_time_s, breach.t_s);
    let tension = csv_value(&parent, "towline_tension_max_t", breach.t_s).unwrap();
    assert!((v.towline.tension_t - tension).abs() < 1e-6, "tension shown {} t, recorded {tension} t", v.towline.tension_t);
    let speed = csv_value(&parent, "tanker_speed_kn", breach.t_s).unwrap();
    assert!((v.ship.speed_kn - speed).abs() < 1e-6, "ship speed shown {} kn, recorded {speed} kn", v.ship.speed_kn);
    let k = h.state().snapshot().unwrap().step;

    h.get_by_label("Take control here").click();
    h.run_steps(2);
    assert!(h.state().debrief().is_none(), "live again");
    let p = h.state().physics().expect("a physics thread from the cursor");
    let s = p.current();
    assert_eq!(s.step, k);
    assert!(s.paused, "the trainee takes the levers before going on");
    assert!(s.exercise.is_some(), "the exercise goes on");
    let branch = s.out_dir.clone();
    p.advance(250);
    assert!(p.sync(SYNC));
    h.step();
    assert_eq!(h.state().snapshot().unwrap().step, k + 250);
    h.state_mut().shutdown();
    let rec = json(&branch.join("run.json"));
    assert_eq!(rec["branch_of"]["step"], k);
    let info = json(&branch.join("exercise.json"));
    assert_eq!(info["branch_of"]["step"], k);
    assert!(branch.join("assessment.json").exists());
    // The branch's rows up to the cursor are the parent's.
    let upto = |p: &Path| {
        let csv = std::fs::read_to_string(p.join("timeseries.csv")).unwrap();
        let keep = |l: &&str| l.split(',').next().and_then(|t| t.parse::<f64>().ok()).is_none_or(|t| t <= breach.t_s + 1e-9);
        csv.lines().take_while(keep).map(str::to_string).collect::<Vec<_>>()
    };
    let (a, b) = (upto(&branch), upto(&parent));
    assert!(b.len() > 100, "{} rows", b.len());
    assert_eq!(a, b);
    // And it replays on its own, byte for byte.
    let o = run(&["replay", branch.to_str().unwrap(), "--out", d.join("replay").to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(std::fs::read(branch.join("timeseries.csv")).unwrap(), std::fs::read(d.join("replay/timeseries.csv")).unwrap());
}
