//! Exercise files (`assets/exercises/*.toml`): the scenario an exercise starts from, the brief a
//! candidate reads beforehand, the instructor's triggers, the demonstration ("autopilot")
//! commands, and the assessment criteria. Read with the scenario reader's diagnostics: every
//! problem names the file, line, column and field, and what was expected. Channel names, units,
//! trigger ids and command targets are checked against the scenario's own world.

use std::path::{Path, PathBuf};

use tugsim_sim::command::Command;
use tugsim_sim::config::{Check, Diagnostics, Document, Problems, Table};
use tugsim_sim::scenario::{Scenario, read_command, read_scenario};

use super::units::{channel_unit, conversion};

/// An exercise as read from its file.
#[derive(Clone, Debug)]
pub struct Exercise {
    /// Name (`[exercise] name`).
    pub name: String,
    /// The file it was read from.
    pub file: PathBuf,
    /// The file's text (hashed into records and assessments).
    pub text: String,
    /// The scenario file it starts from.
    pub scenario_file: PathBuf,
    /// The scenario, read.
    pub scenario: Scenario,
    /// The vessel the trainee drives.
    pub trainee_vessel: String,
    /// What the candidate reads before the exercise.
    pub brief: Brief,
    /// Instructor triggers.
    pub triggers: Vec<Trigger>,
    /// Commands of the demonstration run (`--autopilot`): the escort controller as the trainee.
    pub autopilot: Vec<Timed>,
    /// Assessment criteria.
    pub criteria: Vec<Criterion>,
}

/// The candidate's start card.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Brief {
    /// Title (the exercise name).
    pub title: String,
    /// One paragraph.
    pub summary: String,
    /// What to achieve.
    pub objectives: Vec<String>,
    /// Ship, tug, line, speed, sea.
    pub conditions: Vec<String>,
    /// The tug's and the line's limits.
    pub limits: Vec<String>,
}

/// When a trigger fires.
#[derive(Clone, Debug, PartialEq)]
pub enum Fire {
    /// At a fixed simulated time [s].
    At(f64),
    /// At a time drawn (seeded, reproducible) uniformly in a window [s].
    Window { from_s: f64, to_s: f64, seed: u64 },
    /// When a condition has held for a time (evaluated on the recorded rows).
    When(Condition),
}

/// A condition on the recorded rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// What is tested.
    pub test: Test,
    /// How long it must hold [s] (0: at once).
    pub for_s: f64,
}

/// A test on one row.
#[derive(Clone, Debug, PartialEq)]
pub enum Test {
    /// A channel compared with a level (the level converted into the channel's unit).
    Level { channel: String, above: bool, level: f64 },
    /// A vessel within `within_m` of a station given in another vessel's body frame (x forward,
    /// y to starboard, about its origin).
    Station { vessel: String, ship: String, station_m: [f64; 2], within_m: f64 },
}

/// An instructor trigger.
#[derive(Clone, Debug, PartialEq)]
pub struct Trigger {
    /// Id (criteria and autopilot commands refer to it).
    pub id: String,
    /// What happens, for the brief's instructor notes and the event timeline.
    pub description: String,
    /// When.
    pub fire: Fire,
    /// Commands it gives, each `after_s` after it fires.
    pub commands: Vec<(f64, Command)>,
}

/// A command at the start or after a trigger.
#[derive(Clone, Debug, PartialEq)]
pub struct Timed {
    /// `None`: from the start; otherwise the trigger id.
    pub after_trigger: Option<String>,
    /// Delay [s].
    pub after_s: f64,
    /// The command.
    pub command: Command,
}

/// The part of the run a criterion looks at.
#[derive(Clone, Debug, PartialEq)]
pub enum Phase {
    /// Everything.
    Whole,
    /// Before the trigger fires (all of it if it never fires).
    Before(String),
    /// From the trigger on, for `for_s` if given (nothing if it never fires).
    After { trigger: String, for_s: Option<f64> },
}

/// How a value is compared with its threshold.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Comparison {
    /// value ≤ threshold.
    AtMost,
    /// value ≥ threshold.
    AtLeast,
}

