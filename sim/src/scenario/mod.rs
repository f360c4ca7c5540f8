//! Scenario files: which vessels (and later towlines) start where, how long the run lasts, the
//! step, the output rate, the scripted events and the standard manoeuvre to drive and analyse.
//!
//! ```toml
//! [scenario]
//! name = "KVLCC2 turning test"
//! duration_s = 1800.0
//! dt_s = 0.05
//! output_interval_s = 1.0
//! origin_lat_deg = 51.95                   # optional: where x = y = 0 is on the earth
//! origin_lon_deg = 4.05                    # (both or neither; default 0° N 0° E)
//!
//! [[vessel]]
//! name = "tanker"
//! file = "../vessels/kvlcc2.toml"        # relative to this file
//! [vessel.initial]
//! speed_kn = 15.5                          # or speed_m_s
//! heading_deg = 0.0
//! propeller = "self_propulsion"            # or propeller_rpm = 80.0
//!
//! [manoeuvre]
//! kind = "turning"                         # turning | zigzag | coastdown | roll_decay
//! vessel = "tanker"
//! start_s = 10.0
//! rudder_deg = 35.0
//!
//! [[event]]                                # any Command, at a time
//! t_s = 600.0
//! type = "set_rudder"
//! vessel = "tanker"
//! deg = 0.0
//! ```
//! Reading collects every problem with file, line, field and what was expected.

mod build;
mod commands;
pub mod controller;
pub mod environment;
mod escort_driver;
mod events_file;
pub mod towline;

pub use build::BuildError;
use commands::check_target;
pub use commands::read_command;
pub use escort_driver::{capability_for, wait_for_capabilities};

use std::path::Path;

use crate::command::Command;
use crate::config::{Check, Diagnostics, Document, Problems, Table};
use crate::manoeuvre::ManoeuvreSpec;
use crate::tanker::read_tanker;
use crate::vessel::{Vessel, VesselModel};

/// Initial conditions of one vessel.
#[derive(Clone, Debug, PartialEq)]
pub struct InitialState {
    /// North, east position of CO [m].
    pub position_m: [f64; 2],
    /// Heading [rad].
    pub heading_rad: f64,
    /// Forward speed u [m/s].
    pub speed_m_s: f64,
    /// Heel φ [rad].
    pub heel_rad: f64,
    /// Trim θ [rad].
    pub trim_rad: f64,
    /// Sinkage z [m].
    pub sinkage_m: f64,
    /// Rudder angle [rad].
    pub rudder_rad: f64,
    /// Propeller: a fixed rpm, or the self-propulsion point at the initial speed.
    pub propeller: PropellerStart,
    /// Placement astern of another vessel on a towline (instead of `position_m`).
    pub astern_of: Option<Placement>,
}

/// Placement of a vessel at the end B of a towline, in line astern of the vessel at end A.
#[derive(Clone, Debug, PartialEq)]
pub struct Placement {
    /// Towline name.
    pub line: String,
    /// Distance between the towing points over the unstretched length (e.g. 0.99: stand-by).
    pub chord_over_length: f64,
}

/// How the initial propeller speed is set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PropellerStart {
    /// Search the rpm that balances surge at the initial speed (straight run).
    SelfPropulsion,
    /// A given rpm.
    Rpm(f64),
}

/// One vessel of a scenario, its model already read.
#[derive(Clone, Debug)]
pub struct VesselSpec {
    /// The vessel (name and model).
    pub vessel: Vessel,
    /// Initial conditions.
    pub initial: InitialState,
    /// Its hull for contact with other vessels.
    pub contact: crate::contact::ContactHull,
    /// Its windage (`[windage]` of the vessel file; none: no wind loads).
    pub windage: Option<crate::wind::Windage>,
    /// Where its table is (`file:line:column: vessel[i]`), for problems found only when the
    /// world is built or run.
    pub defined_at: String,
}

/// A scripted command at a time.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedCommand {
    /// Simulated time [s].
    pub t_s: f64,
    /// The command.
    pub command: Command,
}

