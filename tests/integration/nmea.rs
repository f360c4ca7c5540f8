//! NMEA 0183 output (`--nmea`): every sentence parsed by an independent parser (pynmea2, Debian
//! `python3-nmea2`) and checked against the run's CSV at the same simulated time; gpsd (Debian
//! `gpsd`, reading a loopback UDP source) reporting the tug's position, speed and course; the
//! replay sending the same bytes; the trainer's physics thread sending in simulated time; no
//! socket without the flag (strace); bad destinations and origins refused.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream, UdpSocket};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use tugsim::nmea::projection::FlatEarth;

use crate::support;

const EPOCH: &str = "2026-06-01T12:00:00Z";
/// Unix time of `EPOCH`.
const EPOCH_S: f64 = 1_780_315_200.0;
const ORIGIN: (f64, f64) = (-33.03, -71.63);

/// The escort stand-by scenario, shortened to `duration_s`, rows every 0.5 s, the ship heading
/// 35° (a course off the 0/360 wrap), the origin off Valparaíso (south and west).
fn scenario(dir: &Path, duration_s: f64) -> PathBuf {
    let text = std::fs::read_to_string(support::asset("scenarios/escort_standby_10kn.toml")).unwrap();
    let text = text
        .replace("../vessels/", "@VESSELS@/")
        .replace("../towlines/", "@VESSELS@/../towlines/")
        .replace("duration_s = 3600.0", &format!("duration_s = {duration_s:.1}"))
        .replace(
            "output_interval_s = 1.0",
            &format!("output_interval_s = 0.5\norigin_lat_deg = {}\norigin_lon_deg = {}", ORIGIN.0, ORIGIN.1),
        )
        .replace("heading_deg = 0.0", "heading_deg = 35.0");
    assert!(text.contains("origin_lat_deg") && text.contains("heading_deg = 35.0"), "the shipped scenario changed");
    support::write_scenario(dir, "nmea_standby.toml", &text)
}

/// A loopback UDP receiver collecting datagrams on a thread until dropped.
struct Receiver {
    port: u16,
    got: Arc<Mutex<Vec<String>>>,
}

impl Receiver {
    fn new() -> Self {
        let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
        socket.set_read_timeout(Some(Duration::from_millis(100))).unwrap();
        let port = socket.local_addr().unwrap().port();
        let got = Arc::new(Mutex::new(Vec::new()));
        let sink = Arc::clone(&got);
        std::thread::spawn(move || {
            let mut buf = [0u8; 2048];
            // Ends when the test's process does (or after a minute with nothing).
            let mut idle = Instant::now();
            while idle.elapsed() < Duration::from_secs(60) {
                if let Ok(n) = socket.recv(&mut buf) {
                    sink.lock().unwrap().push(String::from_utf8_lossy(&buf[..n]).into_owned());
                    idle = Instant::now();
                }
            }
        });
        Self { port, got }
    }

    fn url(&self) -> String {
        format!("udp://127.0.0.1:{}", self.port)
    }

