//! # Telemetry: logging a run to Rerun
//!
//! The caller fills a [`TelemetryFrame`] from the simulation once per output interval
//! (typically 1–10 Hz) and hands it to [`Telemetry::log`]. The frame is plain data, so this
//! module knows nothing about the physics crate. Two sinks are supported, alone or together:
//!
//! * [`Sink::File`]: an `.rrd` recording, to open later with `rerun FILE.rrd`;
//! * [`Sink::Viewer`]: a live Rerun viewer (an already running one, or one spawned from `PATH`).
//!
//! ## What is logged where
//!
//! | entity | archetype | when |
//! |---|---|---|
//! | `world` | `ViewCoordinates::FRD` (x north, y east, z down) | static |
//! | `world/<vessel>` | `Transform3D` (body to NED) + static `Boxes3D` hull block | every frame |
//! | `world/<vessel>/deck` | `LineStrips3D` deck outline with a pointed bow, so the heading shows | static |
//! | `world/<line>` | `LineStrips3D`, coloured by the fraction of the minimum breaking load | every frame |
//! | `world/forces/<path>` | `Arrows3D`, [`ARROW_M_PER_TONNE_FORCE`] metres per tonne-force; static colour | every frame |
//! | `<scalar path>` | `Scalars`, with a static `SeriesLines` name and unit | every frame |
//! | `events` | `TextLog` (level `WARN`) | [`Telemetry::log_event`] |
//! | `legend` | `TextDocument` (markdown): force scale, colour code, frame | static |
//!
//! The hull block of a vessel has its origin at midship on the waterline: it spans from the
//! draught below the waterline up to `depth − draught` above it.
//!
//! Every row carries two timelines: `sim_time` (a duration, seconds of simulated time) and
//! `step` (a sequence, the physics step). Frames are buffered per entity and sent as columns
//! in batches (see [`Telemetry`]), each row with its own times, so nothing depends on Rerun's
//! per-thread "current time" and a [`Telemetry`] may move between threads. Events are logged
//! directly, with the time set on the calling thread just before.
//!
//! ## Cost
//!
//! Batching makes a frame of two vessels, a line, four arrows and seven scalars cost a few
//! microseconds of the caller's time (the integration test prints the figure), against about
//! a hundred with one `log` call per entity. Rerun's own threads then compress and write the
//! chunks.
//!
//! ## Finding a viewer
//!
//! `RecordingStream::connect_grpc` succeeds lazily even when nothing listens, so a live viewer
//! is detected first with a plain TCP connect to `127.0.0.1:9876` (the default viewer port),
//! which is the same test Rerun's own `spawn` uses. If nothing listens, the `rerun` executable
//! is looked up on `PATH`; when it is missing, [`Telemetry::start`] fails at once with
//! [`TelemetryError::NoViewer`], whose message says how to get a viewer. Otherwise a viewer is
//! spawned and given [`VIEWER_STARTUP_TIMEOUT`] to open its port.
//!
//! ## Analytics
//!
//! The SDK side never starts Rerun's analytics pipeline: `rerun` is built without its
//! `analytics` feature, and the analytics crate is only reachable from the account-login code
//! of the SDK, which file and local-viewer sinks never run. A viewer spawned by this module
//! gets `CI=1` in its environment, which turns the viewer's analytics off. A viewer the user
//! started is the user's: `rerun analytics disable` turns its analytics off for good.
//!
//! ## A viewer that does not keep up
//!
//! The live viewer's sink sits behind a bounded queue ([`crate::telemetry_viewer`]): the run
//! never waits for the viewer; what a slow or hung viewer does not take is dropped, counted and
//! reported at the end, and the final flush waits at most [`VIEWER_FLUSH_TIMEOUT`].
//! `TUGSIM_RERUN_ADDR=host:port` points at a viewer elsewhere than `127.0.0.1:9876`.
//!
//! Setting `RERUN=off` in the environment turns all logging into no-ops.

use std::collections::HashMap;
use std::fmt;
use std::net::{Ipv4Addr, SocketAddr, TcpStream};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use std::str::FromStr as _;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use rerun::sink::{FileSink, FileSinkError, GrpcSink, LogSink, SinkFlushError};

use crate::telemetry_viewer::ViewerSink;
use rerun::{EntityPath, RecordingStream, RecordingStreamBuilder, RecordingStreamError};

/// Length of a force arrow, in metres per tonne-force (1 tf = 9.806 65 kN).
pub const ARROW_M_PER_TONNE_FORCE: f64 = 1.0;

/// How long a spawned viewer may take to open its port before [`Telemetry::start`] gives up.
pub const VIEWER_STARTUP_TIMEOUT: Duration = Duration::from_secs(15);

