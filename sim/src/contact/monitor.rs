//! Contact bookkeeping between steps: which pairs touch, the episodes (first touch to
//! separation) with their closing speed and peak force, the events they raise and the run's
//! contact statistics. Evaluated once per completed step at the new state, outside the
//! derivative.

use super::PairContact;

/// `CONTACT tanker–tug 1.8 m/s closing, 240 t`.
fn contact_message(names: (&str, &str), e: &Episode) -> String {
    format!("CONTACT {}–{} {:.1} m/s closing, {:.0} t", names.0, names.1, e.closing_at_touch_m_s, crate::units::n_to_tonnes(e.peak_force_n))
}

/// One pair's episode state.
#[derive(Clone, Debug, Default, PartialEq)]
struct Episode {
    touching: bool,
    closing_at_touch_m_s: f64,
    peak_force_n: f64,
    reported: bool,
    collision_reported: bool,
}

/// Contact statistics of a run (summary keys `contacts`, `max_contact_force_t`,
/// `max_closing_speed_m_s`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactStats {
    /// Number of contact episodes.
    pub contacts: u64,
    /// Number of episodes that compressed a fender beyond its limit.
    pub collisions: u64,
    /// Largest normal force over the run [N].
    pub max_force_n: f64,
    /// Largest closing speed at a first touch [m/s].
    pub max_closing_speed_m_s: f64,
}

/// The monitor of every pair of a world.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ContactMonitor {
    episodes: Vec<((usize, usize), Episode)>,
    /// Statistics so far.
    pub stats: ContactStats,
}

impl ContactMonitor {
    /// Records the contact of pair (i, j) at the end of a step; returns event messages.
    /// `names` are the two vessels' names.
    pub fn observe(&mut self, pair: (usize, usize), names: (&str, &str), c: &PairContact) -> Vec<String> {
        let at = match self.episodes.iter().position(|(p, _)| *p == pair) {
            Some(k) => k,
            None => {
                self.episodes.push((pair, Episode::default()));
                self.episodes.len() - 1
            }
        };
        let e = &mut self.episodes[at].1;
        let mut events = Vec::new();
        let tonnes = crate::units::n_to_tonnes;
        if c.points_touching == 0 {
            if e.touching && !e.reported {
                events.push(contact_message(names, e));
            }
            *e = Episode::default();
            return events;
        }
        if !e.touching {
            e.touching = true;
            e.closing_at_touch_m_s = c.closing_speed_m_s.max(0.0);
            self.stats.contacts += 1;
            self.stats.max_closing_speed_m_s = self.stats.max_closing_speed_m_s.max(e.closing_at_touch_m_s);
        }
        e.closing_at_touch_m_s = e.closing_at_touch_m_s.max(c.closing_speed_m_s);
        self.stats.max_closing_speed_m_s = self.stats.max_closing_speed_m_s.max(e.closing_at_touch_m_s);
        e.peak_force_n = e.peak_force_n.max(c.normal_force_n);
        self.stats.max_force_n = self.stats.max_force_n.max(c.normal_force_n);
        // The impact peaks when the compression stops growing.
        if !e.reported && c.closing_speed_m_s <= 0.0 {
            e.reported = true;
            events.push(contact_message(names, e));
        }
        if !e.collision_reported && c.max_limit_fraction > 1.0 {
            e.collision_reported = true;
            self.stats.collisions += 1;
            events.push(format!(
                "COLLISION {}–{} at {:.1} m/s closing: a fender is compressed beyond its limit ({:.0} % of it), {:.0} t",
                names.0,
                names.1,
                e.closing_at_touch_m_s,
                100.0 * c.max_limit_fraction,
                tonnes(c.normal_force_n)
            ));
        }
        events
    }
}