/// A scenario, read and checked.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Display name.
    pub name: String,
    /// Simulated duration [s].
    pub duration_s: f64,
    /// Integration step [s].
    pub dt_s: f64,
    /// Interval between output rows [s].
    pub output_interval_s: f64,
    /// Vessels.
    pub vessels: Vec<VesselSpec>,
    /// Scripted events.
    pub events: Vec<TimedCommand>,
    /// The standard manoeuvre to drive and analyse, if any.
    pub manoeuvre: Option<ManoeuvreSpec>,
    /// Towlines.
    pub towlines: Vec<towline::TowlineSpec>,
    /// Escort controllers.
    pub controllers: Vec<controller::ControllerSpec>,
    /// Current (calm by default).
    pub environment: environment::Environment,
    /// The geographic position of the NED origin (x = y = 0): latitude and longitude [deg],
    /// for outputs that give positions on the earth (NMEA). Default [`DEFAULT_ORIGIN_DEG`].
    pub origin_deg: (f64, f64),
}

/// The origin of a scenario that gives none: 0° N 0° E.
pub const DEFAULT_ORIGIN_DEG: (f64, f64) = (0.0, 0.0);

/// Reads and checks a scenario file, and every vessel file it names.
impl Scenario {
    /// Checks a command read from another file (an exercise's triggers) against this
    /// scenario's vessels and towlines, reporting at `t` what does not apply.
    pub fn check_command(&self, t: &Table<'_>, c: &Command) {
        check_target(&|k, m| t.report(k, m), c, &self.vessels, &self.towlines);
    }
}

pub fn read_scenario(path: &Path) -> Result<Scenario, Problems> {
    read_scenario_document(Document::read(path)?)
}

/// Reads and checks a scenario whose text is in memory as if it were the file `path` (a sweep's
/// case: the base file with its overrides): the files it names resolve against `path`'s folder,
/// problems are located in `text` and labelled `label`.
pub fn read_scenario_text(label: &str, path: &Path, text: String) -> Result<Scenario, Problems> {
    read_scenario_document(Document::from_text(label, path, text))
}

fn read_scenario_document(doc: Document) -> Result<Scenario, Problems> {
    let root_tree = doc.parse()?;
    let diag = Diagnostics::new();
    let root = Table::root(&doc, &diag, &root_tree);
    let scenario = read(&root);
    root.finish();
    let scenario = diag.finish(scenario)?;
    scenario.ok_or_else(|| Problems::single(doc.label(), "", "the scenario could not be read"))
}

/// Reads the `[environment]` of a file for the analyses (`escort polar --environment`): a
/// scenario, or a file holding only that table (every other table of it is left unread). Its
/// problems are reported as the scenario's are (file:line:column, field, what was expected).
pub fn read_environment_file(path: &Path) -> Result<environment::Environment, Problems> {
    let doc = Document::read(path)?;
    let tree = doc.parse()?;
    let diag = Diagnostics::new();
    let root = Table::root(&doc, &diag, &tree);
    if !root.contains("environment") {
        root.report("environment", "expected an [environment] table (wind, current) in this file");
    }
    let env = environment::read_environment(&root);
    diag.finish(env)
}

/// What is wrong with an event at `t_s` in a run of `duration_s`, when it comes after the end.
fn after_the_end(t_s: f64, duration_s: f64) -> String {
    format!("the event at {t_s} s comes after the end of the run ({duration_s} s): it would never be applied")
}

