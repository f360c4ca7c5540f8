//! The exercise report (`tugsim report RUN_DIR`): one self-contained HTML file,
//! `RUN_DIR/report.html`, that an instructor can mail — the verdict and score, the brief, the
//! criteria with the instructor's overrides, the comparison with the parent attempt of a retake,
//! the track of the vessels, the line tension, tug heel and steering/braking force against time
//! with the criteria's thresholds and breaches, and the event timeline. The style sheet is
//! inline and the charts are inline SVG: no script, no font, no image, no link to load.
//!
//! Read from the run folder: `assessment.json` and `timeseries.csv` (required: a missing or
//! malformed one is an error naming the file), `events.log`, `run.json` and `summary.json`
//! (optional). Long series are thinned to the charts' pixel width, so a two-hour run stays a
//! small file.

mod assessment;
mod channels;
mod charts;
mod decimate;
mod html;
pub(crate) use html::STYLE;
mod retake;
mod run_files;
pub(crate) mod svg;
pub(crate) mod text;
mod timeseries;

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};

use assessment::{EventKind, read_assessment};
use channels::Layout;
use run_files::RunFiles;

/// File name of the report in the run folder.
pub const REPORT_FILE: &str = "report.html";

/// Writes `run_dir/report.html` (through a temporary file and a rename) and returns its path.
pub fn write_report(run_dir: &Path) -> Result<PathBuf> {
    if !run_dir.is_dir() {
        bail!("{}: not a run folder", run_dir.display());
    }
    let a = read_assessment(run_dir)?;
    let csv = run_dir.join("timeseries.csv");
    if !csv.exists() {
        bail!("{}: missing (the report draws the run's time series)", csv.display());
    }
    let header = timeseries::read_header(&csv)?;
    let layout = Layout::of(&header);
    let cols = timeseries::read_columns(&csv, &charts::wanted_columns(&header, &layout, &a.criteria))?;
    let files = RunFiles::read(run_dir);

    let mut events: Vec<(usize, f64, EventKind, String)> = a.events.iter().map(|e| (0, e.t_s, e.kind, e.message.clone())).collect();
    let mut events_note = None;
    if events.is_empty() && !files.log.is_empty() {
        events = files.log.iter().map(|(t, m)| (0, *t, EventKind::Other, m.clone())).collect();
        events_note = Some("The assessment lists no events: these are the lines of the run's events.log.".to_string());
    }
    events.sort_by(|x, y| x.1.total_cmp(&y.1));
    for (i, e) in events.iter_mut().enumerate() {
        e.0 = i + 1;
    }

    let t_range = charts::time_range(&cols);
    let page = html::Page {
        run_name: run_dir.canonicalize().ok().and_then(|p| p.file_name().map(|n| n.to_string_lossy().into_owned())).unwrap_or_default(),
        assessment: &a,
        files: &files,
        retake: retake::section(run_dir, &a, files.dt_s),
        track: charts::track(&cols, &layout, &files.outlines, files.outlines_missing.as_deref()),
        charts: charts::time_charts(&header, &cols, &layout, &a),
        timeline: svg::timeline(t_range, &events),
        events,
        events_note,
    };
    let out = run_dir.join(REPORT_FILE);
    crate::files::write_atomic(&out, html::page(&page).as_bytes())?;
    Ok(out)
}
