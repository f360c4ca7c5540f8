//! Telemetry to Rerun: a recorded `.rrd` decodes to the expected entities, timelines and row
//! counts; a missing viewer fails fast with the install hint; the cost of one `log` call.

use std::collections::{BTreeMap, BTreeSet};
use std::io::BufReader;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use rerun::external::re_log_encoding::DecoderApp;
use rerun::log::{Chunk, LogMsg};
use tugsim::telemetry::{ArrowFrame, LineFrame, NO_VIEWER_HINT, Sink, Telemetry, TelemetryError, TelemetryFrame, VesselFrame};

use crate::support::scratch;

const SCALARS: [&str; 7] = [
    "towline/tension_t",
    "tug/port/rpm",
    "tanker/speed_kn",
    "tug/heel_deg",
    "forces/steering_t",
    "forces/braking_t",
    "tug/port/azimuth_deg",
];

/// A tanker going north at 6 kn with a tug on a 60 m towline off its stern quarter.
fn frame(i: u64) -> TelemetryFrame {
    let t = i as f64 * 0.5;
    let north = 3.09 * t;
    let yaw = 0.3 * (0.1 * t).sin();
    let tanker = VesselFrame {
        name: "tanker".into(),
        position_ned_m: [north, 0.0, 0.0],
        euler_rad: [0.0, 0.0, 0.02 * (0.05 * t).sin()],
        length_m: 250.0,
        beam_m: 44.0,
        depth_m: 24.0,
        draught_m: 15.0,
    };
    let tug_pos = [north - 125.0 - 55.0 * yaw.cos(), 20.0 * yaw.sin(), 0.0];
    let tug = VesselFrame {
        name: "tug".into(),
        position_ned_m: tug_pos,
        euler_rad: [0.05 * (0.3 * t).sin(), 0.01, yaw],
        length_m: 32.0,
        beam_m: 12.5,
        depth_m: 5.5,
        draught_m: 4.0,
    };
    let a = [north - 125.0, 0.0, -9.0];
    let b = [tug_pos[0] + 10.0, tug_pos[1], -1.5];
    let points = (0..=20)
        .map(|k| {
            let s = f64::from(k) / 20.0;
            [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]) + 4.0 * s * (1.0 - s)]
        })
        .collect();
    let tension = 40.0 + 20.0 * (0.2 * t).sin();
    let line =
        LineFrame { name: "towline".into(), points_ned_m: points, tension_t: tension, fraction_mbl: tension / 200.0, broken: i >= 40 };
    let arrows = vec![
        ArrowFrame {
            path: "tug/thrust/port".into(),
            origin_ned_m: [tug_pos[0] - 12.0, tug_pos[1] - 3.0, 3.5],
            force_ned_n: [3.0e5, -1.0e5, 0.0],
        },
        ArrowFrame {
            path: "tug/thrust/stbd".into(),
            origin_ned_m: [tug_pos[0] - 12.0, tug_pos[1] + 3.0, 3.5],
            force_ned_n: [3.0e5, 1.0e5, 0.0],
        },
        ArrowFrame { path: "tanker/towline_force".into(), origin_ned_m: a, force_ned_n: [-tension * 9806.65, 0.0, 0.0] },
        ArrowFrame { path: "tug/hull_force".into(), origin_ned_m: tug_pos, force_ned_n: [-2.0e5, 5.0e4, 0.0] },
    ];
    let values = [tension, 1200.0, 6.0, 3.0 * (0.3 * t).sin(), 25.0, 30.0, 15.0];
    let scalars = SCALARS.iter().zip(values).map(|(p, v)| ((*p).to_owned(), v)).collect();
    TelemetryFrame { time_s: t, step: i * 50, vessels: vec![tanker, tug], lines: vec![line], arrows, scalars }
}

/// What a decoded `.rrd` holds: rows per (entity, static?), and the timeline names.
struct Decoded {
    rows: BTreeMap<(String, bool), usize>,
    timelines: BTreeSet<String>,
}