/// How long [`Telemetry::finish`] waits for a live viewer to take the last data.
pub const VIEWER_FLUSH_TIMEOUT: Duration = crate::telemetry_viewer::FLUSH_LIMIT;

/// The environment variable that gives the viewer's address (`host:port`; default
/// `127.0.0.1:9876`, Rerun's).
pub const VIEWER_ADDR_VAR: &str = "TUGSIM_RERUN_ADDR";

/// The message of [`TelemetryError::NoViewer`]: what the user can do about it.
pub const NO_VIEWER_HINT: &str = "no Rerun viewer found: start one with `rerun`, or install the matching version with \
     `pip install rerun-sdk==0.36.3` (ships the `rerun` binary) or `cargo install rerun-cli --version 0.36.3 --locked`; \
     or record to a file with --record FILE.rrd and open it later with `rerun FILE.rrd`";

/// Newtons in one tonne-force.
const NEWTON_PER_TONNE_FORCE: f64 = 9_806.65;

/// How long the probe for a running viewer waits for the TCP handshake.
const VIEWER_PROBE_TIMEOUT: Duration = Duration::from_millis(300);

/// Hull colours, by order of first appearance of a vessel.
const VESSEL_COLOURS: [[u8; 3]; 4] = [[200, 70, 60], [245, 160, 30], [70, 140, 220], [150, 90, 200]];

/// One vessel at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct VesselFrame {
    /// Entity name under `world/`, e.g. `tanker` or `tug`.
    pub name: String,
    /// Position of midship on the waterline, NED, metres.
    pub position_ned_m: [f64; 3],
    /// Euler angles zyx: roll, pitch, yaw (radians); `R = Rz(yaw) Ry(pitch) Rx(roll)` maps body
    /// axes (x forward, y starboard, z down) to NED.
    pub euler_rad: [f64; 3],
    /// Length, metres.
    pub length_m: f64,
    /// Beam, metres.
    pub beam_m: f64,
    /// Moulded depth, metres.
    pub depth_m: f64,
    /// Draught, metres.
    pub draught_m: f64,
}

/// One towline (or other line) at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct LineFrame {
    /// Entity name under `world/`, e.g. `towline`.
    pub name: String,
    /// The solved line shape from end A to end B, NED, metres.
    pub points_ned_m: Vec<[f64; 3]>,
    /// Tension, tonnes-force.
    pub tension_t: f64,
    /// Tension as a fraction of the minimum breaking load.
    pub fraction_mbl: f64,
    /// Whether the line has parted.
    pub broken: bool,
}

/// One force arrow at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct ArrowFrame {
    /// Entity path under `world/forces/`, e.g. `tug/thrust/port` or `tanker/towline_force`.
    pub path: String,
    /// Point of application, NED, metres.
    pub origin_ned_m: [f64; 3],
    /// Force, NED, newtons.
    pub force_ned_n: [f64; 3],
}

/// Everything logged for one output interval.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TelemetryFrame {
    /// Simulated time, seconds.
    pub time_s: f64,
    /// Physics step index.
    pub step: u64,
    /// Vessels.
    pub vessels: Vec<VesselFrame>,
    /// Lines.
    pub lines: Vec<LineFrame>,
    /// Force arrows.
    pub arrows: Vec<ArrowFrame>,
    /// Scalar series: (entity path, value), e.g. `("towline/tension_t", 42.0)`. A trailing
    /// `_<unit>` in the last path segment (`_t`, `_kn`, `_deg`, `_m`, ...) names the unit.
    pub scalars: Vec<(String, f64)>,
}

/// Where the telemetry goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Sink {
    /// An `.rrd` recording at this path (created or truncated).
    File(PathBuf),
    /// A live Rerun viewer: a running one, else one spawned from `PATH`.
    Viewer,
}

/// What can go wrong while logging telemetry.
#[derive(Debug)]
#[non_exhaustive]
pub enum TelemetryError {
    /// No viewer listens and none could be started. The message says what to do.
    NoViewer {
        /// Why (nothing on `PATH`, the spawn failed, the viewer did not open its port).
        detail: String,
    },
    /// The application id is not a valid Rerun application id (e.g. empty).
    InvalidAppId {
        /// The id given.
        app_id: String,
        /// Why Rerun refused it.
        reason: String,
    },
    /// The `.rrd` file could not be created.
    CreateFile {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: FileSinkError,
    },
    /// The recording stream could not be created.
    Stream(RecordingStreamError),
    /// Rerun refused to log an entity.
    Log {
        /// The entity path.
        entity: String,
        /// The cause.
        source: RecordingStreamError,
    },
    /// Buffered data could not be turned into columns.
    Serialize {
        /// The entity path.
        entity: String,
        /// The cause.
        source: rerun::SerializationError,
    },
    /// The last data could not be flushed to the sinks.
    Flush(SinkFlushError),
}