/// A statistic of a series.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stat {
    /// Largest value.
    Max,
    /// Smallest value.
    Min,
    /// Largest magnitude.
    MaxAbs,
    /// Root mean square.
    Rms,
}

/// What a criterion measures (all values in the criterion's unit).
#[derive(Clone, Debug, PartialEq)]
pub enum Measure {
    /// A statistic of a channel.
    Peak { channel: String, stat: Stat },
    /// The longest time a channel stays above (or below) a level.
    Held { channel: String, above: bool, level: f64 },
    /// The total time a channel is above (or below) a level.
    TimeBeyond { channel: String, above: bool, level: f64 },
    /// The time from the phase's start until a condition first holds.
    TimeTo { until: Test },
    /// The distance a vessel makes good from the phase's start until a condition first holds.
    DistanceTo { vessel: String, until: Test },
    /// A vessel's distance from a station relative to another (max or rms).
    StationError { vessel: String, ship: String, station_m: [f64; 2], stat: Stat },
    /// A vessel's heading deviation from its heading at the phase's start (max or rms).
    HeadingDeviation { vessel: String, stat: Stat },
    /// How many events contain a text (whatever its case).
    Events { matches: String },
}

/// An assessment criterion.
#[derive(Clone, Debug, PartialEq)]
pub struct Criterion {
    /// Id.
    pub id: String,
    /// What the trainee reads.
    pub description: String,
    /// What is measured.
    pub measure: Measure,
    /// Compared how.
    pub comparison: Comparison,
    /// Threshold, in `unit`.
    pub threshold: f64,
    /// Unit of the value and the threshold.
    pub unit: String,
    /// Factor from the measured quantity's own unit into `unit`.
    pub scale: f64,
    /// When it applies.
    pub phase: Phase,
    /// Weight in the score.
    pub weight: f64,
    /// Amber on screen once the value reaches this fraction of the threshold (at_most), or
    /// falls below threshold / fraction (at_least).
    pub warn_fraction: f64,
}

impl Criterion {
    /// The measured quantity in words, with its unit (for the brief and the assessment).
    pub fn quantity(&self) -> String {
        let stat = |s: Stat| match s {
            Stat::Max => "largest",
            Stat::Min => "smallest",
            Stat::MaxAbs => "largest magnitude of",
            Stat::Rms => "rms of",
        };
        let test = |t: &Test| match t {
            Test::Level { channel, above, level } => {
                format!("{channel} {} {level} {}", if *above { ">" } else { "<" }, channel_unit(channel))
            }
            Test::Station { vessel, ship, station_m, within_m } => {
                format!("{vessel} within {within_m} m of ({}, {}) m in {ship}'s frame", station_m[0], station_m[1])
            }
        };
        match &self.measure {
            Measure::Peak { channel, stat: s } => format!("{} {channel}", stat(*s)),
            Measure::Held { channel, above, level } => {
                format!("longest time with {channel} {} {level} {}", if *above { "≥" } else { "≤" }, channel_unit(channel))
            }
            Measure::TimeBeyond { channel, above, level } => {
                format!("total time with {channel} {} {level} {}", if *above { ">" } else { "<" }, channel_unit(channel))
            }
            Measure::TimeTo { until } => format!("time until {}", test(until)),
            Measure::DistanceTo { vessel, until } => format!("distance {vessel} makes good until {}", test(until)),
            Measure::StationError { vessel, ship, station_m, stat: s } => {
                format!("{} {vessel}'s distance from station ({}, {}) m off {ship}", stat(*s), station_m[0], station_m[1])
            }
            Measure::HeadingDeviation { vessel, stat: s } => format!("{} {vessel}'s heading deviation", stat(*s)),
            Measure::Events { matches } => format!("events containing \"{matches}\""),
        }
    }

    /// The phase in words.
    pub fn phase_text(&self) -> String {
        match &self.phase {
            Phase::Whole => "whole exercise".into(),
            Phase::Before(t) => format!("before {t}"),
            Phase::After { trigger, for_s: None } => format!("after {trigger}"),
            Phase::After { trigger, for_s: Some(s) } => format!("{s} s after {trigger}"),
        }
    }