fn read(root: &Table<'_>) -> Option<Scenario> {
    let s = root.table("scenario");
    let (name, duration, dt, out_dt, origin, events_file) = match &s {
        Some(s) => {
            s.allow(&["description"]);
            let _ = s.opt_string("description");
            let events_file = s.opt_string("events_file");
            let name = s.string("name");
            let duration = s.number("duration_s", Check::Positive);
            // Above 0.1 s the tug's azimuth lag (0.5 s) and engine governor are under-resolved by
            // RK4 (dt 1.0 s stalls the engines without any error).
            let dt = s.number("dt_s", Check::Range(1e-5, 0.1));
            let out_dt = s.number_or("output_interval_s", 1.0, Check::Range(1e-5, 86_400.0));
            if let (Some(d), Some(dt)) = (duration, dt)
                && dt > d
            {
                s.report("dt_s", format!("the step ({dt} s) is longer than the run ({d} s)"));
            }
            if let Some(d) = duration
                && d > 30.0 * 86_400.0
            {
                s.report("duration_s", format!("{d} s is more than 30 days of simulated time"));
            }
            if let Some(dt) = dt {
                let k = (out_dt / dt).round();
                if k < 1.0 || (k * dt - out_dt).abs() > 1e-9 * out_dt {
                    s.report("output_interval_s", format!("{out_dt} s is not a whole number of steps of {dt} s"));
                }
            }
            (name, duration, dt, out_dt, read_origin(s), events_file)
        }
        None => (None, None, None, 1.0, DEFAULT_ORIGIN_DEG, None),
    };

    let vessel_tables = root.tables("vessel");
    if vessel_tables.is_empty() && !root.contains("vessel") {
        root.report("vessel", "a scenario needs at least one [[vessel]]");
    }
    let mut vessels = Vec::new();
    for vt in vessel_tables {
        let spec = read_vessel(&vt);
        let ok = spec.is_some();
        if let Some(v) = spec {
            if vessels.iter().any(|o: &VesselSpec| o.vessel.name == v.vessel.name) {
                vt.report("name", format!("two vessels are named \"{}\"", v.vessel.name));
            }
            vessels.push(v);
        }
        vt.finish_if_read(ok);
    }

    let mut towlines: Vec<towline::TowlineSpec> = Vec::new();
    for tt in root.tables("towline") {
        let spec = towline::read_towline(&tt, &vessels);
        let ok = spec.is_some();
        if let Some(l) = spec {
            if towlines.iter().any(|o| o.name == l.name) {
                tt.report("name", format!("two towlines are named \"{}\"", l.name));
            }
            towlines.push(l);
        }
        tt.finish_if_read(ok);
    }
    for v in &vessels {
        if let Some(p) = &v.initial.astern_of {
            match towlines.iter().find(|l| l.name == p.line) {
                None => root.report("vessel", format!("{}: astern_of names no towline \"{}\"", v.vessel.name, p.line)),
                Some(l) => {
                    let at_b = matches!(&l.to, towline::EndSpec::Vessel { vessel, .. } if *vessel == v.vessel.name);
                    if !at_b {
                        root.report(
                            "vessel",
                            format!("{}: astern_of needs the vessel at the `to` end of towline {}", v.vessel.name, p.line),
                        );
                    }
                }
            }
        }
    }

    let mut controllers = Vec::new();
    for ct in root.tables("escort_controller") {
        if let Some(c) = controller::read_controller(&ct, &vessels, &towlines) {
            controllers.push(c);
        }
        ct.finish();
    }

    let manoeuvre = root.opt_table("manoeuvre").and_then(|m| {
        let spec = crate::manoeuvre::read_manoeuvre(&m);
        if let Some(spec) = &spec {
            if !vessels.iter().any(|v| v.vessel.name == spec.vessel()) {
                m.report("vessel", format!("no vessel named \"{}\" in this scenario", spec.vessel()));
            }
            if let ManoeuvreSpec::EscortFailure { tug, line, .. } = spec {
                if !vessels.iter().any(|v| &v.vessel.name == tug) {
                    m.report("tug", format!("no vessel named \"{tug}\" in this scenario"));
                }
                if !towlines.iter().any(|l| &l.name == line) {
                    m.report("line", format!("no towline named \"{line}\" in this scenario"));
                }
                if !controllers.iter().any(|c| &c.tug == tug) {
                    m.report("tug", format!("{tug} needs an [[escort_controller]] for this manoeuvre"));
                }
            }
        }
        m.finish();
        spec
    });

    let mut events = Vec::new();
    for et in root.tables("event") {
        let t = et.number("t_s", Check::NonNegative);
        let c = read_command(&et);
        if let (Some(t_s), Some(d)) = (t, duration)
            && t_s > d
        {
            et.report("t_s", after_the_end(t_s, d));
        }
        let ok = c.is_some();
        if let (Some(t_s), Some(command)) = (t, c) {
            check_target(&|k, m| et.report(k, m), &command, &vessels, &towlines);
            events.push(TimedCommand { t_s, command });
        }
        et.finish_if_read(ok);
    }
    if let Some(file) = events_file {
        let cx = events_file::Context { vessels: &vessels, lines: &towlines, duration_s: duration, dt_s: dt };
        match events_file::read_named(&root.document().resolve(file), root.diagnostics(), &cx) {
            Ok(more) => events.extend(more),
            Err(p) => {
                if let Some(s) = &s {
                    s.report("events_file", p.to_string());
                }
            }
        }
    }
    // The [scenario] table is finished last: its `events_file` is reported on when it cannot
    // be read.
    if let Some(s) = s {
        s.finish();
    }
    // Stable: at one time the `[[event]]` tables come first, then the events file's lines, each
    // in the order written.
    events.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    let environment = environment::read_environment(root);

    Some(Scenario {
        name: name?.to_string(),
        duration_s: duration?,
        dt_s: dt?,
        output_interval_s: out_dt,
        vessels,
        events,
        manoeuvre,
        towlines,
        controllers,
        environment,
        origin_deg: origin,
    })
}