impl fmt::Display for TelemetryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoViewer { detail } => write!(f, "{NO_VIEWER_HINT} ({detail})"),
            Self::InvalidAppId { app_id, reason } => write!(f, "invalid Rerun application id {app_id:?}: {reason}"),
            Self::CreateFile { path, source } => write!(f, "cannot create the Rerun recording {}: {source}", path.display()),
            Self::Stream(e) => write!(f, "cannot start the Rerun recording stream: {e}"),
            Self::Log { entity, source } => write!(f, "cannot log {entity} to Rerun: {source}"),
            Self::Serialize { entity, source } => write!(f, "cannot serialise {entity} for Rerun: {source}"),
            Self::Flush(e) => write!(f, "cannot flush the Rerun recording: {e}"),
        }
    }
}

impl std::error::Error for TelemetryError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::NoViewer { .. } | Self::InvalidAppId { .. } => None,
            Self::CreateFile { source, .. } => Some(source),
            Self::Stream(e) | Self::Log { source: e, .. } => Some(e),
            Self::Serialize { source, .. } => Some(source),
            Self::Flush(e) => Some(e),
        }
    }
}

/// A telemetry session: one Rerun recording fed to one or more sinks.
///
/// Frames are buffered per entity and sent as columns (`send_columns`), one chunk per entity
/// per batch: a batch goes out after [`BATCH_FRAMES`] frames, or once the oldest buffered frame
/// is older (in wall-clock time) than [`LIVE_FLUSH_INTERVAL`] with a viewer or
/// [`FILE_FLUSH_INTERVAL`] without one, and at [`Telemetry::finish`] (or on drop). This costs a
/// fraction of one `log` call per entity and keeps the `.rrd` made of a few large chunks.
pub struct Telemetry {
    rec: RecordingStream,
    /// Whether a viewer is among the sinks (bounds the final flush).
    live: bool,
    /// Messages the live viewer did not take in time (dropped, the run not slowed).
    viewer_dropped: Arc<AtomicU64>,
    flush_interval: Duration,
    /// Frames buffered since the last batch went out.
    pending: usize,
    /// When the first frame of the pending batch came in.
    pending_since: Instant,
    /// The step of the last frame, for events.
    last_step: u64,
    vessels: Vec<Track<VesselData>>,
    lines: Vec<Track<LineData>>,
    arrows: Vec<Track<ArrowData>>,
    scalars: Vec<Track<Vec<f64>>>,
    /// Name or path given by the caller → index into the tracks of its kind.
    index: [HashMap<String, usize>; 4],
    events: EntityPath,
}

/// Frames per batch of columns.
pub const BATCH_FRAMES: usize = 256;

/// Longest wall-clock wait before buffered frames go to a live viewer.
pub const LIVE_FLUSH_INTERVAL: Duration = Duration::from_millis(100);

/// Longest wall-clock wait before buffered frames go to a file.
pub const FILE_FLUSH_INTERVAL: Duration = Duration::from_secs(1);

const VESSELS: usize = 0;
const LINES: usize = 1;
const ARROWS: usize = 2;
const SCALARS: usize = 3;

/// The buffered rows of one entity.
struct Track<T> {
    path: EntityPath,
    sim_time: Vec<f64>,
    step: Vec<i64>,
    data: T,
}

impl<T: Default> Track<T> {
    fn new(path: EntityPath) -> Self {
        Self { path, sim_time: Vec::new(), step: Vec::new(), data: T::default() }
    }
}

impl<T> Track<T> {
    fn push_time(&mut self, time_s: f64, step: i64) {
        self.sim_time.push(time_s);
        self.step.push(step);
    }

    fn time_columns(&self) -> [rerun::log::TimeColumn; 2] {
        [
            rerun::log::TimeColumn::new_duration_secs("sim_time", self.sim_time.iter().copied()),
            rerun::log::TimeColumn::new_sequence("step", self.step.iter().copied()),
        ]
    }

    fn clear_times(&mut self) {
        self.sim_time.clear();
        self.step.clear();
    }
}

#[derive(Default)]
struct VesselData {
    translation: Vec<[f32; 3]>,
    rotation: Vec<rerun::Quaternion>,
}

#[derive(Default)]
struct LineData {
    points: Vec<[f32; 3]>,
    lengths: Vec<usize>,
    colours: Vec<rerun::Color>,
    radii: Vec<rerun::Radius>,
}

#[derive(Default)]
struct ArrowData {
    vectors: Vec<[f32; 3]>,
    origins: Vec<[f32; 3]>,
}