fn decode(path: &Path) -> Decoded {
    let file = std::fs::File::open(path).expect("open rrd");
    let mut rows = BTreeMap::new();
    let mut timelines = BTreeSet::new();
    for msg in DecoderApp::decode_lazy(BufReader::new(file)) {
        if let LogMsg::ArrowMsg(_, arrow) = &msg.expect("decode rrd message") {
            let chunk = Chunk::from_arrow_msg(arrow).expect("chunk");
            *rows.entry((chunk.entity_path().to_string(), chunk.is_static())).or_insert(0) += chunk.num_rows();
            timelines.extend(chunk.timelines().keys().map(|t| t.as_str().to_owned()));
        }
    }
    Decoded { rows, timelines }
}

#[test]
fn recording_decodes_to_the_scene() {
    let dir = scratch("telemetry-rrd");
    let rrd = dir.join("run.rrd");
    let mut tel = Telemetry::start("tugsim_test", &[Sink::File(rrd.clone())]).expect("start telemetry");
    const FRAMES: u64 = 50;
    for i in 0..FRAMES {
        tel.log(&frame(i)).expect("log frame");
        if i == 30 {
            tel.log_event(15.0, "towline parted at 81 t").expect("log event");
        }
    }
    tel.finish().expect("finish");

    let d = decode(&rrd);
    let temporal = |e: &str| d.rows.get(&(e.to_owned(), false)).copied().unwrap_or(0);
    let has_static = |e: &str| d.rows.contains_key(&(e.to_owned(), true));
    let listing = format!("{:#?}", d.rows);

    for vessel in ["/world/tanker", "/world/tug"] {
        assert_eq!(temporal(vessel), FRAMES as usize, "transform rows of {vessel}: {listing}");
        assert!(has_static(vessel), "no static hull block for {vessel}: {listing}");
        assert!(has_static(&format!("{vessel}/deck")), "no static deck outline for {vessel}: {listing}");
    }
    assert_eq!(temporal("/world/towline"), FRAMES as usize, "{listing}");
    for arrow in [
        "/world/forces/tug/thrust/port",
        "/world/forces/tug/thrust/stbd",
        "/world/forces/tanker/towline_force",
        "/world/forces/tug/hull_force",
    ] {
        assert_eq!(temporal(arrow), FRAMES as usize, "rows of {arrow}: {listing}");
    }
    for scalar in SCALARS {
        let e = format!("/{scalar}");
        assert_eq!(temporal(&e), FRAMES as usize, "rows of {e}: {listing}");
        assert!(has_static(&e), "no static SeriesLines for {e}: {listing}");
    }
    assert_eq!(temporal("/events"), 1, "{listing}");
    assert!(has_static("/world"), "no view coordinates on /world: {listing}");
    assert!(has_static("/legend"), "no legend: {listing}");
    for timeline in ["sim_time", "step"] {
        assert!(d.timelines.contains(timeline), "timeline {timeline} missing: {:?}", d.timelines);
    }
}

#[test]
fn recording_and_logging_nothing_still_gives_a_valid_file() {
    let dir = scratch("telemetry-empty");
    let rrd = dir.join("empty.rrd");
    Telemetry::start("tugsim_test", &[Sink::File(rrd.clone())]).expect("start").finish().expect("finish");
    let d = decode(&rrd);
    assert!(d.rows.contains_key(&("/world".to_owned(), true)), "{:#?}", d.rows);
}

#[test]
fn unwritable_file_is_an_error() {
    let dir = scratch("telemetry-bad");
    let bad = dir.join("no-such-folder").join("run.rrd");
    match Telemetry::start("tugsim_test", &[Sink::File(bad)]) {
        Err(e @ TelemetryError::CreateFile { .. }) => assert!(e.to_string().contains("no-such-folder"), "{e}"),
        other => panic!("expected CreateFile, got {other:?}"),
    }
}

