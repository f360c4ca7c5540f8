//! The report page: one HTML file with its style sheet inline and its charts as inline SVG, no
//! script and no reference to anything outside it, so it can be mailed and opened anywhere (and
//! printed). Sections: the header (exercise, trainee, date, verdict, score, the notice when the
//! criteria are not validated), the brief, the criteria, the retake comparison, the track, the
//! time charts and the events. Every text from a file is escaped.

use std::fmt::Write as _;

use super::assessment::{Assessment, Criterion, EventKind};
use super::charts::Figure;
use super::run_files::RunFiles;
use super::svg::{hex, kind_rgb};
use super::text::{esc, num, time_s, utc, verdict, with_unit};

/// Most `events.log` lines copied into the report.
const MAX_LOG_LINES: usize = 5000;

/// The report pages' style sheet (also the escort report's).
pub(crate) const STYLE: &str = r#"
:root { --pass: #0a7a3d; --fail: #b3261e; }
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", Arial, sans-serif; color: #1b1b1b; margin: 0; background: #fff; }
main { max-width: 1000px; margin: 0 auto; padding: 24px; }
h1 { font-size: 24px; margin: 0 0 8px; }
h2 { font-size: 18px; border-bottom: 2px solid #ddd; padding-bottom: 4px; margin: 32px 0 10px; }
h3 { font-size: 15px; margin: 14px 0 4px; }
.kicker { font-size: 12px; letter-spacing: .08em; text-transform: uppercase; color: #666; margin: 0; }
.verdict { display: inline-block; font-weight: 700; font-size: 20px; padding: 3px 14px; border-radius: 4px; color: #fff; margin-right: 12px; }
.verdict.pass { background: var(--pass); } .verdict.fail { background: var(--fail); }
.score { font-size: 18px; font-weight: 600; vertical-align: middle; }
.v-pass { color: var(--pass); font-weight: 700; } .v-fail { color: var(--fail); font-weight: 700; }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 2px 16px; margin: 12px 0; }
dl.facts dt { color: #555; } dl.facts dd { margin: 0; }
.notice { border-left: 5px solid #e69f00; background: #fff6e0; padding: 8px 12px; margin: 12px 0; }
table { border-collapse: collapse; width: 100%; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 4px 6px; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; white-space: nowrap; }
.small { font-size: 12px; color: #555; }
.chip { display: inline-block; width: 10px; height: 10px; border-radius: 2px; margin-right: 5px; }
figure { margin: 18px 0; break-inside: avoid; }
figcaption { font-size: 12px; color: #555; margin-top: 2px; }
svg.chart { width: 100%; height: auto; display: block; }
svg text { font-family: inherit; }
.tick { font-size: 11px; fill: #333; } .axis, .legend { font-size: 12px; fill: #222; } .mark { font-size: 10.5px; }
.halo { paint-order: stroke; stroke: #fff; stroke-width: 3px; stroke-linejoin: round; }
details pre { max-height: 420px; overflow: auto; background: #f7f7f7; padding: 8px; font-size: 12px; }
footer { margin-top: 36px; font-size: 11px; color: #777; }
@media print { main { max-width: none; padding: 0; } h2 { break-after: avoid; } details pre { max-height: none; } }
"#;

/// Everything on the page.
pub struct Page<'a> {
    /// The run folder's name (not its path: the report travels).
    pub run_name: String,
    /// The assessment.
    pub assessment: &'a Assessment,
    /// The run folder's other files.
    pub files: &'a RunFiles,
    /// The retake section, when this attempt is a retake.
    pub retake: Option<String>,
    /// The track.
    pub track: Figure,
    /// The time charts.
    pub charts: Vec<Figure>,
    /// The event timeline (SVG).
    pub timeline: String,
    /// The events: number, time, kind, message.
    pub events: Vec<(usize, f64, EventKind, String)>,
    /// Said above the event table (where the events come from).
    pub events_note: Option<String>,
}

/// A verdict in a table cell.
pub fn verdict_span(passed: bool) -> String {
    format!(r#"<span class="{}">{}</span>"#, if passed { "v-pass" } else { "v-fail" }, verdict(passed))
}

fn list(out: &mut String, heading: &str, items: &[String]) {
    if items.is_empty() {
        return;
    }
    let _ = write!(out, "<h3>{heading}</h3><ul>");
    for i in items {
        let _ = write!(out, "<li>{}</li>", esc(i));
    }
    out.push_str("</ul>");
}

fn header(out: &mut String, p: &Page<'_>) {
    let a = p.assessment;
    let _ = write!(out, r#"<header><p class="kicker">Exercise report</p><h1>{}</h1>"#, esc(&a.exercise));
    let class = if a.passed { "pass" } else { "fail" };
    let _ = write!(out, r#"<div><span class="verdict {class}">{}</span>"#, verdict(a.passed));
    if let Some(s) = a.score {
        let _ = write!(out, r#"<span class="score">Score {}</span>"#, num(s));
    }
    let passed = a.criteria.iter().filter(|c| c.passed).count();
    let _ = write!(out, r#" <span class="small">{passed} of {} criteria passed</span></div>"#, a.criteria.len());
    out.push_str(r#"<dl class="facts">"#);
    let trainee = a.trainee.as_deref().map_or_else(|| "not named".to_string(), esc);
    let _ = write!(out, "<dt>Trainee</dt><dd>{trainee}</dd>");
    if let Some(t) = &a.started_utc {
        let _ = write!(out, "<dt>Date</dt><dd>{}</dd>", esc(&utc(t)));
    }
    let completed = if a.completed { "yes" } else { "no: the exercise stopped before its end" };
    let _ = write!(out, "<dt>Completed</dt><dd>{completed}</dd>");
    let mut run = format!("<code>{}</code>", esc(&p.run_name));
    if let Some(s) = &p.files.scenario {
        let _ = write!(run, ": {}", esc(s));
    }
    if let Some(t) = p.files.simulated_s {
        let _ = write!(run, ", {} simulated", time_s(t));
    }
    let _ = write!(out, "<dt>Run</dt><dd>{run}</dd>");
    if let Some(f) = &a.exercise_file {
        let sha = a.exercise_sha256.as_deref().map_or_else(String::new, |s| {
            let short: String = s.chars().take(16).collect();
            format!(r#" <span class="small">SHA-256 {}…</span>"#, esc(&short))
        });
        let _ = write!(out, "<dt>Exercise file</dt><dd><code>{}</code>{sha}</dd>", esc(f));
    }
    out.push_str("</dl>");
    if a.validated {
        out.push_str(r#"<p class="small">The criteria were validated by an instructor.</p>"#);
    } else {
        out.push_str(
            r#"<p class="notice"><strong>Criteria not validated by an instructor.</strong> The verdicts and the score are computed automatically from the simulation. STCW Code A-I/12 asks that automatic assessment be used with caution: a qualified assessor should review them before they count.</p>"#,
        );
    }
    out.push_str("</header>");
}

fn brief(out: &mut String, a: &Assessment) {
    let b = &a.brief;
    out.push_str(r#"<section id="brief"><h2>Brief</h2>"#);
    if !b.title.is_empty() {
        let _ = write!(out, "<h3>{}</h3>", esc(&b.title));
    }
    if !b.summary.is_empty() {
        let _ = write!(out, "<p>{}</p>", esc(&b.summary));
    }
    list(out, "Objectives", &b.objectives);
    list(out, "Conditions", &b.conditions);
    list(out, "Limits", &b.limits);
    out.push_str("</section>");
}

fn criterion_row(out: &mut String, c: &Criterion) {
    let mut about = format!("<strong>{}</strong>", esc(&c.id));
    if !c.description.is_empty() {
        let _ = write!(about, "<br>{}", esc(&c.description));
    }
    let details: Vec<String> = [Some(c.quantity.as_str()).filter(|q| !q.is_empty()), c.phase.as_deref(), c.channel.as_deref()]
        .into_iter()
        .flatten()
        .map(esc)
        .collect();
    if !details.is_empty() {
        let _ = write!(about, r#"<br><span class="small">{}</span>"#, details.join(" · "));
    }
    let threshold = c.threshold.map_or_else(|| "—".to_string(), |t| format!("{} {}", c.comparison.symbol(), with_unit(Some(t), &c.unit)));
    let fin = match &c.override_ {
        Some(o) => {
            let by = if o.by.is_empty() { String::new() } else { format!(" by {}", esc(&o.by)) };
            let remark = if o.remark.is_empty() { String::new() } else { format!(": {}", esc(&o.remark)) };
            format!(r#"{}<br><span class="small">overridden to {}{by}{remark}</span>"#, verdict_span(c.passed), verdict(o.passed))
        }
        None => verdict_span(c.passed),
    };
    let breach = c.first_breach_s.map_or_else(|| "never".to_string(), time_s);
    let _ = write!(
        out,
        r#"<tr><td>{about}</td><td class="num">{}</td><td class="num">{}</td><td class="num">{}</td><td>{}</td><td>{fin}</td><td class="num">{breach}</td></tr>"#,
        esc(&with_unit(c.value, &c.unit)),
        esc(&threshold),
        c.weight.map_or_else(|| "—".to_string(), num),
        verdict_span(c.automatic_passed),
    );
}

fn criteria(out: &mut String, a: &Assessment) {
    out.push_str(r#"<section id="criteria"><h2>Criteria</h2><table><thead><tr><th>Criterion</th><th>Value</th><th>Threshold</th><th>Weight</th><th>Automatic</th><th>Final</th><th>First breach</th></tr></thead><tbody>"#);
    for c in &a.criteria {
        criterion_row(out, c);
    }
    out.push_str("</tbody></table></section>");
}

fn figure(out: &mut String, f: &Figure) {
    out.push_str("<figure>");
    if !f.title.is_empty() {
        let _ = write!(out, "<h3>{}</h3>", esc(&f.title));
    }
    let _ = write!(out, "{}<figcaption>{}</figcaption></figure>", f.svg, f.caption);
}

fn events(out: &mut String, p: &Page<'_>) {
    out.push_str(r#"<section id="events"><h2>Events</h2>"#);
    out.push_str(&p.timeline);
    if let Some(n) = &p.events_note {
        let _ = write!(out, r#"<p class="small">{}</p>"#, esc(n));
    }
    if !p.events.is_empty() {
        out.push_str(r#"<table><thead><tr><th>#</th><th>Time</th><th>Kind</th><th>Event</th></tr></thead><tbody>"#);
        for (n, t, kind, message) in &p.events {
            let _ = write!(
                out,
                r#"<tr><td class="num">{n}</td><td class="num">{}</td><td><span class="chip" style="background:{}"></span>{}</td><td>{}</td></tr>"#,
                time_s(*t),
                hex(kind_rgb(*kind)),
                kind.name(),
                esc(message)
            );
        }
        out.push_str("</tbody></table>");
    }
    if !p.files.log.is_empty() {
        let n = p.files.log.len();
        let _ = write!(out, "<details><summary>The run's events.log ({n} lines)</summary><pre>");
        for (t, m) in p.files.log.iter().take(MAX_LOG_LINES) {
            let _ = writeln!(out, "{t:10.2} s  {}", esc(m));
        }
        if n > MAX_LOG_LINES {
            let _ = writeln!(out, "… {} more lines in events.log", n - MAX_LOG_LINES);
        }
        out.push_str("</pre></details>");
    }
    out.push_str("</section>");
}

/// The whole page.
pub fn page(p: &Page<'_>) -> String {
    let a = p.assessment;
    let mut title = format!("Exercise report: {}", a.exercise);
    if let Some(t) = &a.trainee {
        let _ = write!(title, " — {t}");
    }
    let mut out = String::with_capacity(256 * 1024);
    let _ = write!(
        out,
        r#"<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><title>{}</title><style>{STYLE}</style></head><body><main>"#,
        esc(&title)
    );
    header(&mut out, p);
    brief(&mut out, a);
    criteria(&mut out, a);
    if let Some(r) = &p.retake {
        out.push_str(r);
    }
    out.push_str(r#"<section id="track"><h2>Track</h2>"#);
    figure(&mut out, &p.track);
    out.push_str(r#"</section><section id="charts"><h2>Time histories</h2>"#);
    for f in &p.charts {
        figure(&mut out, f);
    }
    if p.charts.is_empty() {
        out.push_str(r#"<p class="small">The time series has no line, heel or criterion channel to chart.</p>"#);
    }
    out.push_str("</section>");
    events(&mut out, p);
    let _ = writeln!(
        out,
        "<footer>Written by tugsim {} from the run folder's assessment.json, timeseries.csv, events.log, run.json and summary.json. Self-contained: no script, no external file.</footer></main></body></html>",
        env!("CARGO_PKG_VERSION")
    );
    out
}