impl fmt::Debug for Telemetry {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Telemetry")
            .field("live", &self.live)
            .field("pending", &self.pending)
            .field("last_step", &self.last_step)
            .finish_non_exhaustive()
    }
}

impl Telemetry {
    /// Opens the sinks and logs the static scene description (frame convention, legend).
    ///
    /// Both sinks at once record and view the same stream. With no sinks, logging is a no-op.
    /// Fails with [`TelemetryError::NoViewer`] when a viewer is asked for and none can be
    /// reached or started, and with [`TelemetryError::CreateFile`] when the file cannot be
    /// created.
    pub fn start(app_id: &str, sinks: &[Sink]) -> Result<Self, TelemetryError> {
        let app = rerun::ApplicationId::try_new(app_id)
            .map_err(|e| TelemetryError::InvalidAppId { app_id: app_id.to_owned(), reason: e.to_string() })?;
        let mut boxed: Vec<Box<dyn LogSink>> = Vec::with_capacity(sinks.len());
        let mut live = false;
        let viewer_dropped = Arc::new(AtomicU64::new(0));
        for sink in sinks {
            match sink {
                Sink::File(path) => {
                    let file = FileSink::new(path).map_err(|source| TelemetryError::CreateFile { path: path.clone(), source })?;
                    boxed.push(Box::new(file));
                }
                Sink::Viewer if !live => {
                    let addr = viewer_addr()?;
                    ensure_viewer(addr)?;
                    let uri = rerun::external::re_uri::ProxyUri::from_str(&format!("rerun+http://{addr}/proxy"))
                        .map_err(|e| TelemetryError::NoViewer { detail: format!("viewer address {addr}: {e}") })?;
                    let sink = ViewerSink::new(GrpcSink::new(uri), viewer_dropped.clone())
                        .map_err(|e| TelemetryError::NoViewer { detail: format!("cannot start the viewer's sender thread: {e}") })?;
                    boxed.push(Box::new(sink));
                    live = true;
                }
                Sink::Viewer => {}
            }
        }
        let rec = if boxed.is_empty() {
            RecordingStream::disabled()
        } else {
            RecordingStreamBuilder::new(app).set_sinks(boxed).map_err(TelemetryError::Stream)?
        };
        let telemetry = Self {
            rec,
            live,
            viewer_dropped,
            flush_interval: if live { LIVE_FLUSH_INTERVAL } else { FILE_FLUSH_INTERVAL },
            pending: 0,
            pending_since: Instant::now(),
            last_step: 0,
            vessels: Vec::new(),
            lines: Vec::new(),
            arrows: Vec::new(),
            scalars: Vec::new(),
            index: Default::default(),
            events: EntityPath::from("events"),
        };
        telemetry.log_statics()?;
        Ok(telemetry)
    }

    /// Whether a live viewer is among the sinks.
    pub fn is_live(&self) -> bool {
        self.live
    }

    /// Logs one frame on the `sim_time` and `step` timelines.
    ///
    /// The first time a vessel, line, arrow or scalar path appears, its static parts (hull block,
    /// deck outline, colours, series name and unit) are logged once. The frame itself is
    /// buffered and goes out with the next batch (see [`Telemetry`]).
    pub fn log(&mut self, frame: &TelemetryFrame) -> Result<(), TelemetryError> {
        self.last_step = frame.step;
        if !self.rec.is_enabled() {
            return Ok(());
        }
        let (t, step) = (frame.time_s, i64::try_from(frame.step).unwrap_or(i64::MAX));

        for vessel in &frame.vessels {
            let i = match self.index[VESSELS].get(&vessel.name) {
                Some(&i) => i,
                None => self.first_vessel(vessel)?,
            };
            let track = &mut self.vessels[i];
            track.push_time(t, step);
            track.data.translation.push(to_f32(vessel.position_ned_m));
            track.data.rotation.push(rerun::Quaternion::from_xyzw(quaternion_zyx(vessel.euler_rad)));
        }

        for line in &frame.lines {
            let i = match self.index[LINES].get(&line.name) {
                Some(&i) => i,
                None => {
                    self.lines.push(Track::new(EntityPath::from(format!("world/{}", line.name))));
                    self.index[LINES].insert(line.name.clone(), self.lines.len() - 1);
                    self.lines.len() - 1
                }
            };
            let (colour, radius) = if line.broken {
                ([120, 120, 120], 1.5)
            } else {
                (tension_colour(line.fraction_mbl), 3.0 + 2.0 * line.fraction_mbl.clamp(0.0, 1.0))
            };
            let track = &mut self.lines[i];
            track.push_time(t, step);
            track.data.points.extend(line.points_ned_m.iter().map(|p| to_f32(*p)));
            track.data.lengths.push(line.points_ned_m.len());
            track.data.colours.push(rerun::Color::from_rgb(colour[0], colour[1], colour[2]));
            track.data.radii.push(rerun::Radius::new_ui_points(radius as f32));
        }

        let scale = ARROW_M_PER_TONNE_FORCE / NEWTON_PER_TONNE_FORCE;
        for arrow in &frame.arrows {
            let i = match self.index[ARROWS].get(&arrow.path) {
                Some(&i) => i,
                None => self.first_arrow(&arrow.path)?,
            };
            let f = arrow.force_ned_n;
            let track = &mut self.arrows[i];
            track.push_time(t, step);
            track.data.vectors.push(to_f32([f[0] * scale, f[1] * scale, f[2] * scale]));
            track.data.origins.push(to_f32(arrow.origin_ned_m));
        }

        for (name, value) in &frame.scalars {
            let i = match self.index[SCALARS].get(name) {
                Some(&i) => i,
                None => self.first_scalar(name)?,
            };
            let track = &mut self.scalars[i];
            track.push_time(t, step);
            track.data.push(*value);
        }

        if self.pending == 0 {
            self.pending_since = Instant::now();
        }
        self.pending += 1;
        if self.pending >= BATCH_FRAMES || self.pending_since.elapsed() >= self.flush_interval {
            self.send_pending()?;
        }
        Ok(())
    }

