//! Run outputs written as the run goes: a CSV time series streamed to disk (complete lines
//! only, flushed at least every simulated minute, so memory stays flat and a killed run leaves a
//! valid CSV up to the last flush), the summary JSON, the command journal and the event log.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use anyhow::{Context, Result};
use serde::Serialize;
use tugsim_sim::manoeuvre::Summary;
use tugsim_sim::world::StampedCommand;

/// A CSV time series written in complete lines.
pub struct CsvStream {
    path: std::path::PathBuf,
    file: File,
    buffer: String,
    columns: usize,
    last_flush_s: f64,
    flush_interval_s: f64,
}

/// Buffer size above which lines are written out regardless of simulated time [bytes].
const BUFFER_LIMIT: usize = 1 << 16;

impl CsvStream {
    /// Creates the file and writes the header row.
    pub fn create(path: &Path, header: &[String], flush_interval_s: f64) -> Result<Self> {
        let file = File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
        let mut s = Self {
            path: path.to_path_buf(),
            file,
            buffer: String::with_capacity(BUFFER_LIMIT + 4096),
            columns: header.len(),
            last_flush_s: 0.0,
            flush_interval_s,
        };
        s.buffer.push_str(&header.join(","));
        s.buffer.push('\n');
        s.write_out()?;
        Ok(s)
    }

    /// Appends one row of values at simulated time `t_s`.
    pub fn row(&mut self, t_s: f64, values: &[f64]) -> Result<()> {
        use std::fmt::Write as _;
        debug_assert_eq!(values.len(), self.columns);
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                self.buffer.push(',');
            }
            let _ = write!(self.buffer, "{v}");
        }
        self.buffer.push('\n');
        if self.buffer.len() > BUFFER_LIMIT || t_s - self.last_flush_s >= self.flush_interval_s {
            self.write_out()?;
            self.last_flush_s = t_s;
        }
        Ok(())
    }

    fn write_out(&mut self) -> Result<()> {
        // Only complete lines are in the buffer; what could not be written stays for a retry.
        self.file.write_all(self.buffer.as_bytes()).with_context(|| format!("cannot write {}", self.path.display()))?;
        self.file.flush().with_context(|| format!("cannot write {}", self.path.display()))?;
        self.buffer.clear();
        Ok(())
    }

    /// Writes what is buffered.
    pub fn finish(mut self) -> Result<()> {
        self.write_out()
    }
}

/// Writes a summary as a JSON object with keys in order (through a temporary file and a rename).
pub fn write_summary(path: &Path, summary: &Summary) -> Result<()> {
    crate::files::write_atomic(path, summary_json(summary)?.as_bytes())
}

/// The text of `summary.json`: the summary as a pretty-printed JSON object with its keys in
/// order, and a final newline (also what the Python package parses, so its values are the file's).
pub fn summary_json(summary: &Summary) -> Result<String> {
    let mut map = serde_json::Map::new();
    for (k, v) in summary {
        map.insert(k.clone(), serde_json::to_value(v)?);
    }
    Ok(serde_json::to_string_pretty(&serde_json::Value::Object(map))? + "\n")
}

/// Looks a number up in a summary.
pub fn summary_number(summary: &Summary, key: &str) -> Option<f64> {
    summary.iter().find(|(k, _)| k == key).and_then(|(_, v)| v.as_f64())
}

/// Format marker of the run records this version writes.
pub const RUN_FORMAT: &str = "tugsim-run-2";
/// Format markers this version can replay (`-1`: journal in run.json only).
pub const RUN_FORMATS_READ: &[&str] = &["tugsim-run-1", RUN_FORMAT];

/// What a run directory records so it can be replayed: the scenario, the files it read with
/// their hashes, and the command journal. `run.json` is written whole (temporary file and
/// rename) when the run starts and when it closes; in between every applied command is appended
/// to `journal.jsonl`, so a run killed at any moment still replays up to its last command.
#[derive(Clone, Serialize, serde::Deserialize)]
pub struct RunRecord {
    /// Format marker.
    pub format: String,
    /// The scenario file (as given when the run started).
    pub scenario: String,
    /// The scenario file's text, so a replay does not depend on later edits.
    pub scenario_text: String,
    /// Every command applied, with its step.
    pub journal: Vec<StampedCommand>,
    /// The step the run stopped at, when it stopped before the scenario's end (closed,
    /// reset or interrupted); a replay stops there too.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_step: Option<u64>,
    /// Every file the run read (scenario, vessels, towlines, tables) with its SHA-256.
    #[serde(default)]
    pub inputs: Vec<crate::provenance::InputFile>,
    /// True once the run closed: `journal` is then complete; otherwise read `journal.jsonl`.
    #[serde(default)]
    pub closed: bool,
    /// The run this one branched from (`tugsim rewind`, "take control here"): its folder and
    /// the step. The branch replays on its own: its journal holds every command it applied.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub branch_of: Option<crate::exercise::assessment::BranchOf>,
}

