//! The retake section: when the assessment says it branched off an earlier attempt
//! (`branch_of`), the parent folder's `assessment.json` side by side with this one, criterion by
//! criterion (value and verdict), and the score difference. A parent folder that is missing, or
//! has no readable assessment, is said in the section instead of failing the report.

use std::fmt::Write as _;
use std::path::Path;

use super::assessment::{Assessment, BranchOf, Criterion, parent_dir, read_assessment};
use super::html::verdict_span;
use super::text::{esc, num, signed, with_unit};

/// The retake section, or `None` when the attempt is not a retake.
pub fn section(run_dir: &Path, a: &Assessment, dt_s: Option<f64>) -> Option<String> {
    let branch = a.branch_of.as_ref()?;
    let mut out = String::from(r#"<section id="retake"><h2>Retake</h2>"#);
    let _ = write!(out, "<p>This attempt retakes <code>{}</code>{}.</p>", esc(&branch.run), from_step(branch, dt_s));
    match parent_dir(run_dir, branch) {
        None => out.push_str(r#"<p class="notice">The parent attempt's run folder was not found, so there is no comparison.</p>"#),
        Some(dir) => match read_assessment(&dir) {
            Ok(parent) => comparison(&mut out, &parent, a),
            Err(e) => {
                let name = dir.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
                let why = format!("{e:#}").replace(&dir.display().to_string(), &name);
                let _ = write!(out, r#"<p class="notice">No comparison: the parent's assessment cannot be read ({}).</p>"#, esc(&why));
            }
        },
    }
    out.push_str("</section>");
    Some(out)
}

fn from_step(branch: &BranchOf, dt_s: Option<f64>) -> String {
    match (branch.step, dt_s) {
        (Some(step), Some(dt)) => format!(" from its step {step} (t = {:.1} s)", step as f64 * dt),
        (Some(step), None) => format!(" from its step {step}"),
        _ => String::new(),
    }
}

fn value_cell(c: Option<&Criterion>) -> (String, String) {
    match c {
        Some(c) => (esc(&with_unit(c.value, &c.unit)), verdict_span(c.passed)),
        None => ("—".into(), "—".into()),
    }
}

fn comparison(out: &mut String, parent: &Assessment, this: &Assessment) {
    out.push_str(r#"<table><thead><tr><th>Criterion</th><th>Parent value</th><th>Parent</th><th>This value</th><th>This attempt</th><th>Change</th></tr></thead><tbody>"#);
    let mut ids: Vec<&str> = this.criteria.iter().map(|c| c.id.as_str()).collect();
    ids.extend(parent.criteria.iter().map(|c| c.id.as_str()).filter(|id| !this.criteria.iter().any(|c| c.id == *id)));
    for id in ids {
        let p = parent.criteria.iter().find(|c| c.id == id);
        let t = this.criteria.iter().find(|c| c.id == id);
        let change = match (p.and_then(|c| c.value), t.and_then(|c| c.value)) {
            (Some(a), Some(b)) => {
                let unit = t.map_or("", |c| c.unit.as_str());
                if unit.is_empty() { signed(b - a) } else { format!("{} {}", signed(b - a), esc(unit)) }
            }
            _ => "—".into(),
        };
        let (pv, pp) = value_cell(p);
        let (tv, tp) = value_cell(t);
        let _ = write!(
            out,
            r#"<tr><td><strong>{}</strong></td><td class="num">{pv}</td><td>{pp}</td><td class="num">{tv}</td><td>{tp}</td><td class="num">{change}</td></tr>"#,
            esc(id)
        );
    }
    let score = |a: &Assessment| a.score.map_or_else(|| "—".to_string(), num);
    let diff = match (parent.score, this.score) {
        (Some(p), Some(t)) => signed(t - p),
        _ => "—".into(),
    };
    let _ = write!(
        out,
        r#"<tr><th>Score</th><td class="num">{}</td><td>{}</td><td class="num">{}</td><td>{}</td><td class="num"><strong>{diff}</strong></td></tr></tbody></table>"#,
        score(parent),
        verdict_span(parent.passed),
        score(this),
        verdict_span(this.passed)
    );
}