    /// Logs a text event (a fault, a line break) at `time_s` on the `events` entity, on the step
    /// of the last frame logged.
    pub fn log_event(&mut self, time_s: f64, text: &str) -> Result<(), TelemetryError> {
        self.rec.set_duration_secs("sim_time", time_s);
        self.rec.set_time_sequence("step", i64::try_from(self.last_step).unwrap_or(i64::MAX));
        let entry = rerun::TextLog::new(text).with_level(rerun::TextLogLevel::WARN);
        log_static_or_not(&self.rec, &self.events, &entry, false)
    }

    /// Sends the buffered frames now (they otherwise go out in batches, see [`Telemetry`]).
    pub fn flush(&mut self) -> Result<(), TelemetryError> {
        self.send_pending()
    }

    /// Flushes everything to the sinks and closes them; an `.rrd` file is complete afterwards.
    ///
    /// A live viewer gets [`VIEWER_FLUSH_TIMEOUT`] to take the last data, so a viewer that was
    /// closed mid-run, or one that never reads, does not hang the program: it is a warning on
    /// stderr (with the number of messages it did not take), not an error — the run's outputs
    /// are complete. Files are completed even then.
    pub fn finish(mut self) -> Result<(), TelemetryError> {
        self.send_pending()?;
        let flushed = if self.live { self.rec.flush_with_timeout(VIEWER_FLUSH_TIMEOUT) } else { self.rec.flush_blocking() };
        // Close file sinks now so that their footer is written before this returns.
        self.rec.finalize_deferred_sinks();
        let dropped = self.viewer_dropped.load(Ordering::Relaxed);
        if dropped > 0 {
            eprintln!("warning: the Rerun viewer did not keep up: {dropped} messages were not sent to it (the run was not slowed)");
        }
        match flushed {
            Err(SinkFlushError::Timeout) if self.live => {
                eprintln!("warning: the Rerun viewer did not take the last data within {} s", VIEWER_FLUSH_TIMEOUT.as_secs_f64());
                Ok(())
            }
            other => other.map_err(TelemetryError::Flush),
        }
    }

    /// Messages the live viewer has not taken in time so far.
    pub fn viewer_dropped(&self) -> u64 {
        self.viewer_dropped.load(Ordering::Relaxed)
    }

    fn send_pending(&mut self) -> Result<(), TelemetryError> {
        self.pending = 0;
        let rec = &self.rec;
        for track in self.vessels.iter_mut().filter(|t| !t.step.is_empty()) {
            let data = &mut track.data;
            let columns = rerun::Transform3D::update_fields()
                .with_many_translation(data.translation.drain(..))
                .with_many_quaternion(data.rotation.drain(..))
                .columns_of_unit_batches();
            send(rec, track, columns)?;
        }
        for track in self.lines.iter_mut().filter(|t| !t.step.is_empty()) {
            let data = &mut track.data;
            let mut points = data.points.as_slice();
            let strips: Vec<rerun::components::LineStrip3D> = data
                .lengths
                .iter()
                .map(|&n| {
                    let (strip, rest) = points.split_at(n.min(points.len()));
                    points = rest;
                    rerun::components::LineStrip3D::from(strip.iter().copied())
                })
                .collect();
            let columns = rerun::LineStrips3D::new(strips)
                .with_colors(data.colours.drain(..))
                .with_radii(data.radii.drain(..))
                .columns_of_unit_batches();
            data.points.clear();
            data.lengths.clear();
            send(rec, track, columns)?;
        }
        for track in self.arrows.iter_mut().filter(|t| !t.step.is_empty()) {
            let data = &mut track.data;
            let columns = rerun::Arrows3D::update_fields()
                .with_vectors(data.vectors.drain(..))
                .with_origins(data.origins.drain(..))
                .columns_of_unit_batches();
            send(rec, track, columns)?;
        }
        for track in self.scalars.iter_mut().filter(|t| !t.step.is_empty()) {
            let columns = rerun::Scalars::new(track.data.drain(..)).columns_of_unit_batches();
            send(rec, track, columns)?;
        }
        Ok(())
    }