/// `origin_lat_deg` in [-89, 89] and `origin_lon_deg` in [-180, 180], both or neither.
fn read_origin(s: &Table<'_>) -> (f64, f64) {
    let lat = s.opt_number("origin_lat_deg", Check::Range(-89.0, 89.0));
    let lon = s.opt_number("origin_lon_deg", Check::Range(-180.0, 180.0));
    match (s.contains("origin_lat_deg"), s.contains("origin_lon_deg")) {
        (true, false) => s.report("origin_lat_deg", "give origin_lon_deg with it (the origin is both or neither)"),
        (false, true) => s.report("origin_lon_deg", "give origin_lat_deg with it (the origin is both or neither)"),
        _ => {}
    }
    match (lat, lon) {
        (Some(lat), Some(lon)) => (lat, lon),
        _ => DEFAULT_ORIGIN_DEG,
    }
}

fn read_vessel(vt: &Table<'_>) -> Option<VesselSpec> {
    let name = vt.name("name");
    let file = vt.string("file");
    let initial = vt.table("initial").and_then(|it| {
        let i = read_initial(&it);
        it.finish();
        i
    });
    let file = file?;
    let path = vt.document().resolve(file);
    if !path.is_file() {
        vt.report("file", format!("cannot read the vessel file {} (looked for {})", file, path.display()));
        return None;
    }
    let (model, contact, windage) = match read_vessel_parts(&path) {
        Ok((m, c, w)) => (Some(m), Some(c), w),
        Err(p) => {
            vt.diagnostics().extend(p);
            (None, None, None)
        }
    };
    Some(VesselSpec {
        vessel: Vessel { name: name?.to_string(), model: model? },
        initial: initial?,
        contact: contact?,
        windage,
        defined_at: vt.here(),
    })
}

/// Reads a vessel file (tanker or tug) on its own, reporting every problem.
pub fn read_vessel_file(path: &Path) -> Result<VesselModel, Problems> {
    read_vessel_and_contact(path).map(|(m, _)| m)
}

/// Reads a vessel file (checking all of it) and its optional `[windage]`.
pub fn read_vessel_windage(path: &Path) -> Result<(VesselModel, Option<crate::wind::Windage>), Problems> {
    read_vessel_parts(path).map(|(m, _, w)| (m, w))
}

/// The contact defaults of a vessel model: length, beam, freeboard and draught.
fn contact_defaults(model: &VesselModel) -> crate::contact::HullDefaults {
    match model {
        VesselModel::Tanker(t) => {
            let p = &t.particulars;
            crate::contact::HullDefaults {
                length_m: p.lpp_m * 1.03,
                beam_m: p.beam_m,
                freeboard_m: p.depth_m - p.draught_m,
                draught_m: p.draught_m,
                tug: false,
            }
        }
        VesselModel::Tug(t) => {
            let p = &t.particulars;
            crate::contact::HullDefaults {
                length_m: p.loa_m,
                beam_m: p.beam_m,
                freeboard_m: p.depth_m - p.draught_m,
                draught_m: p.max_draught_m,
                tug: true,
            }
        }
    }
}

/// Reads a vessel file with its `[contact]` hull (outline, band, fenders).
pub fn read_vessel_and_contact(path: &Path) -> Result<(VesselModel, crate::contact::ContactHull), Problems> {
    read_vessel_parts(path).map(|(m, c, _)| (m, c))
}