/// Runs [`no_viewer_child`] in a child process whose `PATH` is empty: `Sink::Viewer` must fail
/// fast with the install hint, without hanging or panicking.
#[test]
fn missing_viewer_fails_fast_with_install_hint() {
    if std::net::TcpStream::connect_timeout(&([127, 0, 0, 1], rerun::DEFAULT_SERVER_PORT).into(), Duration::from_millis(300)).is_ok() {
        eprintln!("skipped: something listens on the default Rerun port");
        return;
    }
    let started = Instant::now();
    let out = Command::new(std::env::current_exe().expect("test binary"))
        .args(["--exact", "telemetry::no_viewer_child", "--ignored", "--nocapture", "--test-threads=1"])
        .env("PATH", "")
        .env("TUGSIM_TELEMETRY_NO_VIEWER_CHILD", "1")
        .output()
        .expect("run child");
    let elapsed = started.elapsed();
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "child failed after {elapsed:?}:\n{text}");
    assert!(text.contains("1 passed"), "child did not run:\n{text}");
    assert!(elapsed < Duration::from_secs(10), "took {elapsed:?}");
}

#[test]
#[ignore = "run by missing_viewer_fails_fast_with_install_hint with an empty PATH"]
fn no_viewer_child() {
    if std::env::var_os("TUGSIM_TELEMETRY_NO_VIEWER_CHILD").is_none() {
        return;
    }
    let started = Instant::now();
    let dir = scratch("telemetry-noviewer");
    let result = Telemetry::start("tugsim_test", &[Sink::File(dir.join("run.rrd")), Sink::Viewer]);
    let elapsed = started.elapsed();
    match result {
        Err(e @ TelemetryError::NoViewer { .. }) => {
            let msg = e.to_string();
            println!("NoViewer after {elapsed:?}: {msg}");
            assert!(msg.starts_with(NO_VIEWER_HINT), "{msg}");
            for needle in [
                "pip install rerun-sdk==0.36.3",
                "cargo install rerun-cli --version 0.36.3 --locked",
                "--record FILE.rrd",
                "`rerun FILE.rrd`",
            ] {
                assert!(msg.contains(needle), "{needle:?} missing from {msg}");
            }
        }
        other => panic!("expected NoViewer, got {other:?}"),
    }
    assert!(elapsed < Duration::from_secs(2), "NoViewer took {elapsed:?}");
}

/// Prints the cost of one `log` call (not asserted: timings vary between machines).
#[test]
fn log_cost_benchmark() {
    let dir = scratch("telemetry-bench");
    const FRAMES: u64 = 2_000;
    let frames: Vec<TelemetryFrame> = (0..FRAMES).map(frame).collect();
    let mut tel = Telemetry::start("tugsim_bench", &[Sink::File(dir.join("bench.rrd"))]).expect("start");
    tel.log(&frames[0]).expect("warm-up");
    let started = Instant::now();
    for f in &frames[1..] {
        tel.log(f).expect("log");
    }
    let logging = started.elapsed();
    let started = Instant::now();
    tel.finish().expect("finish");
    let finishing = started.elapsed();
    let per_frame = logging.as_secs_f64() / (FRAMES - 1) as f64;
    let bytes = std::fs::metadata(dir.join("bench.rrd")).map(|m| m.len()).unwrap_or(0);
    // Many batches: every frame must still be there.
    let d = decode(&dir.join("bench.rrd"));
    assert_eq!(d.rows.get(&("/towline/tension_t".to_owned(), false)).copied(), Some(FRAMES as usize));
    assert_eq!(d.rows.get(&("/world/tug".to_owned(), false)).copied(), Some(FRAMES as usize));
    println!(
        "telemetry log(): {:.1} µs per frame (2 vessels, 1 line of 21 points, 4 arrows, 7 scalars; {} frames to a file sink); \
         finish {:.1} ms; {:.1} µs per frame with finish; {:.1} kB per frame on disk",
        per_frame * 1e6,
        FRAMES - 1,
        finishing.as_secs_f64() * 1e3,
        (logging + finishing).as_secs_f64() / (FRAMES - 1) as f64 * 1e6,
        bytes as f64 / FRAMES as f64 / 1e3
    );
}