    /// The datagrams, once `n` of them came or nothing more came for a second.
    fn take(&self, n: usize) -> Vec<String> {
        let mut last = (0, Instant::now());
        loop {
            let len = self.got.lock().unwrap().len();
            if len != last.0 {
                last = (len, Instant::now());
            }
            if len >= n || last.1.elapsed() > Duration::from_secs(1) {
                return self.got.lock().unwrap().clone();
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

/// The run's CSV: column name → values, one per row.
fn csv(path: &Path) -> BTreeMap<String, Vec<f64>> {
    let mut r = csv::Reader::from_path(path).unwrap();
    let names: Vec<String> = r.headers().unwrap().iter().map(str::to_string).collect();
    let mut cols: BTreeMap<String, Vec<f64>> = names.iter().map(|n| (n.clone(), Vec::new())).collect();
    for row in r.records() {
        for (n, v) in names.iter().zip(row.unwrap().iter()) {
            cols.get_mut(n).unwrap().push(v.parse().unwrap());
        }
    }
    cols
}

/// The CSV row at simulated time `t`.
fn row_at(cols: &BTreeMap<String, Vec<f64>>, t: f64) -> usize {
    cols["t_s"].iter().position(|x| (x - t).abs() < 1e-6).unwrap_or_else(|| panic!("no CSV row at t = {t}"))
}

/// Angle difference folded into [0, 180].
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

fn python() -> &'static str {
    if Path::new("/usr/bin/python3").exists() { "/usr/bin/python3" } else { "python3" }
}

/// Every sentence through pynmea2 with its checksum checked; one JSON object per sentence.
const PARSE: &str = r#"
import sys, json, datetime
try:
    import pynmea2
except ImportError:
    sys.exit("pynmea2 is missing: install Debian's python3-nmea2 (scripts/deps.sh does)")
for line in sys.stdin.read().splitlines():
    m = pynmea2.parse(line, check=True)
    o = {"talker": m.talker, "sentence": m.sentence_type, "data": m.data}
    for f in m.fields:
        o[f[1]] = str(getattr(m, f[1]))
    if hasattr(m, "latitude"):
        o["lat"], o["lon"] = m.latitude, m.longitude
    if m.sentence_type == "RMC":
        o["unix"] = m.datetime.replace(tzinfo=datetime.timezone.utc).timestamp()
    print(json.dumps(o))
"#;

fn pynmea2(sentences: &[String]) -> Vec<serde_json::Value> {
    let mut child = Command::new(python())
        .args(["-c", PARSE])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start python3 ({e}): install Debian's python3 and python3-nmea2 (scripts/deps.sh)"));
    child.stdin.take().unwrap().write_all(sentences.concat().as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "pynmea2 refused a sentence: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap().lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    match &v[key] {
        serde_json::Value::Number(n) => n.as_f64().unwrap(),
        serde_json::Value::String(s) => s.parse().unwrap_or_else(|_| panic!("{key} = {s:?} in {v}")),
        other => panic!("{key} = {other} in {v}"),
    }
}

/// Checks one vessel's parsed stream against the CSV: every group at its row's time, every
/// field within half its resolution. Returns the number of groups.
fn check_stream(parsed: &[serde_json::Value], cols: &BTreeMap<String, Vec<f64>>, vessel: &str, talkers: (&str, &str)) -> usize {
    let p = FlatEarth::new(ORIGIN.0, ORIGIN.1);
    let c = |name: &str, i: usize| cols.get(&format!("{vessel}_{name}")).unwrap_or_else(|| panic!("no column {vessel}_{name}"))[i];
    let (mut row, mut groups) = (None, 0);
    let tension_col = if vessel == "tug" { "towline_tension_B_N" } else { "towline_tension_A_N" };
    for m in parsed {
        let kind = m["sentence"].as_str().unwrap();
        let talker = m["talker"].as_str().unwrap();
        let expected = if ["RMC", "GGA", "VTG"].contains(&kind) { talkers.0 } else { talkers.1 };
        assert_eq!(talker, expected, "{m}");
        if kind == "RMC" {
            let t = num(m, "unix") - EPOCH_S;
            row = Some(row_at(cols, (t * 100.0).round() / 100.0));
            groups += 1;
        }
        let i = row.expect("an RMC first");
        let close = |what: &str, got: f64, want: f64, tol: f64| {
            assert!((got - want).abs() <= tol, "{vessel} {kind} {what} at t = {}: {got} vs CSV {want}", cols["t_s"][i]);
        };
        match kind {
            "RMC" | "GGA" => {
                let (n, e) = p.to_local(num(m, "lat"), num(m, "lon"));
                // 0.00001′ of latitude is 1.85 cm: half of it, and a little for the printing.
                close("north [m]", n, c("x_m", i), 0.0095);
                close("east [m]", e, c("y_m", i), 0.0095);
                if kind == "RMC" {
                    assert_eq!(m["status"], "A");
                    close("SOG [kn]", num(m, "spd_over_grnd"), c("speed_kn", i), 0.05 + 1e-6);
                    let cog = c("psi_deg", i) - c("drift_deg", i);
                    assert!(angle_diff(num(m, "true_course"), cog) <= 0.05 + 1e-4, "{vessel} COG {m} vs {cog}");
                } else {
                    assert_eq!(m["gps_qual"], "8", "simulation mode: {m}");
                }
            }
            "VTG" => {
                close("SOG [kn]", num(m, "spd_over_grnd_kts"), c("speed_kn", i), 0.05 + 1e-6);
                close("SOG [km/h]", num(m, "spd_over_grnd_kmph"), c("speed_kn", i) * 1.852, 0.05 + 1e-6);
                assert!(angle_diff(num(m, "true_track"), c("psi_deg", i) - c("drift_deg", i)) <= 0.05 + 1e-4, "{m}");
            }
            "HDT" => assert!(angle_diff(num(m, "heading"), c("psi_deg", i)) <= 0.05 + 1e-4, "{m}"),
            "ROT" => close("rate of turn [deg/min]", num(m, "rate_of_turn"), 60.0 * c("r_deg_s", i), 0.05 + 1e-4),
            "RSA" => {
                if vessel == "tug" {
                    assert!(angle_diff(num(m, "rsa_starboard"), c("stbd_azimuth_deg", i)) <= 0.05 + 1e-4, "{m}");
                    assert!(angle_diff(num(m, "rsa_port"), c("port_azimuth_deg", i)) <= 0.05 + 1e-4, "{m}");
                } else {
                    close("rudder", num(m, "rsa_starboard"), c("rudder_deg", i), 0.05 + 1e-4);
                    assert_eq!(m["rsa_port"], "None", "a single rudder: {m}");
                }
            }
            "RPM" => {
                let column = match (vessel, m["source"].as_str().unwrap(), num(m, "engine_no") as u8) {
                    ("tug", "S", 1) => "stbd_prop_rpm",
                    ("tug", "S", 2) => "port_prop_rpm",
                    ("tug", "E", 1) => "stbd_engine_rpm",
                    ("tug", "E", 2) => "port_engine_rpm",
                    ("tanker", "S", 0) => "prop_rpm",
                    _ => panic!("unexpected {m}"),
                };
                close(column, num(m, "speed"), c(column, i), 0.05 + 1e-3);
            }
            "XDR" => {
                let d: Vec<String> = m["data"].as_array().unwrap().iter().map(|x| x.as_str().unwrap().to_string()).collect();
                assert_eq!(d.len(), 8, "{m}");
                assert_eq!((d[0].as_str(), d[2].as_str(), d[3].as_str()), ("N", "N", "TOWLINE"), "{m}");
                close("tension [N]", d[1].parse().unwrap(), cols[tension_col][i], 0.5 + 1e-3);
                assert_eq!((d[4].as_str(), d[6].as_str(), d[7].as_str()), ("A", "D", "ROLL"), "{m}");
                close("heel [deg]", d[5].parse().unwrap(), c("phi_deg", i), 0.05 + 1e-4);
            }
            other => panic!("unexpected sentence {other}: {m}"),
        }
    }
    groups
}

#[test]
fn every_sentence_parses_with_pynmea2_and_agrees_with_the_csv() {
    let dir = support::scratch("nmea-parse");
    // 4 s: 9 groups, a burst that fits a loopback socket's default receive buffer (~250
    // datagrams; UDP drops what a receiver has no room for, and this run sends as fast as it
    // computes).
    let sc = scenario(&dir, 4.0);
    let (tug, ship) = (Receiver::new(), Receiver::new());
    let out = dir.join("run");
    let o = support::run(&[
        "run",
        sc.to_str().unwrap(),
        "--headless",
        "--out",
        out.to_str().unwrap(),
        "--nmea",
        &tug.url(),
        "--nmea-ship",
        &ship.url(),
        "--nmea-epoch",
        EPOCH,
    ]);
    assert!(o.status.success(), "{}", support::text(&o));
    assert!(support::text(&o).contains("NMEA 0183 output: tug to udp://127.0.0.1:"), "{}", support::text(&o));
    // 9 groups (0, 0.5, …, 4 s at the default 2 Hz): the tug's of 11 sentences
    // (RMC GGA VTG HDT ROT RSA 4×RPM XDR), the ship's of 8 (RMC GGA VTG HDT ROT RSA RPM XDR).
    let (tug_s, ship_s) = (tug.take(9 * 11), ship.take(9 * 8));
    assert!(tug_s.iter().chain(&ship_s).all(|s| s.starts_with('$') && s.ends_with("\r\n") && s.len() <= 82), "{tug_s:?}");
    let cols = csv(&out.join("timeseries.csv"));
    let groups = check_stream(&pynmea2(&tug_s), &cols, "tug", ("GP", "II"));
    assert_eq!((groups, tug_s.len()), (9, 9 * 11), "the tug's groups");
    let groups = check_stream(&pynmea2(&ship_s), &cols, "tanker", ("GN", "IN"));
    assert_eq!((groups, ship_s.len()), (9, 9 * 8), "the ship's groups");
    // The outputs are those of a run without NMEA, byte for byte.
    let plain = dir.join("plain");
    let o = support::run(&["run", sc.to_str().unwrap(), "--headless", "--out", plain.to_str().unwrap()]);
    assert!(o.status.success(), "{}", support::text(&o));
    for file in ["timeseries.csv", "events.log", "summary.json"] {
        assert!(std::fs::read(out.join(file)).unwrap() == std::fs::read(plain.join(file)).unwrap(), "{file} differs with --nmea");
    }
    // The tug moves: its position is not the origin's and changes from group to group.
    let lats: Vec<&String> = tug_s.iter().filter(|s| s.starts_with("$GPRMC")).collect();
    assert!(lats.windows(2).all(|w| w[0] != w[1]));

    // The replay of the folder sends the same bytes (the same epoch given).
    let again = Receiver::new();
    let o = support::run(&[
        "replay",
        out.to_str().unwrap(),
        "--out",
        dir.join("replay").to_str().unwrap(),
        "--nmea",
        &again.url(),
        "--nmea-epoch",
        EPOCH,
    ]);
    assert!(o.status.success(), "{}", support::text(&o));
    assert_eq!(again.take(tug_s.len()), tug_s, "the replay's sentences");

    // At 10 Hz, paced: ten groups a second of simulated and of wall time.
    let short = support::write_scenario(
        &dir,
        "one_second.toml",
        &std::fs::read_to_string(&sc).unwrap().replace("duration_s = 4.0", "duration_s = 1.0"),
    );
    let fast = Receiver::new();
    let t0 = Instant::now();
    let o = support::run(&[
        "run",
        short.to_str().unwrap(),
        "--headless",
        "--out",
        dir.join("fast").to_str().unwrap(),
        "--nmea",
        &fast.url(),
        "--nmea-rate-hz",
        "10",
        "--nmea-realtime",
        "--nmea-epoch",
        EPOCH,
    ]);
    assert!(o.status.success(), "{}", support::text(&o));
    assert!(t0.elapsed() >= Duration::from_secs(1), "1 s of simulated time took {:?} paced", t0.elapsed());
    let rmc: Vec<String> = fast.take(11 * 11).into_iter().filter(|s| s.starts_with("$GPRMC")).map(|s| s[7..16].to_string()).collect();
    let expected: Vec<String> = (0..=10).map(|k| format!("1200{:02}.{:02}", k / 10, (k % 10) * 10)).collect();
    assert_eq!(rmc, expected);
}

/// Kills and reaps a child process on every path out of the test.
struct Reaped(Child);

impl Drop for Reaped {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

fn free_udp_port() -> u16 {
    UdpSocket::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

fn which(tool: &str) -> bool {
    ["/usr/sbin", "/usr/bin", "/sbin", "/bin", "/usr/local/bin", "/usr/local/sbin"].iter().any(|d| Path::new(d).join(tool).exists())
}

#[test]
fn gpsd_reports_the_tugs_position_speed_and_course() {
    assert!(
        which("gpsd") && which("gpspipe"),
        "gpsd and gpspipe are needed for this test: install Debian's gpsd and gpsd-clients (scripts/deps.sh does)"
    );
    let dir = support::scratch("nmea-gpsd");
    let sc = scenario(&dir, 4.0);
    let (source, control) = (free_udp_port(), free_port());
    let gpsd = Command::new("gpsd")
        .args(["-N", "-n", "-S", &control.to_string(), &format!("udp://127.0.0.1:{source}")])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start gpsd");
    let _gpsd = Reaped(gpsd);
    // gpsd listens once its clients' port accepts a connection.
    let t0 = Instant::now();
    while TcpStream::connect(("127.0.0.1", control)).is_err() {
        assert!(t0.elapsed() < Duration::from_secs(10), "gpsd did not start listening on 127.0.0.1:{control}");
        std::thread::sleep(Duration::from_millis(50));
    }
    let mut pipe = Command::new("gpspipe")
        .args(["-w", &format!("127.0.0.1:{control}")])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("start gpspipe");
    let stdout = pipe.stdout.take().unwrap();
    let _pipe = Reaped(pipe);
    let lines = Arc::new(Mutex::new(Vec::<String>::new()));
    let sink = Arc::clone(&lines);
    std::thread::spawn(move || {
        for l in BufReader::new(stdout).lines().map_while(Result::ok) {
            sink.lock().unwrap().push(l);
        }
    });
    // gpsd has opened the UDP source once it lists it.
    while !lines.lock().unwrap().iter().any(|l| l.contains("\"class\":\"DEVICES\"") && l.contains(&source.to_string())) {
        assert!(t0.elapsed() < Duration::from_secs(10), "gpsd did not list its UDP source: {:?}", lines.lock().unwrap());
        std::thread::sleep(Duration::from_millis(50));
    }
    let out = dir.join("run");
    let o = support::run(&[
        "run",
        sc.to_str().unwrap(),
        "--headless",
        "--out",
        out.to_str().unwrap(),
        "--nmea",
        &format!("udp://127.0.0.1:{source}"),
        "--nmea-realtime",
        "--nmea-epoch",
        EPOCH,
    ]);
    assert!(o.status.success(), "{}", support::text(&o));
    std::thread::sleep(Duration::from_millis(700));
    let cols = csv(&out.join("timeseries.csv"));
    let p = FlatEarth::new(ORIGIN.0, ORIGIN.1);
    let mut times = std::collections::BTreeSet::new();
    for l in lines.lock().unwrap().iter() {
        let v: serde_json::Value = serde_json::from_str(l).unwrap();
        if v["class"] != "TPV" || v.get("lat").is_none() {
            continue;
        }
        let time: jiff::Timestamp = v["time"].as_str().unwrap().parse().unwrap();
        let t = (time.as_millisecond() as f64 / 1000.0 - EPOCH_S).abs();
        let i = row_at(&cols, (t * 100.0).round() / 100.0);
        let c = |name: &str| cols[&format!("tug_{name}")][i];
        let (n, e) = p.to_local(num(&v, "lat"), num(&v, "lon"));
        // Half of 0.00001′, and gpsd's nine decimals of a degree.
        assert!(
            (n - c("x_m")).abs() < 0.0095 + 1e-4 && (e - c("y_m")).abs() < 0.0095 + 1e-4,
            "{l}: ({n}, {e}) vs CSV ({}, {})",
            c("x_m"),
            c("y_m")
        );
        // gpsd gives m/s to 0.001 from the 0.1 kn of the sentence.
        let speed_kn = num(&v, "speed") / (1852.0 / 3600.0);
        assert!((speed_kn - c("speed_kn")).abs() <= 0.05 + 0.002, "{l}: {speed_kn} kn vs CSV {}", c("speed_kn"));
        let cog = c("psi_deg") - c("drift_deg");
        assert!(angle_diff(num(&v, "track"), cog) <= 0.05 + 1e-3, "{l}: track vs CSV {cog}");
        assert!(v["mode"].as_i64().unwrap() >= 2, "{l}");
        times.insert((t * 100.0).round() as i64);
    }
    // 4 s at 2 Hz: 9 fixes; allow gpsd to have joined a little late.
    assert!(times.len() >= 6, "gpsd reported {} fixes: {:?}", times.len(), lines.lock().unwrap());
}

#[test]
fn the_trainer_sends_from_its_physics_thread_in_simulated_time() {
    use tugsim::trainer::{Pacing, PhysicsConfig, PhysicsHandle};
    let dir = support::scratch("nmea-trainer");
    let sc = scenario(&dir, 60.0);
    let rx = Receiver::new();
    let mut config = PhysicsConfig { pacing: Pacing::Manual, ..PhysicsConfig::new(&sc, dir.join("run")) };
    config.telemetry.nmea = tugsim::nmea::NmeaArgs {
        nmea: Some(tugsim::nmea::sink::parse_target(&rx.url()).unwrap()),
        nmea_epoch: Some(EPOCH_S as i64),
        ..Default::default()
    };
    let handle = PhysicsHandle::spawn(config).unwrap();
    // 2 s of 0.02 s steps: groups at 0, 0.5, 1, 1.5 and 2 s.
    handle.advance(100);
    assert!(handle.sync(Duration::from_secs(120)));
    let got = rx.take(5 * 11);
    let times: Vec<&str> = got.iter().filter(|s| s.starts_with("$GPRMC")).map(|s| &s[7..16]).collect();
    assert_eq!(times, ["120000.00", "120000.50", "120001.00", "120001.50", "120002.00"], "{got:?}");
    handle.shutdown().unwrap();

    // Without --nmea-epoch the UTC is the wall clock's, and a reset does not take it back.
    let rx = Receiver::new();
    let mut config = PhysicsConfig { pacing: Pacing::Manual, ..PhysicsConfig::new(&sc, dir.join("run2")) };
    config.telemetry.nmea =
        tugsim::nmea::NmeaArgs { nmea: Some(tugsim::nmea::sink::parse_target(&rx.url()).unwrap()), ..Default::default() };
    let before = jiff::Timestamp::now().as_second();
    let handle = PhysicsHandle::spawn(config).unwrap();
    handle.advance(100);
    assert!(handle.sync(Duration::from_secs(120)));
    handle.reset();
    handle.advance(50);
    assert!(handle.sync(Duration::from_secs(120)));
    let got = rx.take(8 * 11);
    let stamps: Vec<f64> = got
        .iter()
        .filter(|s| s.starts_with("$GPRMC"))
        .map(|s| {
            let f: Vec<&str> = s.split(',').collect();
            let (t, d) = (f[1], f[9]);
            let text = format!("20{}-{}-{}T{}:{}:{}Z", &d[4..6], &d[2..4], &d[0..2], &t[0..2], &t[2..4], &t[4..]);
            text.parse::<jiff::Timestamp>().unwrap().as_millisecond() as f64 / 1000.0
        })
        .collect();
    assert_eq!(stamps.len(), 8, "5 groups, the reset's step 0, 0.5 and 1 s: {got:?}");
    assert!(stamps.windows(2).all(|w| w[1] > w[0]), "the UTC goes back: {stamps:?}");
    assert!(stamps[0] >= before as f64 && stamps[0] <= before as f64 + 60.0, "{stamps:?} vs the wall clock {before}");
    handle.shutdown().unwrap();
}

/// `strace -f -e trace=socket` over a run: the system calls that made sockets.
fn sockets_made(args: &[&str]) -> Vec<String> {
    assert!(which("strace"), "strace is needed for this test: install Debian's strace (scripts/deps.sh does)");
    let dir = support::scratch(&format!("nmea-strace-{}", args.len()));
    let log = dir.join("strace.log");
    let o = Command::new("strace")
        .args(["-f", "-qq", "-e", "trace=socket", "-o", log.to_str().unwrap(), env!("CARGO_BIN_EXE_tugsim")])
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", support::text(&o));
    std::fs::read_to_string(&log).unwrap().lines().filter(|l| l.contains("socket(")).map(str::to_string).collect()
}

#[test]
fn no_socket_is_made_without_nmea() {
    let dir = support::scratch("nmea-nosocket");
    let sc = scenario(&dir, 2.0);
    let out = dir.join("run");
    let base = ["run", sc.to_str().unwrap(), "--headless", "--out", out.to_str().unwrap()];
    let without = sockets_made(&base);
    let inet: Vec<&String> = without.iter().filter(|l| l.contains("AF_INET")).collect();
    assert!(inet.is_empty(), "a run without --nmea made network sockets: {inet:?}");
    // The check sees the socket when there is one.
    let rx = Receiver::new();
    let url = rx.url();
    let with = sockets_made(&[&base[..], &["--nmea", &url]].concat());
    assert_eq!(with.iter().filter(|l| l.contains("socket(AF_INET, SOCK_DGRAM")).count(), 1, "{with:?}");
}

#[test]
fn bad_destinations_and_options_are_refused() {
    let dir = support::scratch("nmea-bad");
    let sc = scenario(&dir, 1.0);
    let sc = sc.to_str().unwrap();
    for (args, says) in [
        (vec!["--nmea", "tcp://127.0.0.1:10110"], "only udp://"),
        (vec!["--nmea", "udp://127.0.0.1"], "no port"),
        (vec!["--nmea", "udp://:0"], "port 0"),
        (vec!["--nmea", "10110", "--nmea-rate-hz", "20"], "expected a rate in [1, 10] Hz"),
        (vec!["--nmea", "10110", "--nmea-epoch", "noon"], "expected a UTC time"),
        (vec!["--nmea-realtime"], "go with --nmea or --nmea-ship"),
    ] {
        let o = support::run(&[&["run", sc, "--headless", "--out", dir.join("x").to_str().unwrap()], &args[..]].concat());
        assert!(!o.status.success(), "{args:?} accepted");
        assert!(support::text(&o).contains(says), "{args:?}: {}", support::text(&o));
    }
    let o = support::run(&[
        "run",
        support::asset("scenarios/kvlcc2_roll_decay.toml").to_str().unwrap(),
        "--headless",
        "--out",
        dir.join("y").to_str().unwrap(),
        "--nmea",
        "10110",
    ]);
    assert!(!o.status.success() && support::text(&o).contains("has no tug"), "{}", support::text(&o));
}

#[test]
fn the_origin_is_checked_where_it_is_written() {
    let dir = support::scratch("nmea-origin");
    let good = scenario(&dir, 1.0);
    let text = std::fs::read_to_string(&good).unwrap();
    for (from, to, key, says) in [
        ("origin_lat_deg = -33.03", "origin_lat_deg = 95.0", "origin_lat_deg", "must be in [-89, 89]"),
        ("origin_lon_deg = -71.63", "origin_lon_deg = -181.0", "origin_lon_deg", "must be in [-180, 180]"),
        ("origin_lon_deg = -71.63\n", "", "origin_lat_deg", "both or neither"),
        ("origin_lat_deg = -33.03", "origin_lat_deg = \"south\"", "origin_lat_deg", "a number"),
    ] {
        let bad_text = text.replace(from, to);
        let bad = dir.join("bad.toml");
        std::fs::write(&bad, &bad_text).unwrap();
        let o = support::run(&["check", bad.to_str().unwrap()]);
        let t = support::text(&o);
        assert!(!o.status.success() && t.contains(says), "{to:?}: {t}");
        // Located at the field: file:line:column.
        let line = bad_text.lines().position(|l| l.starts_with(key)).unwrap() + 1;
        assert!(t.contains(&format!("{}:{line}:", bad.display())) && t.contains(key), "{to:?}: line {line}: {t}");
    }
    let o = support::run(&["check", good.to_str().unwrap()]);
    assert!(o.status.success(), "{}", support::text(&o));
}