    /// The channel a chart of this criterion shows, if it is about one.
    pub fn channel(&self) -> Option<&str> {
        match &self.measure {
            Measure::Peak { channel, .. } | Measure::Held { channel, .. } | Measure::TimeBeyond { channel, .. } => Some(channel),
            _ => None,
        }
    }
}

/// Reads an exercise file and the scenario it names; every problem with its location.
pub fn read_exercise(path: &Path) -> Result<Exercise, Problems> {
    let doc = Document::read(path)?;
    let root_tree = doc.parse()?;
    let diag = Diagnostics::new();
    let root = Table::root(&doc, &diag, &root_tree);
    let exercise = read(&root, &doc);
    root.finish();
    let exercise = diag.finish(exercise)?;
    exercise.ok_or_else(|| Problems::single(doc.label(), "", "the exercise could not be read"))
}

/// The recorded channels of the exercise's scenario (the CSV header).
fn channels_of(scenario: &Scenario) -> Result<Vec<String>, String> {
    let world = scenario.build_world().map_err(|e| e.to_string())?;
    Ok(world.channel_names())
}

fn read(root: &Table<'_>, doc: &Document) -> Option<Exercise> {
    let ex = root.table("exercise")?;
    let name = ex.string("name");
    let scenario_rel = ex.string("scenario");
    let trainee = ex.opt_string("trainee_vessel");
    ex.allow(&["description"]);
    let _ = ex.opt_string("description");
    let scenario = scenario_rel.and_then(|rel| {
        let p = doc.resolve(rel);
        match read_scenario(&p) {
            Ok(s) => Some((p, s)),
            Err(problems) => {
                ex.report("scenario", format!("the scenario {} has problems:\n{problems}", p.display()));
                None
            }
        }
    });
    let channels = match &scenario {
        Some((_, s)) => match channels_of(s) {
            Ok(c) => Some(c),
            Err(e) => {
                ex.report("scenario", format!("the scenario does not build a world: {e}"));
                None
            }
        },
        None => None,
    };
    let trainee_vessel = match (&scenario, trainee) {
        (Some((_, s)), Some(t)) => {
            if !s.vessels.iter().any(|v| v.vessel.name == t) {
                ex.report("trainee_vessel", format!("no vessel named \"{t}\" in the scenario"));
            }
            Some(t.to_string())
        }
        (Some((_, s)), None) => s
            .vessels
            .iter()
            .find(|v| matches!(v.vessel.model, tugsim_sim::vessel::VesselModel::Tug(_)))
            .map(|v| v.vessel.name.clone())
            .or_else(|| {
                ex.report("trainee_vessel", "the scenario has no tug: name the vessel the trainee drives");
                None
            }),
        (None, _) => None,
    };
    ex.finish();
    let brief = read_brief(root, name.unwrap_or_default());
    let ctx = Context { scenario: scenario.as_ref().map(|(_, s)| s), channels: channels.as_deref() };
    let triggers: Vec<Trigger> = root.tables("trigger").into_iter().filter_map(|t| finished(t, |t| read_trigger(t, &ctx))).collect();
    for (i, t) in triggers.iter().enumerate() {
        if triggers[..i].iter().any(|o| o.id == t.id) {
            root.report("trigger", format!("two triggers have the id \"{}\"", t.id));
        }
    }
    let ids: Vec<&str> = triggers.iter().map(|t| t.id.as_str()).collect();
    let autopilot = root.tables("autopilot").into_iter().filter_map(|t| finished(t, |t| read_timed(t, &ctx, &ids))).collect();
    let criteria: Vec<Criterion> =
        root.tables("criterion").into_iter().filter_map(|t| finished(t, |t| read_criterion(t, &ctx, &ids))).collect();
    if criteria.is_empty() && !root.contains("criterion") {
        root.report("criterion", "an exercise needs at least one [[criterion]]");
    }
    for (i, c) in criteria.iter().enumerate() {
        if criteria[..i].iter().any(|o| o.id == c.id) {
            root.report("criterion", format!("two criteria have the id \"{}\"", c.id));
        }
    }
    let (scenario_file, scenario) = scenario?;
    Some(Exercise {
        name: name?.to_string(),
        file: doc.path().to_path_buf(),
        text: std::fs::read_to_string(doc.path()).ok()?,
        scenario_file,
        scenario,
        trainee_vessel: trainee_vessel?,
        brief: brief?,
        triggers,
        autopilot,
        criteria,
    })
}

