//! What an assessment reads: the recorded rows of the channels an exercise uses and the
//! event log, either as a run produces them or read back from its folder (`timeseries.csv`,
//! `events.log`). Both give the same numbers: the CSV holds each value in its shortest
//! round-trip form, and event times are taken at the log's 0.01 s resolution in both cases.

use std::collections::BTreeSet;
use std::path::Path;

use anyhow::{Context, Result, bail};

use super::file::{Exercise, Measure, Test};

/// Recorded rows of some channels.
#[derive(Clone, Debug, Default)]
pub struct Series {
    /// Channel names (column order of `values`).
    pub channels: Vec<String>,
    /// Row times [s].
    pub t: Vec<f64>,
    /// `values[k][i]`: channel k at row i.
    pub values: Vec<Vec<f64>>,
    /// Events: time (at the log's resolution) and message.
    pub events: Vec<(f64, String)>,
}

/// The log's time resolution, applied to live events as well.
pub fn logged_time(t: f64) -> f64 {
    (t * 100.0).round() / 100.0
}

/// The channels an exercise needs: those of its criteria and triggers, and the positions and
/// headings of the vessels they name.
pub fn needed_channels(ex: &Exercise) -> Vec<String> {
    let mut set = BTreeSet::new();
    let vessel = |set: &mut BTreeSet<String>, v: &str| {
        for c in ["x_m", "y_m", "psi_deg"] {
            set.insert(format!("{v}_{c}"));
        }
    };
    let test = |set: &mut BTreeSet<String>, t: &Test| match t {
        Test::Level { channel, .. } => {
            set.insert(channel.clone());
        }
        Test::Station { vessel: v, ship, .. } => {
            vessel(set, v);
            vessel(set, ship);
        }
    };
    for c in &ex.criteria {
        match &c.measure {
            Measure::Peak { channel, .. } | Measure::Held { channel, .. } | Measure::TimeBeyond { channel, .. } => {
                set.insert(channel.clone());
            }
            Measure::TimeTo { until } => test(&mut set, until),
            Measure::DistanceTo { vessel: v, until } => {
                vessel(&mut set, v);
                test(&mut set, until);
            }
            Measure::StationError { vessel: v, ship, .. } => {
                vessel(&mut set, v);
                vessel(&mut set, ship);
            }
            Measure::HeadingDeviation { vessel: v, .. } => vessel(&mut set, v),
            Measure::Events { .. } => {}
        }
    }
    for t in &ex.triggers {
        if let super::file::Fire::When(c) = &t.fire {
            test(&mut set, &c.test);
        }
    }
    set.into_iter().collect()
}

impl Series {
    /// An empty series of these channels, fed row by row from `header` (the run's CSV header).
    pub fn new(channels: Vec<String>, header: &[String]) -> Result<(Self, Vec<usize>)> {
        let mut index = Vec::with_capacity(channels.len());
        for c in &channels {
            match header.iter().position(|h| h == c) {
                Some(i) => index.push(i),
                None => bail!("the run has no channel \"{c}\""),
            }
        }
        let n = channels.len();
        Ok((Self { channels, t: Vec::new(), values: vec![Vec::new(); n], events: Vec::new() }, index))
    }

    /// Appends a row: `row` is a full row of the run (`t_s` first), `index` the columns to keep.
    pub fn push_row(&mut self, index: &[usize], row: &[f64]) {
        self.t.push(row[0]);
        for (k, &i) in index.iter().enumerate() {
            self.values[k].push(row[i]);
        }
    }

    /// Appends an event.
    pub fn push_event(&mut self, t: f64, message: &str) {
        self.events.push((logged_time(t), message.to_string()));
    }

    /// The values of a channel.
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        self.channels.iter().position(|c| c == name).map(|k| self.values[k].as_slice())
    }

    /// Reads the channels from a run folder's `timeseries.csv` and its `events.log`.
    pub fn read(run_dir: &Path, channels: Vec<String>) -> Result<Self> {
        let csv_path = run_dir.join("timeseries.csv");
        let mut reader = csv::Reader::from_path(&csv_path).with_context(|| format!("cannot read {}", csv_path.display()))?;
        let header: Vec<String> =
            reader.headers().with_context(|| format!("{}: no header row", csv_path.display()))?.iter().map(str::to_string).collect();
        if header.first().map(String::as_str) != Some("t_s") {
            bail!("{}: the first column is not t_s: not a tugsim time series", csv_path.display());
        }
        let (mut s, index) = Self::new(channels, &header).with_context(|| csv_path.display().to_string())?;
        let mut row = vec![0.0; header.len()];
        for (n, record) in reader.records().enumerate() {
            let record = record.with_context(|| format!("{}: row {}", csv_path.display(), n + 2))?;
            if record.len() != header.len() {
                bail!("{}:{}: {} values, the header has {}", csv_path.display(), n + 2, record.len(), header.len());
            }
            for (k, &i) in std::iter::once(&0).chain(index.iter()).enumerate() {
                let field = &record[i];
                let v: f64 = field
                    .parse()
                    .with_context(|| format!("{}:{}: column {}: \"{field}\" is not a number", csv_path.display(), n + 2, header[i]))?;
                if k == 0 {
                    row[0] = v;
                } else {
                    row[i] = v;
                }
            }
            s.push_row(&index, &row);
        }
        for (t, message) in read_events_log(run_dir)? {
            s.push_event(t, &message);
        }
        Ok(s)
    }
}

/// A run folder's `events.log` as (time, message) lines; none when the file is missing.
pub fn read_events_log(run_dir: &Path) -> Result<Vec<(f64, String)>> {
    let log_path = run_dir.join("events.log");
    if !log_path.exists() {
        return Ok(Vec::new());
    }
    let text = crate::files::read_input(&log_path)?;
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let Some((t, message)) = line.trim_start().split_once(" s  ") else {
            bail!("{}:{}: expected \"<time> s  <message>\"", log_path.display(), n + 1);
        };
        let t: f64 = t.trim().parse().with_context(|| format!("{}:{}: \"{t}\" is not a time", log_path.display(), n + 1))?;
        out.push((t, message.to_string()));
    }
    Ok(out)
}
