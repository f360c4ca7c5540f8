//! `tugsim report RUN_DIR`: the exercise report of a real run folder (the propulsion-failure
//! scenario run headless, with a hand-written assessment that has an overridden criterion, a
//! breached one and a retake of a second folder) is one self-contained HTML file: every
//! criterion is in it, nothing from a file is left unescaped, nothing is loaded from outside,
//! and headless Chromium renders it (a non-blank screenshot, no console message, no network
//! request). Bad input names the file; a missing parent folder is said in the report; a
//! two-hour run at 10 Hz stays a small file.

use std::fmt::Write as _;
use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use super::support::{asset, json, run, scratch, text};

/// A criterion of the assessment, as the exercise engine writes it.
#[allow(clippy::too_many_arguments)]
fn criterion(
    id: &str,
    description: &str,
    channel: Option<&str>,
    value: f64,
    threshold: f64,
    comparison: &str,
    unit: &str,
    passed: bool,
    automatic: bool,
    breach: Option<f64>,
    over: serde_json::Value,
) -> serde_json::Value {
    serde_json::json!({
        "id": id, "description": description, "quantity": format!("{id} quantity"), "channel": channel,
        "value": value, "threshold": threshold, "comparison": comparison, "unit": unit, "phase": "after failure",
        "weight": 1.0, "passed": passed, "automatic_passed": automatic, "first_breach_s": breach, "override": over,
    })
}

fn assessment(criteria: Vec<serde_json::Value>, score: f64, passed: bool, branch_of: serde_json::Value) -> serde_json::Value {
    serde_json::json!({
        "format": "tugsim-assessment-1",
        "exercise": "Propulsion failure, arrest <& \"quoted\">",
        "exercise_file": "assets/exercises/propulsion_failure_arrest.toml",
        "exercise_sha256": "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef",
        "trainee": "A. Smith",
        "started_utc": "2026-12-17T07:00:00Z",
        "completed": true, "passed": passed, "score": score, "validated": false,
        "brief": {
            "title": "Arrest a tanker after a propulsion failure",
            "summary": "The tanker loses propulsion at 30 s; steer and then brake her to below 1 kn.",
            "objectives": ["Hold an indirect attitude on the port quarter", "Arrest the tanker"],
            "conditions": ["KVLCC2 at 10 kn, calm water", "RAstar 3200-W on an 80 m line"],
            "limits": ["Tug heel at most 15°", "Line tension below 85 % MBL"],
        },
        "criteria": criteria,
        "events": [
            {"t_s": 30.0, "kind": "fault", "message": "tanker: propulsion failure (shaft locked, rudder frozen)"},
            {"t_s": 31.0, "kind": "trigger", "message": "escort controller on"},
            {"t_s": 200.0, "kind": "breach", "message": "max_tension above its threshold"},
            {"t_s": 420.0, "kind": "command", "message": "tug: port drive throttle 75 %"},
            {"t_s": 900.0, "kind": "alarm", "message": "tug heel above 10°"},
        ],
        "branch_of": branch_of,
    })
}

fn criteria(summary: &serde_json::Value, scale: f64) -> Vec<serde_json::Value> {
    let tension = summary["max_tension_t"].as_f64().unwrap();
    let heel = summary["max_tug_heel_deg"].as_f64().unwrap();
    let over = serde_json::json!({"passed": true, "remark": "peak during the planned braking <ok>", "by": "Capt. <b>Jones</b>"});
    vec![
        criterion(
            "arrest_time",
            "Time to arrest the tanker",
            Some("tanker_speed_kn"),
            1213.0 * scale,
            1100.0,
            "at_most",
            "s",
            false,
            false,
            Some(1130.0),
            serde_json::Value::Null,
        ),
        criterion(
            "max_tension",
            "<script>alert(1)</script> largest line tension",
            Some("towline_tension_max_t"),
            tension * scale,
            0.8 * tension,
            "at_most",
            "t",
            true,
            false,
            Some(200.0),
            over,
        ),
        criterion(
            "max_heel",
            "Largest tug heel",
            Some("tug_phi_deg"),
            heel * scale,
            15.0,
            "at_most",
            "deg",
            true,
            true,
            None,
            serde_json::Value::Null,
        ),
        criterion(
            "steering_force",
            "Largest steering force",
            Some("towline_steering_N"),
            40.0 * scale,
            30.0,
            "at_least",
            "t",
            true,
            true,
            None,
            serde_json::Value::Null,
        ),
        criterion("lookout", "Lookout kept (instructor)", None, 1.0, 1.0, "at_least", "", true, true, None, serde_json::Value::Null),
    ]
}