/// Reads a table and reports its unknown keys (unless the reader gave up, having said why).
fn finished<T>(t: Table<'_>, read: impl FnOnce(&Table<'_>) -> Option<T>) -> Option<T> {
    let r = read(&t);
    t.finish_if_read(r.is_some());
    r
}

/// What the readers check against.
struct Context<'s> {
    scenario: Option<&'s Scenario>,
    channels: Option<&'s [String]>,
}

impl Context<'_> {
    fn channel(&self, t: &Table<'_>, key: &str) -> Option<String> {
        let c = t.string(key)?;
        if let Some(all) = self.channels
            && !all.iter().any(|a| a == c)
        {
            // Suggestions: the same vessel or line and the same unit.
            let (first, last) = (c.split('_').next().unwrap_or(c), c.rsplit('_').next().unwrap_or(c));
            let near: Vec<&str> = all
                .iter()
                .filter(|a| a.split('_').next() == Some(first) && a.rsplit('_').next() == Some(last))
                .take(8)
                .map(String::as_str)
                .collect();
            t.report(
                key,
                format!(
                    "no recorded channel \"{c}\" in this scenario{}",
                    if near.is_empty() { String::new() } else { format!(" (similar: {})", near.join(", ")) }
                ),
            );
            return None;
        }
        Some(c.to_string())
    }

    fn vessel(&self, t: &Table<'_>, key: &str) -> Option<String> {
        let v = t.string(key)?;
        if let Some(s) = self.scenario
            && !s.vessels.iter().any(|x| x.vessel.name == v)
        {
            t.report(key, format!("no vessel named \"{v}\" in the scenario"));
            return None;
        }
        Some(v.to_string())
    }
}

fn read_brief(root: &Table<'_>, title: &str) -> Option<Brief> {
    let b = root.table("brief")?;
    let list = |key: &str| b.opt_strings(key).unwrap_or_default().into_iter().map(str::to_string).collect::<Vec<_>>();
    let brief = Brief {
        title: title.to_string(),
        summary: b.string("summary").unwrap_or_default().to_string(),
        objectives: list("objectives"),
        conditions: list("conditions"),
        limits: list("limits"),
    };
    if brief.objectives.is_empty() {
        b.report("objectives", "a brief needs at least one objective (STCW A-I/12: criteria shown to the candidate beforehand)");
    }
    b.finish();
    Some(brief)
}

/// `{ channel = "…", above = x | below = x, unit = "…" }` or `{ station = [x, y], within_m = r,
/// vessel = "tug", ship = "tanker" }`.
fn read_test(t: &Table<'_>, ctx: &Context<'_>) -> Option<Test> {
    if t.contains("station") {
        let st = t.numbers("station", Check::Range(-1e4, 1e4));
        let within_m = t.number("within_m", Check::Positive);
        let vessel = ctx.vessel(t, "vessel");
        let ship = ctx.vessel(t, "ship");
        let st = st?;
        if st.len() != 2 {
            t.report("station", "expected [x, y] in metres in the ship's frame (x forward, y to starboard)");
            return None;
        }
        return Some(Test::Station { vessel: vessel?, ship: ship?, station_m: [st[0], st[1]], within_m: within_m? });
    }
    let channel = ctx.channel(t, "channel");
    let (above, level) = read_level(t)?;
    let channel = channel?;
    let factor = read_level_unit(t, "unit", &channel)?;
    Some(Test::Level { channel, above, level: level * factor })
}

/// `above = x` or `below = x` (exactly one).
fn read_level(t: &Table<'_>) -> Option<(bool, f64)> {
    match (t.opt_number("above", Check::Any), t.opt_number("below", Check::Any)) {
        (Some(a), None) => Some((true, a)),
        (None, Some(b)) => Some((false, b)),
        (Some(_), Some(_)) => {
            t.report("above", "give either above or below, not both");
            None
        }
        (None, None) => {
            if !t.contains("above") && !t.contains("below") {
                t.report("above", "missing required field (expected above = x or below = x)");
            }
            None
        }
    }
}