/// Reads every part of a vessel file: the model, its `[contact]` hull and its `[windage]`.
fn read_vessel_parts(path: &Path) -> Result<(VesselModel, crate::contact::ContactHull, Option<crate::wind::Windage>), Problems> {
    let doc = Document::read(path)?;
    let tree = doc.parse()?;
    let diag = Diagnostics::new();
    let root = Table::root(&doc, &diag, &tree);
    let kind = root.opt_table("vessel").and_then(|v| v.choice("kind", &["mmg_tanker", "asd_tug"], None));
    let model = match kind {
        Some("mmg_tanker") => read_tanker(&root).map(|t| VesselModel::Tanker(Box::new(t))),
        Some("asd_tug") => crate::tug::read_tug(&root).map(|t| VesselModel::Tug(Box::new(t))),
        _ => {
            root.report("vessel.kind", "expected kind = \"mmg_tanker\" or \"asd_tug\"");
            None
        }
    };
    let contact = model.as_ref().and_then(|m| crate::contact::read_contact(&root, contact_defaults(m)));
    let windage = crate::wind::read_windage(&root);
    root.finish_if_read(model.is_some() && contact.is_some());
    let (model, contact) = diag.finish((model, contact))?;
    match (model, contact) {
        (Some(m), Some(c)) => Ok((m, c, windage)),
        _ => Err(Problems::single(doc.label(), "", "the vessel file could not be read")),
    }
}

fn read_initial(t: &Table<'_>) -> Option<InitialState> {
    let astern_of = t.opt_table("astern_of").and_then(|a| {
        let line = a.string("line").map(str::to_string);
        let ratio = a.number_or("chord_over_length", 0.99, Check::Range(0.1, 1.0));
        a.finish();
        Some(Placement { line: line?, chord_over_length: ratio })
    });
    if astern_of.is_some() && t.contains("position_m") {
        t.report("position_m", "give either position_m or astern_of, not both");
    }
    let position = t.opt_numbers("position_m", Check::Any).unwrap_or_else(|| vec![0.0, 0.0]);
    if position.len() != 2 {
        t.report("position_m", "expected [north, east] in metres");
    }
    let speed = match (t.contains("speed_kn"), t.contains("speed_m_s")) {
        (true, true) => {
            t.report("speed_m_s", "give the initial speed once: speed_kn or speed_m_s");
            None
        }
        (true, false) => t.number("speed_kn", Check::Range(-20.0, 30.0)).map(crate::units::kn_to_m_s),
        (false, true) => t.number("speed_m_s", Check::Range(-10.0, 15.0)),
        (false, false) => Some(0.0),
    };
    let propeller = match (t.contains("propeller"), t.contains("propeller_rpm")) {
        (true, true) => {
            t.report("propeller_rpm", "give either propeller = \"self_propulsion\" or propeller_rpm, not both");
            None
        }
        (true, false) => t.choice("propeller", &["self_propulsion"], None).map(|_| PropellerStart::SelfPropulsion),
        (false, true) => t.number("propeller_rpm", Check::Range(-500.0, 3000.0)).map(PropellerStart::Rpm),
        (false, false) => Some(PropellerStart::Rpm(0.0)),
    };
    if matches!(propeller, Some(PropellerStart::SelfPropulsion)) && speed.is_some_and(|v| v < 0.0) {
        t.report(
            "propeller",
            "self_propulsion balances the resistance going ahead: give a speed ≥ 0, or propeller_rpm for a vessel going astern",
        );
    }
    Some(InitialState {
        position_m: [position.first().copied().unwrap_or(0.0), position.get(1).copied().unwrap_or(0.0)],
        heading_rad: t.number_or("heading_deg", 0.0, Check::Range(-360.0, 360.0)).to_radians(),
        speed_m_s: speed?,
        heel_rad: t.number_or("heel_deg", 0.0, Check::Range(-60.0, 60.0)).to_radians(),
        trim_rad: t.number_or("trim_deg", 0.0, Check::Range(-10.0, 10.0)).to_radians(),
        sinkage_m: t.number_or("sinkage_m", 0.0, Check::Range(-5.0, 5.0)),
        rudder_rad: t.number_or("rudder_deg", 0.0, Check::Range(-90.0, 90.0)).to_radians(),
        propeller: propeller?,
        astern_of,
    })
}
