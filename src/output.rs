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
        let mut s =
            Self { file, buffer: String::with_capacity(BUFFER_LIMIT + 4096), columns: header.len(), last_flush_s: 0.0, flush_interval_s };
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
        self.file.write_all(self.buffer.as_bytes()).context("cannot write the time series")?;
        self.file.flush()?;
        self.buffer.clear();
        Ok(())
    }

    /// Writes what is buffered.
    pub fn finish(mut self) -> Result<()> {
        self.write_out()
    }
}

/// Writes a summary as a JSON object with keys in order.
pub fn write_summary(path: &Path, summary: &Summary) -> Result<()> {
    let mut map = serde_json::Map::new();
    for (k, v) in summary {
        map.insert(k.clone(), serde_json::to_value(v)?);
    }
    let text = serde_json::to_string_pretty(&serde_json::Value::Object(map))?;
    std::fs::write(path, text + "\n").with_context(|| format!("cannot write {}", path.display()))
}

/// Looks a number up in a summary.
pub fn summary_number(summary: &Summary, key: &str) -> Option<f64> {
    summary.iter().find(|(k, _)| k == key).and_then(|(_, v)| v.as_f64())
}

/// What a run directory records so it can be replayed: the scenario and the command journal.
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
}

/// An event log written line by line.
pub struct EventLog {
    out: BufWriter<File>,
}

impl EventLog {
    /// Creates the log file.
    pub fn create(path: &Path) -> Result<Self> {
        Ok(Self { out: BufWriter::new(File::create(path).with_context(|| format!("cannot create {}", path.display()))?) })
    }

    /// One event.
    pub fn line(&mut self, t_s: f64, message: &str) -> Result<()> {
        writeln!(self.out, "{t_s:10.2} s  {message}")?;
        self.out.flush()?;
        Ok(())
    }
}