/// Values of the `src` and `href` attributes of an HTML text.
fn link_attributes(html: &str) -> Vec<String> {
    let mut found = Vec::new();
    for attr in ["src=", "href="] {
        let mut rest = html;
        while let Some(i) = rest.find(attr) {
            rest = &rest[i + attr.len()..];
            let value: String = rest.trim_start_matches(['"', '\'']).chars().take_while(|c| !matches!(c, '"' | '\'' | ' ' | '>')).collect();
            found.push(value);
        }
    }
    found
}

/// What headless Chromium did with a page: its screenshot, console messages and the URLs the
/// page asked the network for.
pub(crate) struct Rendered {
    pub(crate) png: PathBuf,
    pub(crate) console: Vec<String>,
    pub(crate) requests: Vec<String>,
    pub(crate) seconds: f64,
}

fn chromium_binary() -> PathBuf {
    let found = std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths).flat_map(|d| ["chromium", "chromium-browser"].map(|n| d.join(n))).find(|p| p.is_file())
    });
    found.unwrap_or_else(|| panic!("chromium is not installed: the report test renders the page in headless Chromium (scripts/deps.sh installs it; Debian package `chromium`)"))
}

/// Renders `page` in headless Chromium (own profile, every host unresolvable, killed after 60 s).
pub(crate) fn render(page: &Path, work: &Path, size: (u32, u32)) -> Rendered {
    let profile = work.join("chromium-profile");
    let png = work.join(format!("{}.png", page.file_stem().unwrap().to_string_lossy()));
    let netlog = work.join("netlog.json");
    let url = format!("file://{}", page.canonicalize().unwrap().display());
    let started = Instant::now();
    let mut child = Command::new(chromium_binary())
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"])
        .args(["--disable-component-update", "--host-resolver-rules=MAP * ~NOTFOUND", "--enable-logging=stderr", "--v=0"])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--log-net-log={}", netlog.display()))
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!("--window-size={},{}", size.0, size.1))
        .arg(&url)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start chromium");
    let mut stderr = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stderr.read_to_string(&mut s);
        s
    });
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if started.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("chromium did not finish within 60 s on {url}");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let seconds = started.elapsed().as_secs_f64();
    let log = reader.join().unwrap();
    assert!(status.success(), "chromium failed ({status}):\n{log}");
    let console = log.lines().filter(|l| l.contains(":CONSOLE")).map(str::to_string).collect();
    // The net log lists every request; those of the page carry its file:// isolation key
    // (Chromium's own background requests have none).
    let net = json(&netlog);
    let types = &net["constants"]["logEventTypes"];
    let start_job = types["URL_REQUEST_START_JOB"].as_i64().expect("net log event types");
    let requests = net["events"]
        .as_array()
        .expect("net log events")
        .iter()
        .filter(|e| e["type"].as_i64() == Some(start_job))
        .filter(|e| e["params"]["network_isolation_key"].as_str().is_some_and(|k| k.contains("file://")))
        .filter_map(|e| e["params"]["url"].as_str().map(str::to_string))
        .filter(|u| !u.starts_with("file:") && !u.starts_with("data:"))
        .collect();
    let _ = std::fs::remove_dir_all(&profile);
    Rendered { png, console, requests, seconds }
}

