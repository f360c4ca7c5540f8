//! The trainer's event log: the last [`EVENT_TAIL`] lines, each with its [`LogKind`], and lever
//! movements coalesced.
//!
//! The run folder's `events.log` and the journal in `run.json` keep every command the model
//! applied (the replay needs each one); the log the trainer shows would scroll the faults away
//! with one line per lever step. Here a lever command (azimuth, throttle, winch speed) that
//! follows another on the same lever within [`SETTLE_S`] of sim time updates that lever's line
//! in place instead of adding one: a movement reads as one line, e.g.
//! "tug: port drive azimuth 45° (from 3°)", stamped when the lever last moved.

use std::collections::VecDeque;

use tugsim_sim::command::{Command, WinchAction};
use tugsim_ui::{LogKind, LogLine};

use super::snapshot::EVENT_TAIL;

/// Longest pause between two commands of one lever movement [sim s].
pub const SETTLE_S: f64 = 1.5;

/// A lever whose commands are coalesced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Lever {
    Azimuth(usize),
    Throttle(usize),
    WinchSpeed,
}

/// The lever a command moves and the value it sets, in words; `None` for other commands.
fn lever_of(command: &Command) -> Option<(Lever, String)> {
    match command {
        Command::SetAzimuth { unit, deg, .. } => Some((Lever::Azimuth(*unit), format!("{deg:.0}°"))),
        Command::SetThrottle { unit, frac, .. } => Some((Lever::Throttle(*unit), format!("{:.0} %", frac * 100.0))),
        Command::Winch { action: WinchAction::PayOut { speed_m_s }, .. } => Some((Lever::WinchSpeed, format!("out {speed_m_s:.2} m/s"))),
        Command::Winch { action: WinchAction::HeaveIn { speed_m_s }, .. } => Some((Lever::WinchSpeed, format!("in {speed_m_s:.2} m/s"))),
        _ => None,
    }
}

/// The kind of a command's log line.
pub fn command_kind(command: &Command) -> LogKind {
    match command {
        Command::Fail { .. } | Command::Restore { .. } => LogKind::Fault,
        _ => LogKind::Command,
    }
}

/// A lever movement still open for coalescing.
#[derive(Clone, Debug)]
struct Movement {
    lever: Lever,
    /// Id of its line.
    line: u64,
    /// The value when the movement started.
    from: String,
    /// Sim time of its last command [s].
    last_t: f64,
}

/// The last event-log lines.
#[derive(Default)]
pub struct EventTail {
    lines: VecDeque<(u64, LogLine)>,
    next_id: u64,
    open: Vec<Movement>,
    /// Revision: grows with every line added or updated.
    pub revision: u64,
}

impl EventTail {
    /// Adds a line.
    pub fn push(&mut self, t: f64, kind: LogKind, text: String) {
        self.push_line(LogLine::new(t, kind, text));
    }

    fn push_line(&mut self, line: LogLine) -> u64 {
        if self.lines.len() >= EVENT_TAIL {
            self.lines.pop_front();
        }
        let id = self.next_id;
        self.next_id += 1;
        self.lines.push_back((id, line));
        self.revision += 1;
        id
    }

    /// Adds the line of a command the model applied at sim time `t`: a lever command continues
    /// the lever's open movement (its line is updated and moved to the end), anything else is a
    /// line of its own.
    pub fn command(&mut self, t: f64, command: &Command) {
        let text = command.describe();
        let Some((lever, value)) = lever_of(command) else {
            self.push(t, command_kind(command), text);
            return;
        };
        self.open.retain(|m| t - m.last_t <= SETTLE_S);
        let open = self.open.iter().position(|m| m.lever == lever);
        if let Some(k) = open
            && let Some(pos) = self.lines.iter().position(|(id, _)| *id == self.open[k].line)
        {
            let _ = self.lines.remove(pos);
            let line = LogLine::new(t, LogKind::Command, format!("{text} (from {})", self.open[k].from));
            let id = self.push_line(line);
            let m = &mut self.open[k];
            (m.last_t, m.line) = (t, id);
            return;
        }
        self.open.retain(|m| m.lever != lever);
        let line = self.push_line(LogLine::new(t, LogKind::Command, text));
        self.open.push(Movement { lever, line, from: value, last_t: t });
    }

    /// The lines, oldest first.
    pub fn lines(&self) -> impl ExactSizeIterator<Item = &LogLine> {
        self.lines.iter().map(|(_, l)| l)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn azimuth(unit: usize, deg: f64) -> Command {
        Command::SetAzimuth { vessel: "tug".into(), unit, deg }
    }

    #[test]
    fn a_lever_movement_is_one_line_and_faults_stay_visible() {
        let mut tail = EventTail::default();
        let fault = Command::Fail { fault: tugsim_sim::command::Fault::TowlineBreak { line: "towline".into() } };
        tail.command(1.0, &fault);
        // 200 steps of 3° a tenth of a second apart on the port drive, the starboard one too.
        for k in 1..=200 {
            let t = 2.0 + 0.1 * f64::from(k);
            tail.command(t, &azimuth(0, 3.0 * f64::from(k)));
            tail.command(t, &azimuth(1, -3.0 * f64::from(k)));
        }
        let lines: Vec<_> = tail.lines().cloned().collect();
        assert_eq!(lines.len(), 3, "{lines:?}");
        assert_eq!(lines[0].kind, LogKind::Fault);
        assert_eq!(lines[1].text, "tug: port drive azimuth 600° (from 3°)");
        assert_eq!(lines[2].text, "tug: starboard drive azimuth -600° (from -3°)");
        assert!((lines[1].t_s - 22.0).abs() < 1e-9, "stamped when the lever last moved");
        // After a pause longer than the settle time, a new movement is a new line.
        tail.command(30.0, &azimuth(0, 10.0));
        assert_eq!(tail.lines().count(), 4);
        assert_eq!(tail.lines().last().map(|l| l.text.as_str()), Some("tug: port drive azimuth 10°"));
    }
}
