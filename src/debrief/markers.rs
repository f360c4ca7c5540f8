//! The debrief's markers: faults, alarms, contacts, exercise triggers and criterion breaches on
//! the timeline. An exercise attempt's come from its `assessment.json` (which lists them with
//! the breaches); any other run's from its `events.log`, sorted by the same rules
//! ([`event_kind`]). Commands are not markers: the event log lists them.

use tugsim_ui::{Marker, MarkerKind};

use super::timeline::Timeline;
use crate::exercise::assessment::event_kind;

fn kind_of(kind: &str) -> Option<MarkerKind> {
    Some(match kind {
        "fault" => MarkerKind::Fault,
        "alarm" => MarkerKind::Alarm,
        "contact" => MarkerKind::Contact,
        "breach" => MarkerKind::Breach,
        "trigger" => MarkerKind::Trigger,
        _ => return None,
    })
}

/// The markers of a timeline, in time order.
pub fn markers(t: &Timeline) -> Vec<Marker> {
    let mut out: Vec<Marker> = match &t.assessment {
        Some(a) => {
            a.events.iter().filter_map(|e| kind_of(&e.kind).map(|k| Marker { t_s: e.t_s, kind: k, label: e.message.clone() })).collect()
        }
        None => {
            t.events.iter().filter_map(|(ts, m)| kind_of(event_kind(m)).map(|k| Marker { t_s: *ts, kind: k, label: m.clone() })).collect()
        }
    };
    out.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    out
}