/// The fraction of pixels of a PNG that are not white.
pub(crate) fn ink_fraction(png_path: &Path) -> f64 {
    let file = std::io::BufReader::new(std::fs::File::open(png_path).expect("screenshot"));
    let mut reader = png::Decoder::new(file).read_info().expect("decode screenshot");
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    let channels = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("screenshot colour type {other:?}"),
    };
    let pixels = buf.chunks(channels);
    let total = pixels.len();
    let ink = buf.chunks(channels).filter(|p| p[..3].iter().any(|&c| c < 245)).count();
    ink as f64 / total as f64
}

#[test]
fn report_of_an_exercise_run_is_self_contained_and_renders_in_chromium() {
    let dir = scratch("report");
    let retake = dir.join("attempt-2");
    let parent = dir.join("attempt-1");
    let scenario = asset("scenarios/escort_propulsion_failure_10kn.toml");
    let started = Instant::now();
    let o = run(&["run", scenario.to_str().unwrap(), "--headless", "--out", retake.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let run_s = started.elapsed().as_secs_f64();
    let summary = json(&retake.join("summary.json"));

    // The parent attempt: a second folder with its own assessment (its time series is not read).
    std::fs::create_dir_all(&parent).unwrap();
    let parent_assessment = assessment(criteria(&summary, 1.1), 50.0, false, serde_json::Value::Null);
    std::fs::write(parent.join("assessment.json"), parent_assessment.to_string()).unwrap();
    let branch = serde_json::json!({"run": "attempt-1", "step": 20615});
    std::fs::write(retake.join("assessment.json"), assessment(criteria(&summary, 1.0), 62.5, false, branch).to_string()).unwrap();

    let started = Instant::now();
    let o = run(&["report", retake.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let report_s = started.elapsed().as_secs_f64();
    let page = retake.join("report.html");
    assert!(text(&o).contains("report.html"), "{}", text(&o));
    let html = std::fs::read_to_string(&page).unwrap();
    for id in ["arrest_time", "max_tension", "max_heel", "steering_force", "lookout"] {
        assert!(html.contains(id), "criterion {id} missing");
    }
    for expected in ["FAIL", "Score 62.5", "A. Smith", "2026-12-17 07:00 UTC", "not validated by an instructor", "STCW", "Retake", "+12.5"]
    {
        assert!(html.contains(expected), "{expected:?} missing");
    }
    assert!(html.contains("Capt. &lt;b&gt;Jones&lt;/b&gt;") && html.contains("&lt;ok&gt;"), "the override's remark and author, escaped");
    assert!(html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"), "the description, escaped");
    assert!(!html.contains("<script") && !html.contains("<b>Jones"), "nothing from a file is left as markup");
    for (what, needle) in [("link", "<link"), ("img", "<img"), ("iframe", "<iframe"), ("@import", "@import"), ("url(", "url(")] {
        assert!(!html.contains(needle), "the report has a {what}");
    }
    for value in link_attributes(&html) {
        let v = value.to_ascii_lowercase();
        assert!(!(v.starts_with("http:") || v.starts_with("https:") || v.starts_with("//")), "external reference {value}");
    }
    assert!(!html.contains("http://") && !html.contains("https://"), "a URL in the report");
    for chart in ["Track", "Line tension", "Tug heel", "Steering and braking force", "tanker_speed_kn", "event timeline"] {
        assert!(html.contains(chart), "chart {chart:?} missing");
    }
    let size = html.len();
    assert!(size < 400_000, "report of {size} bytes");

    let shot = render(&page, &dir, (1280, 2000));
    let ink = ink_fraction(&shot.png);
    eprintln!(
        "report: run {run_s:.1} s, report {report_s:.2} s, {size} bytes; chromium {:.1} s, {:.1} % of the screenshot drawn",
        shot.seconds,
        100.0 * ink
    );
    assert!(ink > 0.02, "screenshot nearly blank ({:.2} % drawn)", 100.0 * ink);
    assert!(shot.console.is_empty(), "console messages: {:?}", shot.console);
    assert!(shot.requests.is_empty(), "network requests: {:?}", shot.requests);

    // The checks themselves see a page that loads from outside and logs to the console.
    let bad = dir.join("bad.html");
    std::fs::write(
        &bad,
        r#"<!DOCTYPE html><html><body><img src="https://example.invalid/x.png"><script>console.error("boom")</script></body></html>"#,
    )
    .unwrap();
    let seen = render(&bad, &dir, (400, 300));
    assert!(seen.requests.iter().any(|u| u.contains("example.invalid")), "the request check sees nothing: {:?}", seen.requests);
    assert!(seen.console.iter().any(|l| l.contains("boom")), "the console check sees nothing");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A run folder written by hand: `rows` rows at `dt` of a tanker, a tug and a line.
fn synthetic_run(dir: &Path, rows: usize, dt: f64) {
    std::fs::create_dir_all(dir).unwrap();
    let mut csv = String::from(
        "t_s,tanker_x_m,tanker_y_m,tanker_psi_deg,tanker_speed_kn,tug_x_m,tug_y_m,tug_psi_deg,tug_phi_deg,tug_beyond_deck_edge,towline_tension_max_t,towline_steering_N,towline_braking_N\n",
    );
    for i in 0..rows {
        let t = i as f64 * dt;
        let x = 2.0 * t;
        // Fast oscillations in the channels, a smooth track.
        let w = (t * 0.7).sin();
        let east = 40.0 * (t * 0.01).sin();
        let _ = writeln!(
            csv,
            "{t},{x},{},{},{},{},{east},{},{},0,{},{},{}",
            0.01 * t,
            0.002 * t,
            10.0 - t / 720.0,
            x - 200.0,
            30.0 * w,
            8.0 * w,
            50.0 + 20.0 * w,
            3e5 * w,
            2e5
        );
    }
    std::fs::write(dir.join("timeseries.csv"), csv).unwrap();
}

fn small_assessment(branch_of: serde_json::Value) -> String {
    let c = criterion(
        "max_heel",
        "Largest tug heel",
        Some("tug_phi_deg"),
        8.0,
        15.0,
        "at_most",
        "deg",
        true,
        true,
        None,
        serde_json::Value::Null,
    );
    assessment(vec![c], 100.0, true, branch_of).to_string()
}

#[test]
fn report_of_two_hours_at_10_hz_is_small_and_a_missing_parent_is_said() {
    let dir = scratch("report-long");
    let long = dir.join("long");
    synthetic_run(&long, 72_000, 0.1);
    std::fs::write(long.join("assessment.json"), small_assessment(serde_json::json!({"run": "no-such-attempt", "step": 10}))).unwrap();
    let o = run(&["report", long.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let html = std::fs::read_to_string(long.join("report.html")).unwrap();
    assert!(html.contains("was not found"), "missing parent not said");
    assert!(html.contains("Arrows instead of outlines"), "no run.json: heading arrows, said");
    let size = html.len();
    eprintln!("two hours at 10 Hz: report of {size} bytes");
    assert!(size < 300_000, "report of {size} bytes for a two-hour run");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_bad_input_names_the_file() {
    let dir = scratch("report-bad");
    let d = dir.join("run");
    synthetic_run(&d, 10, 1.0);
    let o = run(&["report", d.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(text(&o).contains("assessment.json"), "{}", text(&o));

    std::fs::write(d.join("assessment.json"), "{\"format\": \"tugsim-assessment-1\"").unwrap();
    let o = run(&["report", d.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(text(&o).contains("assessment.json: not a valid assessment"), "{}", text(&o));

    std::fs::write(d.join("assessment.json"), small_assessment(serde_json::Value::Null)).unwrap();
    let mut csv = std::fs::read_to_string(d.join("timeseries.csv")).unwrap();
    csv.push_str("11,1,2\n");
    std::fs::write(d.join("timeseries.csv"), csv).unwrap();
    let o = run(&["report", d.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(text(&o).contains("timeseries.csv:12: 3 fields, the header has 13"), "{}", text(&o));
    assert!(!text(&o).contains("panicked"));

    std::fs::remove_file(d.join("timeseries.csv")).unwrap();
    let o = run(&["report", d.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(text(&o).contains("timeseries.csv: missing"), "{}", text(&o));
    let _ = std::fs::remove_dir_all(&dir);
}