/// The factor from a level written in `key`'s unit (default: the channel's own) into the
/// channel's unit.
fn read_level_unit(t: &Table<'_>, key: &str, channel: &str) -> Option<f64> {
    let own = channel_unit(channel);
    match t.opt_string(key) {
        None => Some(1.0),
        Some(u) => match conversion(own, u) {
            Ok(f) => Some(1.0 / f),
            Err(e) => {
                t.report(key, format!("{e} (the channel {channel} is in \"{own}\")"));
                None
            }
        },
    }
}

fn read_trigger(t: &Table<'_>, ctx: &Context<'_>) -> Option<Trigger> {
    let id = t.name("id");
    let description = t.opt_string("description").unwrap_or_default().to_string();
    let fire = match (t.contains("at_s"), t.contains("window_s"), t.contains("when")) {
        (true, false, false) => t.number("at_s", Check::NonNegative).map(Fire::At),
        (false, true, false) => {
            let w = t.numbers("window_s", Check::NonNegative);
            let seed = t.number("seed", Check::Range(0.0, 9.007_199_254_740_991e15));
            match (w, seed) {
                (Some(w), Some(seed)) if w.len() == 2 && w[0] < w[1] => Some(Fire::Window { from_s: w[0], to_s: w[1], seed: seed as u64 }),
                (Some(_), Some(_)) => {
                    t.report("window_s", "expected [from, to] in seconds with from < to");
                    None
                }
                _ => None,
            }
        }
        (false, false, true) => t.opt_table("when").and_then(|w| {
            let for_s = w.number_or("for_s", 0.0, Check::NonNegative);
            let test = read_test(&w, ctx);
            w.finish();
            Some(Fire::When(Condition { test: test?, for_s }))
        }),
        _ => {
            t.report("at_s", "a trigger fires at one of: at_s = t, window_s = [from, to] with seed = n, or when = { … }");
            None
        }
    };
    let commands = t
        .tables("command")
        .into_iter()
        .filter_map(|c| {
            finished(c, |c| {
                let after = c.number_or("after_s", 0.0, Check::NonNegative);
                let cmd = read_command(c)?;
                if let Some(s) = ctx.scenario {
                    s.check_command(c, &cmd);
                }
                Some((after, cmd))
            })
        })
        .collect();
    Some(Trigger { id: id?.to_string(), description, fire: fire?, commands })
}

fn read_timed(t: &Table<'_>, ctx: &Context<'_>, triggers: &[&str]) -> Option<Timed> {
    let at = t.string("at");
    let after_s = t.number_or("after_s", 0.0, Check::NonNegative);
    let command = read_command(t);
    if let (Some(s), Some(c)) = (ctx.scenario, &command) {
        s.check_command(t, c);
    }
    let after_trigger = match at? {
        "start" => None,
        id if triggers.contains(&id) => Some(id.to_string()),
        other => {
            t.report("at", format!("\"{other}\" is not a trigger of this exercise; expected \"start\" or one of: {}", triggers.join(", ")));
            return None;
        }
    };
    Some(Timed { after_trigger, after_s, command: command? })
}

fn read_phase(t: &Table<'_>, triggers: &[&str]) -> Option<Phase> {
    let kind = t.choice("phase", &["whole", "before", "after"], Some("whole"))?;
    if kind == "whole" {
        return Some(Phase::Whole);
    }
    let trigger = t.string("trigger")?;
    if !triggers.contains(&trigger) {
        t.report("trigger", format!("unknown trigger \"{trigger}\"; this exercise has: {}", triggers.join(", ")));
        return None;
    }
    let for_s = t.opt_number("for_s", Check::Positive);
    Some(if kind == "before" { Phase::Before(trigger.into()) } else { Phase::After { trigger: trigger.into(), for_s } })
}

fn read_stat(t: &Table<'_>, allowed: &[&'static str], default: &'static str) -> Option<Stat> {
    Some(match t.choice("stat", allowed, Some(default))? {
        "max" => Stat::Max,
        "min" => Stat::Min,
        "max_abs" => Stat::MaxAbs,
        _ => Stat::Rms,
    })
}