/// A program on a loopback port that accepts connections and never reads them (a hung viewer).
fn silent_peer() -> u16 {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    let port = listener.local_addr().expect("addr").port();
    // Detached: it holds every connection until the test process ends.
    std::thread::spawn(move || {
        let mut held = Vec::new();
        for c in listener.incoming().flatten() {
            held.push(c);
        }
    });
    port
}

/// Waits for the child; kills it and fails if it runs past `limit` (a hang guard, not a timing).
fn wait_or_kill(mut child: std::process::Child, limit: Duration) -> std::process::Output {
    let started = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if started.elapsed() > limit {
            let _ = child.kill();
            panic!("the run hung with a viewer that never reads");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    child.wait_with_output().expect("output")
}

/// The stand-by scenario, `duration_s` long, in `dir`.
fn standby(dir: &Path, duration_s: f64) -> std::path::PathBuf {
    let text = std::fs::read_to_string(crate::support::asset("scenarios/escort_standby_10kn.toml")).expect("scenario");
    let text = text
        .replace("duration_s = 3600.0", &format!("duration_s = {duration_s:.1}"))
        .replace("../vessels", "@VESSELS@")
        .replace("../towlines", &crate::support::asset("towlines").display().to_string());
    crate::support::write_scenario(dir, "standby.toml", &text)
}

/// Starts a headless run of `scenario` into `out` streaming to a viewer at `port`.
fn run_with_viewer(scenario: &Path, out: &Path, port: u16) -> std::process::Child {
    crate::support::bin()
        .args(["run", scenario.to_str().expect("path"), "--headless", "--rerun", "--out", out.to_str().expect("path")])
        .env("TUGSIM_RERUN_ADDR", format!("127.0.0.1:{port}"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("run tugsim")
}

#[test]
fn a_viewer_that_never_reads_neither_stops_nor_hangs_the_run() {
    let port = silent_peer();
    let d = scratch("telemetry-silent");
    let scenario = standby(&d, 3600.0);
    let out = d.join("run");
    let child = run_with_viewer(&scenario, &out, port);
    let o = wait_or_kill(child, Duration::from_secs(300));
    let text = crate::support::text(&o);
    assert!(o.status.success(), "{text}");
    assert!(text.contains("Rerun viewer did not"), "the viewer's failure is reported: {text}");
    let summary: serde_json::Value = crate::support::json(&out.join("summary.json"));
    assert_eq!(summary["completed"], true);
    let rows = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv").lines().count();
    assert_eq!(rows, 3602, "every row written");
}

#[test]
fn an_interrupt_with_a_viewer_that_never_reads_stops_the_run_cleanly() {
    let port = silent_peer();
    let d = scratch("telemetry-silent-int");
    let scenario = standby(&d, 86_400.0);
    let out = d.join("run");
    let child = run_with_viewer(&scenario, &out, port);
    let pid = child.id().to_string();
    let csv = out.join("timeseries.csv");
    let started = Instant::now();
    // Once rows are being written (the run goes on, whatever the viewer does), interrupt it.
    while std::fs::read_to_string(&csv).map(|t| t.lines().count()).unwrap_or(0) < 200 {
        assert!(started.elapsed() < Duration::from_secs(300), "no rows were written");
        std::thread::sleep(Duration::from_millis(20));
    }
    let k = Command::new("kill").args(["-INT", &pid]).status().expect("kill");
    assert!(k.success());
    let o = wait_or_kill(child, Duration::from_secs(120));
    assert_eq!(o.status.code(), Some(130), "{}", crate::support::text(&o));
    let summary: serde_json::Value = crate::support::json(&out.join("summary.json"));
    assert_eq!(summary["completed"], false);
}