    fn log_statics(&self) -> Result<(), TelemetryError> {
        log_static_or_not(&self.rec, &EntityPath::from("world"), &rerun::ViewCoordinates::FRD(), true)?;
        let legend = format!(
            "# tugsim telemetry\n\n\
             * World frame: NED (x north, y east, z down), metres; the sea surface is z = 0.\n\
             * Force arrows under `world/forces`: {ARROW_M_PER_TONNE_FORCE} m per tonne-force (9.81 kN).\n\
             * Towline colour: green slack, yellow at half the minimum breaking load, red at the MBL; grey when broken.\n\
             * Hull blocks: length × beam × depth, from the keel (draught below the waterline) to the deck.\n"
        );
        let doc = rerun::TextDocument::new(legend).with_media_type(rerun::MediaType::markdown());
        log_static_or_not(&self.rec, &EntityPath::from("legend"), &doc, true)
    }

    fn first_vessel(&mut self, vessel: &VesselFrame) -> Result<usize, TelemetryError> {
        let path = EntityPath::from(format!("world/{}", vessel.name));
        let colour = VESSEL_COLOURS[self.vessels.len() % VESSEL_COLOURS.len()];
        let (l, b, d, t) = (vessel.length_m, vessel.beam_m, vessel.depth_m, vessel.draught_m);
        // Keel at z = +draught, deck at z = -(depth - draught).
        let hull = rerun::Boxes3D::from_centers_and_half_sizes([to_f32([0.0, 0.0, t - 0.5 * d])], [to_f32([0.5 * l, 0.5 * b, 0.5 * d])])
            .with_colors([rerun::Color::from_unmultiplied_rgba(colour[0], colour[1], colour[2], 160)])
            .with_fill_mode(rerun::FillMode::TransparentFillMajorWireframe)
            .with_labels([vessel.name.as_str()]);
        log_static_or_not(&self.rec, &path, &hull, true)?;

        let z = -(d - t);
        let shoulder = 0.5 * l - b.min(0.25 * l);
        let outline = [
            [-0.5 * l, -0.5 * b, z],
            [shoulder, -0.5 * b, z],
            [0.5 * l, 0.0, z],
            [shoulder, 0.5 * b, z],
            [-0.5 * l, 0.5 * b, z],
            [-0.5 * l, -0.5 * b, z],
        ];
        let deck = rerun::LineStrips3D::new([outline.iter().map(|p| to_f32(*p))])
            .with_colors([rerun::Color::from_rgb(colour[0], colour[1], colour[2])])
            .with_radii([rerun::Radius::new_ui_points(1.5)]);
        log_static_or_not(&self.rec, &path.join(&EntityPath::from("deck")), &deck, true)?;

        self.vessels.push(Track::new(path));
        self.index[VESSELS].insert(vessel.name.clone(), self.vessels.len() - 1);
        Ok(self.vessels.len() - 1)
    }

    fn first_arrow(&mut self, name: &str) -> Result<usize, TelemetryError> {
        let path = EntityPath::from(format!("world/forces/{name}"));
        let colour = arrow_colour(name);
        let style = rerun::Arrows3D::update_fields()
            .with_colors([rerun::Color::from_rgb(colour[0], colour[1], colour[2])])
            .with_radii([rerun::Radius::new_ui_points(2.0)]);
        log_static_or_not(&self.rec, &path, &style, true)?;
        self.arrows.push(Track::new(path));
        self.index[ARROWS].insert(name.to_owned(), self.arrows.len() - 1);
        Ok(self.arrows.len() - 1)
    }

    fn first_scalar(&mut self, name: &str) -> Result<usize, TelemetryError> {
        let path = EntityPath::from(name);
        let style = rerun::SeriesLines::new().with_names([series_label(name)]);
        log_static_or_not(&self.rec, &path, &style, true)?;
        self.scalars.push(Track::new(path));
        self.index[SCALARS].insert(name.to_owned(), self.scalars.len() - 1);
        Ok(self.scalars.len() - 1)
    }
}