fn read_criterion(t: &Table<'_>, ctx: &Context<'_>, triggers: &[&str]) -> Option<Criterion> {
    const KINDS: &[&str] = &["peak", "held", "time_beyond", "time_to", "distance_to", "station_error", "heading_deviation", "event"];
    let id = t.name("id");
    let description = t.string("description");
    let kind = t.choice("kind", KINDS, None)?;
    // The measure and the unit its raw value is in.
    let measured: Option<(Measure, String)> = match kind {
        "peak" => {
            let channel = ctx.channel(t, "channel");
            let stat = read_stat(t, &["max", "min", "max_abs"], "max");
            channel.and_then(|c| Some((Measure::Peak { stat: stat?, channel: c.clone() }, channel_unit(&c).to_string())))
        }
        "held" | "time_beyond" => {
            let channel = ctx.channel(t, "channel");
            let level = read_level(t);
            let c = channel?;
            let factor = read_level_unit(t, "level_unit", &c)?;
            let (above, level) = level?;
            let level = level * factor;
            let m =
                if kind == "held" { Measure::Held { channel: c, above, level } } else { Measure::TimeBeyond { channel: c, above, level } };
            Some((m, "s".into()))
        }
        "time_to" | "distance_to" => {
            let vessel = if kind == "distance_to" { ctx.vessel(t, "vessel") } else { None };
            let until = t.table("until").and_then(|u| {
                let test = read_test(&u, ctx);
                u.finish();
                test
            });
            match kind {
                "time_to" => until.map(|u| (Measure::TimeTo { until: u }, "s".into())),
                _ => Some((Measure::DistanceTo { vessel: vessel?, until: until? }, "m".into())),
            }
        }
        "station_error" => {
            let vessel = ctx.vessel(t, "vessel");
            let ship = ctx.vessel(t, "ship");
            let st = t.numbers("station_m", Check::Range(-1e4, 1e4));
            let stat = read_stat(t, &["max", "rms"], "max");
            let st = st?;
            if st.len() != 2 {
                t.report("station_m", "expected [x, y] in metres in the ship's frame (x forward, y to starboard)");
                return None;
            }
            Some((Measure::StationError { vessel: vessel?, ship: ship?, station_m: [st[0], st[1]], stat: stat? }, "m".into()))
        }
        "heading_deviation" => {
            let vessel = ctx.vessel(t, "vessel");
            let stat = read_stat(t, &["max", "rms"], "max");
            Some((Measure::HeadingDeviation { vessel: vessel?, stat: stat? }, "deg".into()))
        }
        _ => t.string("matches").map(|m| (Measure::Events { matches: m.to_string() }, "count".into())),
    };
    let (comparison, threshold) = match (t.opt_number("at_most", Check::Any), t.opt_number("at_least", Check::Any)) {
        (Some(v), None) => (Comparison::AtMost, v),
        (None, Some(v)) => (Comparison::AtLeast, v),
        (Some(_), Some(_)) => {
            t.report("at_most", "give either at_most or at_least, not both");
            return None;
        }
        (None, None) => {
            if !t.contains("at_most") && !t.contains("at_least") {
                t.report("at_most", "missing required field (expected the threshold: at_most = x or at_least = x)");
            }
            return None;
        }
    };
    let unit = t.string("unit");
    let phase = read_phase(t, triggers);
    let weight = t.number_or("weight", 1.0, Check::Positive);
    let warn_fraction = t.number_or("warn_fraction", 0.9, Check::Range(0.01, 1.0));
    let (measure, own_unit) = measured?;
    let unit = unit?;
    let scale = match conversion(&own_unit, unit) {
        Ok(f) => f,
        Err(e) => {
            t.report("unit", format!("{e} (this criterion measures {})", describe_unit(&own_unit)));
            return None;
        }
    };
    Some(Criterion {
        id: id?.to_string(),
        description: description?.to_string(),
        measure,
        comparison,
        threshold,
        unit: unit.to_string(),
        scale,
        phase: phase?,
        weight,
        warn_fraction,
    })
}

fn describe_unit(u: &str) -> String {
    format!("a quantity in \"{u}\"")
}
