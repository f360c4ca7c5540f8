//! The escort report's page: one HTML file with the report pages' style sheet inline and the
//! force diagrams as inline SVG (no script, nothing loaded). Sections: the tug, ship and line;
//! the tug's GZ-based heel angles; the envelope against speed; per speed the maxima with their
//! attitude, propulsion and line, the force diagram and the unstable equilibria; the assumptions
//! and the input files' own statement of their sources. Every text from a file is escaped.

use std::fmt::Write as _;

use serde_json::Value;
use tugsim_sim::escort::point::EscortPoint;

use super::{Limits, SpeedResult};
use crate::plot::PALETTE;
use crate::report::STYLE;
use crate::report::svg::{Dot, Group, ScatterChart, scatter_chart};
use crate::report::text::{esc, num};

fn f(v: &Value) -> String {
    v.as_f64().map_or("—".into(), num)
}

fn s(v: &Value) -> String {
    esc(v.as_str().unwrap_or(""))
}

/// A `<dl>` of facts.
fn facts(out: &mut String, rows: &[(&str, String)]) {
    out.push_str(r#"<dl class="facts">"#);
    for (k, v) in rows {
        let _ = write!(out, "<dt>{}</dt><dd>{v}</dd>", esc(k));
    }
    out.push_str("</dl>");
}

/// One row of the maxima table.
fn max_row(out: &mut String, what: &str, p: &Value) {
    if p.is_null() {
        let _ = write!(out, r#"<tr><th>{}</th><td colspan="13">no equilibrium</td></tr>"#, esc(what));
        return;
    }
    let stable = match (p["statically_stable"].as_bool(), p["dynamically_stable"].as_bool()) {
        (Some(true), Some(true)) => "yes",
        (Some(true), _) => "static only",
        _ => "no",
    };
    let exceeds: Vec<&str> = p["exceeds"].as_array().map(|a| a.iter().filter_map(Value::as_str).collect()).unwrap_or_default();
    let _ = write!(
        out,
        "<tr><th>{}</th><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{} / {}</td><td>{stable}</td><td>{}</td></tr>",
        esc(what),
        f(&p["force_t"]),
        f(&p["azimuth_deg"]),
        f(&p["propeller_rpm"]),
        f(&p["heel_deg"]),
        f(&p["drift_deg"]),
        f(&p["heading_rel_deg"]),
        f(&p["tension_t"]),
        p["tension_over_swl"].as_f64().map_or("—".into(), |x| format!("{:.0} %", 100.0 * x)),
        p["tension_over_mbl"].as_f64().map_or("—".into(), |x| format!("{:.0} %", 100.0 * x)),
        f(&p["line_angle_deg"]),
        f(&p["line_vertical_ship_deg"]),
        f(&p["line_vertical_tug_deg"]),
        if exceeds.is_empty() { "—".to_string() } else { exceeds.join(", ") },
    );
}

fn hover(p: &EscortPoint) -> String {
    format!(
        "azimuth {}°, {} rpm: steering {} t, braking {} t, heel {}°, tension {} t",
        num(p.azimuth_deg),
        num(p.propeller_rpm_cmd),
        num(p.steering_t),
        num(p.braking_t),
        num(p.heel_deg),
        num(p.tension_t)
    )
}

/// The force diagram of one speed: braking against steering force of the capability's points,
/// those inside the limits apart from those beyond them, the dynamically unstable ones ringed.
fn force_diagram(r: &SpeedResult, limits: &Limits) -> String {
    let pts = |keep: &dyn Fn(&EscortPoint) -> bool| -> Vec<(f64, f64, String)> {
        r.points.iter().filter(|p| p.in_capability() && keep(p)).map(|p| (p.braking_t, p.steering_t, hover(p))).collect()
    };
    let groups = vec![
        Group {
            label: "within the heel limit and SWL".into(),
            color: PALETTE[0],
            dot: Dot::Filled,
            points: pts(&|p| limits.exceeded(p).is_empty()),
        },
        Group {
            label: format!("beyond {:.0}° heel", limits.heel_deg),
            color: PALETTE[4],
            dot: Dot::Filled,
            points: pts(&|p| p.heel_deg.abs() > limits.heel_deg && p.tension_t <= limits.swl_t),
        },
        Group {
            label: format!("beyond SWL {:.0} t", limits.swl_t),
            color: PALETTE[1],
            dot: Dot::Cross,
            points: pts(&|p| p.tension_t > limits.swl_t),
        },
        Group { label: "dynamically unstable".into(), color: (0, 0, 0), dot: Dot::Ring, points: pts(&|p| !p.dynamically_stable) },
    ];
    scatter_chart(&ScatterChart {
        name: format!("Escort force diagram at {} kn", num(r.speed_kn)),
        x_label: "braking force on the ship [t]".into(),
        y_label: "steering force on the ship [t]".into(),
        groups,
    })
}

fn speed_section(out: &mut String, r: &SpeedResult, j: &Value, limits: &Limits) {
    let v = num(r.speed_kn);
    let _ = write!(out, r#"<section id="speed-{v}"><h2>{v} kn</h2>"#);
    let _ = write!(
        out,
        "<p>{} of {} swept points have an equilibrium; {} are in the escort capability, {} of them usable (within {}° heel and the SWL of {} t, and stable); {} are dynamically unstable, {} heel beyond the deck edge.</p>",
        j["equilibria"],
        j["points"],
        j["capability_points"],
        j["usable_points"],
        num(limits.heel_deg),
        num(limits.swl_t),
        j["unstable_equilibria"],
        j["beyond_deck_edge_points"]
    );
    out.push_str("<table><thead><tr><th></th><th>force [t]</th><th>azimuth [°]</th><th>rpm</th><th>heel [°]</th><th>drift [°]</th><th>heading rel. ship [°]</th><th>tension [t]</th><th>T / SWL</th><th>T / MBL</th><th>line bearing [°]</th><th>line vertical at ship / tug [°]</th><th>stable</th><th>exceeds</th></tr></thead><tbody>");
    max_row(out, "max steering, capability", &j["max_steering"]);
    max_row(out, "max braking, capability", &j["max_braking"]);
    max_row(out, "max steering, usable", &j["max_steering_usable"]);
    max_row(out, "max braking, usable", &j["max_braking_usable"]);
    out.push_str("</tbody></table>");
    out.push_str(r#"<p class="small">Line bearing: from the ship's towing point relative to her heading (180° right astern). Line vertical: + leaving the ship upwards / rising into the tug.</p>"#);
    let _ = write!(
        out,
        r#"<figure>{}<figcaption>Braking against steering force on the ship at {v} kn, every equilibrium of the escort capability (hover a point for its azimuth, rpm, heel and tension).</figcaption></figure>"#,
        force_diagram(r, limits)
    );
    let unstable = j["unstable_points"].as_array().map_or(&[][..], Vec::as_slice);
    if !unstable.is_empty() {
        out.push_str("<h3>Dynamically unstable equilibria</h3><table><thead><tr><th>azimuth [°]</th><th>rpm set-point</th><th>steering [t]</th><th>braking [t]</th><th>heel [°]</th><th>growth rate [1/s]</th><th>mode period [s]</th></tr></thead><tbody>");
        for u in unstable {
            let _ = write!(
                out,
                "<tr><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
                f(&u["azimuth_deg"]),
                f(&u["propeller_rpm_cmd"]),
                f(&u["steering_t"]),
                f(&u["braking_t"]),
                f(&u["heel_deg"]),
                f(&u["max_growth_rate_1_s"]),
                f(&u["critical_mode_period_s"])
            );
        }
        out.push_str("</tbody></table>");
    }
    out.push_str("</section>");
}

/// The whole page.
pub fn page(report: &Value, results: &[SpeedResult], limits: &Limits) -> String {
    let (tug, ship, line) = (&report["tug"], &report["ship"], &report["line"]);
    let mut out = String::new();
    let _ = write!(
        out,
        r#"<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><title>Escort report: {}</title><style>{STYLE}</style></head><body><main>"#,
        s(&tug["type_name"])
    );
    let _ = write!(out, r#"<p class="kicker">tugsim escort report</p><h1>Escort capability of {}</h1>"#, s(&tug["type_name"]));
    facts(
        &mut out,
        &[
            ("Tug", format!("{} ({})", s(&tug["type_name"]), s(&tug["file"]))),
            ("Bollard pull (model)", format!("{} t", f(&tug["bollard_pull_t"]))),
            ("Escorted ship", format!("{} ({}), L<sub>pp</sub> {} m", s(&ship["type_name"]), s(&ship["file"]), f(&ship["lpp_m"]))),
            (
                "Towline",
                format!(
                    "{} ({}), {} m; MBL {} t, SWL {} t, design force {} t",
                    s(&line["name"]),
                    s(&line["file"]),
                    f(&line["length_m"]),
                    f(&line["mbl_t"]),
                    f(&line["swl_t"]),
                    f(&line["design_force_t"])
                ),
            ),
            ("Speeds", results.iter().map(|r| format!("{} kn", num(r.speed_kn))).collect::<Vec<_>>().join(", ")),
        ],
    );
    out.push_str("<h2>Heel limits of the tug</h2>");
    facts(
        &mut out,
        &[
            ("Escort heel limit (tug file)", format!("{}°", f(&tug["escort_heel_limit_deg"]))),
            ("GZ-based heel limit", format!("{}° (the smaller of the angle of largest GZ and downflooding)", f(&tug["gz_heel_limit_deg"]))),
            ("Deck-edge immersion", format!("{}°", f(&tug["deck_edge_deg"]))),
            ("Transverse metacentric height", format!("{} m", f(&tug["gm_t_m"]))),
            ("Largest GZ", format!("{} m at {}°", f(&tug["max_gz_m"]), f(&tug["angle_of_max_gz_deg"]))),
            ("Downflooding", format!("{}° ({})", f(&tug["downflooding_deg"]), s(&tug["downflooding_point"]))),
            ("Vanishing stability", format!("{}°", f(&tug["vanishing_stability_deg"]))),
        ],
    );
    out.push_str("<h2>Envelope against speed</h2><table><thead><tr><th>speed [kn]</th><th>max steering [t]</th><th>max braking [t]</th><th>max steering usable [t]</th><th>max braking usable [t]</th><th>capability points</th><th>usable</th><th>unstable</th></tr></thead><tbody>");
    let empty = Vec::new();
    let speeds = report["speeds"].as_array().unwrap_or(&empty);
    for j in speeds {
        let _ = write!(
            out,
            "<tr><td class=\"num\"><a href=\"#speed-{}\">{}</a></td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
            f(&j["speed_kn"]),
            f(&j["speed_kn"]),
            f(&j["max_steering"]["force_t"]),
            f(&j["max_braking"]["force_t"]),
            f(&j["max_steering_usable"]["force_t"]),
            f(&j["max_braking_usable"]["force_t"]),
            j["capability_points"],
            j["usable_points"],
            j["unstable_equilibria"]
        );
    }
    out.push_str("</tbody></table>");
    for (r, j) in results.iter().zip(speeds) {
        speed_section(&mut out, r, j, limits);
    }
    out.push_str("<h2>Assumptions</h2><ul>");
    for a in report["assumptions"].as_array().unwrap_or(&empty) {
        let _ = write!(out, "<li>{}</li>", s(a));
    }
    let _ = write!(out, "</ul><p>Equations: {}.</p>", s(&report["equations"]));
    out.push_str(
        "<h2>Model sources</h2><p>Each input file's own account of where its data come from ([S] source, [D] derived, [A] assumption).</p>",
    );
    for (what, j) in [("Tug", tug), ("Ship", ship), ("Towline", line)] {
        let _ = write!(out, "<details><summary>{what}: {}</summary><pre>{}</pre></details>", s(&j["file"]), s(&j["sources"]));
    }
    let _ =
        writeln!(out, "<footer>{} · written by tugsim {}</footer></main></body></html>", s(&report["format"]), env!("CARGO_PKG_VERSION"));
    out
}