impl Drop for Telemetry {
    /// Sends what is still buffered; errors are lost here, so call [`Telemetry::finish`].
    fn drop(&mut self) {
        let _ = self.send_pending();
    }
}

/// Sends the buffered rows of `track` as one chunk and clears its times.
fn send<T>(
    rec: &RecordingStream,
    track: &mut Track<T>,
    columns: rerun::SerializationResult<impl Iterator<Item = rerun::SerializedComponentColumn>>,
) -> Result<(), TelemetryError> {
    let result = columns.map_err(|e| TelemetryError::Serialize { entity: track.path.to_string(), source: e }).and_then(|columns| {
        rec.send_columns(track.path.clone(), track.time_columns(), columns)
            .map_err(|source| TelemetryError::Log { entity: track.path.to_string(), source })
    });
    track.clear_times();
    result
}

fn log_static_or_not<A: rerun::AsComponents + ?Sized>(
    rec: &RecordingStream,
    path: &EntityPath,
    data: &A,
    is_static: bool,
) -> Result<(), TelemetryError> {
    rec.log_with_static(path.clone(), is_static, data).map_err(|source| TelemetryError::Log { entity: path.to_string(), source })
}

fn to_f32(v: [f64; 3]) -> [f32; 3] {
    [v[0] as f32, v[1] as f32, v[2] as f32]
}

/// The unit quaternion `[x, y, z, w]` of `R = Rz(yaw) Ry(pitch) Rx(roll)`.
fn quaternion_zyx([roll, pitch, yaw]: [f64; 3]) -> [f32; 4] {
    let (sr, cr) = (0.5 * roll).sin_cos();
    let (sp, cp) = (0.5 * pitch).sin_cos();
    let (sy, cy) = (0.5 * yaw).sin_cos();
    [
        (sr * cp * cy - cr * sp * sy) as f32,
        (cr * sp * cy + sr * cp * sy) as f32,
        (cr * cp * sy - sr * sp * cy) as f32,
        (cr * cp * cy + sr * sp * sy) as f32,
    ]
}

/// Green at no load, yellow at half the MBL, red at the MBL and beyond.
fn tension_colour(fraction_mbl: f64) -> [u8; 3] {
    let f = if fraction_mbl.is_finite() { fraction_mbl.clamp(0.0, 1.0) } else { 1.0 };
    let (r, g) = if f < 0.5 { (f * 2.0, 1.0) } else { (1.0, 2.0 * (1.0 - f)) };
    [(40.0 + 210.0 * r) as u8, (40.0 + 170.0 * g) as u8, 40]
}

fn arrow_colour(path: &str) -> [u8; 3] {
    if path.contains("thrust") {
        [250, 140, 0]
    } else if path.contains("towline") || path.contains("line") {
        [230, 40, 40]
    } else if path.contains("hull") {
        [40, 120, 240]
    } else {
        [200, 200, 200]
    }
}

/// `towline/tension_t` → `towline tension [t]`; `tug/port/rpm` → `tug port rpm`.
fn series_label(path: &str) -> String {
    const UNITS: [(&str, &str); 12] = [
        ("t", "t"),
        ("kn", "kn"),
        ("deg", "deg"),
        ("rad", "rad"),
        ("m", "m"),
        ("s", "s"),
        ("n", "N"),
        ("kw", "kW"),
        ("mps", "m/s"),
        ("pct", "%"),
        ("degps", "deg/s"),
        ("kgm", "kg m"),
    ];
    let trimmed = path.trim_matches('/');
    let (stem, unit) = match trimmed.rsplit_once('_') {
        Some((stem, suffix)) if !suffix.contains('/') => match UNITS.iter().find(|(k, _)| suffix.eq_ignore_ascii_case(k)) {
            Some((_, unit)) => (stem, Some(*unit)),
            None => (trimmed, None),
        },
        _ => (trimmed, None),
    };
    let words = stem.replace(['/', '_'], " ");
    match unit {
        Some(unit) => format!("{words} [{unit}]"),
        None => words,
    }
}

/// Makes sure a viewer listens on the default port: an already running one, else one spawned
/// from `PATH`.
/// The viewer's address: [`VIEWER_ADDR_VAR`], or Rerun's default on the loopback.
pub fn viewer_addr() -> Result<SocketAddr, TelemetryError> {
    match std::env::var(VIEWER_ADDR_VAR) {
        Ok(v) if !v.trim().is_empty() => v.trim().parse().map_err(|e| TelemetryError::NoViewer {
            detail: format!("{VIEWER_ADDR_VAR}={v:?}: expected an address host:port such as 127.0.0.1:9876 ({e})"),
        }),
        _ => Ok(SocketAddr::from((Ipv4Addr::LOCALHOST, rerun::DEFAULT_SERVER_PORT))),
    }
}