impl RunRecord {
    /// The record of a new run of the scenario at `path` (text and input hashes read now).
    pub fn for_scenario(path: &Path) -> Result<Self> {
        let scenario_text = crate::files::read_input(path)?;
        Ok(Self {
            format: RUN_FORMAT.into(),
            scenario: std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()).display().to_string(),
            scenario_text,
            journal: Vec::new(),
            stop_step: None,
            inputs: crate::provenance::input_files(path)?,
            closed: false,
            branch_of: None,
        })
    }
}

/// A [`RunRecord`] to be written, borrowing its journal from the world (10⁵ commands are not
/// copied to be written): the same fields, the same JSON.
#[derive(Serialize)]
pub struct RunRecordView<'a> {
    format: &'a str,
    scenario: &'a str,
    scenario_text: &'a str,
    journal: &'a [StampedCommand],
    #[serde(skip_serializing_if = "Option::is_none")]
    stop_step: Option<u64>,
    inputs: &'a [crate::provenance::InputFile],
    closed: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    branch_of: Option<&'a crate::exercise::assessment::BranchOf>,
}

impl RunRecord {
    /// The record with `journal` in place of its own and `closed` as given, for writing.
    pub fn view<'a>(&'a self, journal: &'a [StampedCommand], closed: bool) -> RunRecordView<'a> {
        // Every field named: a field added to the record and not here does not compile.
        let RunRecord { format, scenario, scenario_text, journal: _, stop_step, inputs, closed: _, branch_of } = self;
        RunRecordView { format, scenario, scenario_text, journal, stop_step: *stop_step, inputs, closed, branch_of: branch_of.as_ref() }
    }
}

/// The command journal appended line by line (`journal.jsonl`, one stamped command per line).
pub struct JournalLog {
    path: std::path::PathBuf,
    out: BufWriter<File>,
}

impl JournalLog {
    /// Creates the file.
    pub fn create(path: &Path) -> Result<Self> {
        let f = File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
        Ok(Self { path: path.to_path_buf(), out: BufWriter::new(f) })
    }

    /// Appends commands (buffered until [`JournalLog::flush`]).
    pub fn append(&mut self, commands: &[StampedCommand]) -> Result<()> {
        for c in commands {
            serde_json::to_writer(&mut self.out, c)?;
            self.out.write_all(b"\n").with_context(|| format!("cannot write {}", self.path.display()))?;
        }
        Ok(())
    }

    /// Writes what is buffered.
    pub fn flush(&mut self) -> Result<()> {
        self.out.flush().with_context(|| format!("cannot write {}", self.path.display()))
    }

    /// Reads a journal file: every complete line (a last line cut by a kill is dropped).
    pub fn read(path: &Path) -> Result<Vec<StampedCommand>> {
        let text = crate::files::read_input(path)?;
        let complete = match text.rfind('\n') {
            Some(i) => &text[..=i],
            None => "",
        };
        complete
            .lines()
            .enumerate()
            .map(|(i, l)| serde_json::from_str(l).with_context(|| format!("{}:{}: not a journal entry", path.display(), i + 1)))
            .collect()
    }
}

/// An event log written line by line.
pub struct EventLog {
    path: std::path::PathBuf,
    out: BufWriter<File>,
}

impl EventLog {
    /// Creates the log file.
    pub fn create(path: &Path) -> Result<Self> {
        let out = BufWriter::new(File::create(path).with_context(|| format!("cannot create {}", path.display()))?);
        Ok(Self { path: path.to_path_buf(), out })
    }

    /// One event (buffered: written out when the buffer fills, at [`EventLog::flush`] and on
    /// drop; the run folder flushes it with the CSV rows).
    pub fn line(&mut self, t_s: f64, message: &str) -> Result<()> {
        writeln!(self.out, "{:>10} s  {message}", tugsim_sim::fixed::Fixed(t_s, 2))
            .with_context(|| format!("cannot write {}", self.path.display()))
    }

    /// Writes what is buffered.
    pub fn flush(&mut self) -> Result<()> {
        self.out.flush().with_context(|| format!("cannot write {}", self.path.display()))
    }
}