fn ensure_viewer(addr: SocketAddr) -> Result<(), TelemetryError> {
    if TcpStream::connect_timeout(&addr, VIEWER_PROBE_TIMEOUT).is_ok() {
        return Ok(());
    }
    if !addr.ip().is_loopback() {
        return Err(TelemetryError::NoViewer { detail: format!("nothing listens on {addr} (a viewer is only started on this machine)") });
    }
    let Some(exe) = find_on_path("rerun") else {
        return Err(TelemetryError::NoViewer { detail: format!("nothing listens on {addr} and there is no `rerun` executable on PATH") });
    };
    let opts = rerun::SpawnOptions {
        executable_path: Some(exe.to_string_lossy().into_owned()),
        hide_welcome_screen: true,
        port: addr.port(),
        // Turns the viewer's analytics off.
        extra_env: vec![("CI".to_owned(), "1".to_owned())],
        ..Default::default()
    };
    rerun::spawn(&opts).map_err(|e| TelemetryError::NoViewer { detail: format!("cannot start {}: {e}", exe.display()) })?;
    let started = Instant::now();
    while started.elapsed() < VIEWER_STARTUP_TIMEOUT {
        if TcpStream::connect_timeout(&addr, VIEWER_PROBE_TIMEOUT).is_ok() {
            return Ok(());
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    Err(TelemetryError::NoViewer {
        detail: format!("{} was started but did not listen on {addr} within {} s", exe.display(), VIEWER_STARTUP_TIMEOUT.as_secs()),
    })
}

/// The first executable file called `name` in a `PATH` directory.
fn find_on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    let file = format!("{name}{}", std::env::consts::EXE_SUFFIX);
    std::env::split_paths(&path).filter(|dir| !dir.as_os_str().is_empty()).map(|dir| dir.join(&file)).find(|p| is_executable(p))
}

#[cfg(unix)]
fn is_executable(path: &Path) -> bool {
    use std::os::unix::fs::PermissionsExt as _;
    path.metadata().is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
}

#[cfg(not(unix))]
fn is_executable(path: &Path) -> bool {
    path.is_file()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rotates `v` by the unit quaternion `q = [x, y, z, w]`.
    fn rotate(q: [f32; 4], v: [f64; 3]) -> [f64; 3] {
        let [x, y, z, w] = q.map(f64::from);
        let u = [x, y, z];
        let cross = |a: [f64; 3], b: [f64; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        let t = cross(u, v).map(|c| 2.0 * c);
        let ut = cross(u, t);
        [v[0] + w * t[0] + ut[0], v[1] + w * t[1] + ut[1], v[2] + w * t[2] + ut[2]]
    }

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    #[test]
    fn quaternion_matches_zyx_convention() {
        let h = std::f64::consts::FRAC_PI_2;
        // Yaw 90°: bow points east.
        assert!(close(rotate(quaternion_zyx([0.0, 0.0, h]), [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]));
        // Roll 90° to starboard: the starboard axis points down.
        assert!(close(rotate(quaternion_zyx([h, 0.0, 0.0]), [0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]));
        // Pitch 90° bow up: the forward axis points up (-z).
        assert!(close(rotate(quaternion_zyx([0.0, h, 0.0]), [1.0, 0.0, 0.0]), [0.0, 0.0, -1.0]));
        // Composite: compare with R = Rz Ry Rx applied to x.
        let (r, p, y) = (0.1_f64, -0.2_f64, 0.7_f64);
        let rx = [p.cos() * y.cos(), p.cos() * y.sin(), -p.sin()];
        assert!(close(rotate(quaternion_zyx([r, p, y]), [1.0, 0.0, 0.0]), rx));
    }

    #[test]
    fn series_labels_carry_units() {
        assert_eq!(series_label("towline/tension_t"), "towline tension [t]");
        assert_eq!(series_label("tanker/speed_kn"), "tanker speed [kn]");
        assert_eq!(series_label("tug/port/azimuth_deg"), "tug port azimuth [deg]");
        assert_eq!(series_label("tug/port/rpm"), "tug port rpm");
        assert_eq!(series_label("forces/steering_t"), "forces steering [t]");
        assert_eq!(series_label("tug/heel_deg"), "tug heel [deg]");
    }

    #[test]
    fn tension_colours_run_green_to_red() {
        assert_eq!(tension_colour(0.0), [40, 210, 40]);
        assert_eq!(tension_colour(1.0), [250, 40, 40]);
        assert_eq!(tension_colour(f64::NAN), [250, 40, 40]);
    }
}
