//! A vessel's fix read from the run's CSV row: the columns of `timeseries.csv`, taken from the
//! same [`World::channel_values`] the row is written from, so the sentences and the CSV agree.
//!
//! | fix | columns (vessel `V`) |
//! |---|---|
//! | position | `V_x_m` (north), `V_y_m` (east) through the [`FlatEarth`] projection |
//! | SOG, COG | `V_speed_kn`; `V_psi_deg − V_drift_deg` (the drift is the angle from the course over the ground to the heading) |
//! | heading, rate of turn, heel | `V_psi_deg`, `60 · V_r_deg_s`, `V_phi_deg` |
//! | rudder / drives | the ship's `V_rudder_deg` (the single rudder); a tug's `V_<unit>_azimuth_deg` (the thrust direction, 0 ahead, + to starboard) |
//! | shafts, engines | `V_prop_rpm`; a tug's `V_<unit>_prop_rpm`, `V_<unit>_engine_rpm` |
//! | towline tension | `<line>_tension_A_N` or `_B_N`, the end at this vessel, for every line made fast to it |
//!
//! A tug's unit whose name has `stb`/`starboard` or `port` in it is on that side; of two units
//! named otherwise the first is the port one (as in `set_azimuth`); a unit alone is on the
//! centreline.

use tugsim_sim::towline::coupling::LineEnd;
use tugsim_sim::world::World;

use super::projection::FlatEarth;
use super::sentences::Fix;

/// Which side a drive is on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    Starboard,
    Port,
    Centre,
}

/// One drive (a tug's unit, or the ship's propeller and rudder).
#[derive(Clone, Debug, PartialEq)]
struct Drive {
    side: Side,
    /// NMEA shaft / engine number: 0 centreline, odd starboard, even port.
    number: u8,
    angle: Option<usize>,
    shaft_rpm: Option<usize>,
    engine_rpm: Option<usize>,
}

/// The columns of one vessel in the CSV row.
#[derive(Clone, Debug, PartialEq)]
pub struct VesselColumns {
    /// Vessel index in the world.
    pub index: usize,
    x: usize,
    y: usize,
    psi: usize,
    r: usize,
    phi: usize,
    speed: usize,
    drift: usize,
    drives: Vec<Drive>,
    tensions: Vec<usize>,
}

fn side_of(name: &str, k: usize, count: usize) -> Side {
    let n = name.to_ascii_lowercase();
    if n.contains("stb") || n.contains("starboard") {
        Side::Starboard
    } else if n.contains("port") {
        Side::Port
    } else if count == 2 {
        if k == 0 { Side::Port } else { Side::Starboard }
    } else {
        Side::Centre
    }
}

impl VesselColumns {
    /// The columns of vessel `index` among `names` (the CSV header); `None` if a body column
    /// is missing (not a vessel of this world).
    pub fn find(world: &World, names: &[String], index: usize) -> Option<Self> {
        let vessel = world.vessels().get(index)?;
        let at = |column: &str| names.iter().position(|n| *n == format!("{}_{column}", vessel.name));
        let own = vessel.channel_names();
        let units: Vec<String> =
            own.iter().filter_map(|c| c.strip_suffix("_azimuth_deg")).filter(|u| !u.ends_with("_cmd")).map(str::to_string).collect();
        let mut drives = Vec::new();
        if units.is_empty() {
            // A ship: one rudder and one propeller, on the centreline.
            let (angle, shaft_rpm) = (at("rudder_deg"), at("prop_rpm"));
            if angle.is_some() || shaft_rpm.is_some() {
                drives.push(Drive { side: Side::Centre, number: 0, angle, shaft_rpm, engine_rpm: at("engine_rpm") });
            }
        } else {
            let (mut odd, mut even) = (1u8, 2u8);
            for (k, u) in units.iter().enumerate() {
                let side = side_of(u, k, units.len());
                let counter = match side {
                    Side::Starboard => Some(&mut odd),
                    Side::Port => Some(&mut even),
                    Side::Centre => None,
                };
                let number = counter.map_or(0, |n| {
                    let this = *n;
                    *n = n.saturating_add(2);
                    this
                });
                drives.push(Drive {
                    side,
                    number,
                    angle: at(&format!("{u}_azimuth_deg")),
                    shaft_rpm: at(&format!("{u}_prop_rpm")),
                    engine_rpm: at(&format!("{u}_engine_rpm")),
                });
            }
        }
        let mut tensions = Vec::new();
        for line in world.towlines() {
            for (end, column) in [(&line.a, "tension_A_N"), (&line.b, "tension_B_N")] {
                if matches!(end, LineEnd::Vessel { index: i, .. } if *i == index)
                    && let Some(c) = names.iter().position(|n| *n == format!("{}_{column}", line.name))
                {
                    tensions.push(c);
                }
            }
        }
        Some(Self {
            index,
            x: at("x_m")?,
            y: at("y_m")?,
            psi: at("psi_deg")?,
            r: at("r_deg_s")?,
            phi: at("phi_deg")?,
            speed: at("speed_kn")?,
            drift: at("drift_deg")?,
            drives,
            tensions,
        })
    }

    /// The fix in the row `values` (the CSV's, `t_s` first).
    pub fn fix(&self, values: &[f64], projection: &FlatEarth, epoch_unix_s: i64) -> Fix {
        let v = |i: usize| values.get(i).copied().unwrap_or(f64::NAN);
        let (lat_deg, lon_deg) = projection.to_geo(v(self.x), v(self.y));
        let angle = |side: Side| self.drives.iter().find(|d| d.side == side).and_then(|d| d.angle).map(v);
        let (starboard_deg, port_deg) = match angle(Side::Starboard).or(angle(Side::Port)) {
            // A twin-drive vessel: each side in its field.
            Some(_) => (angle(Side::Starboard), angle(Side::Port)),
            // A single rudder (or drive) is the starboard field's ("starboard or single").
            None => (angle(Side::Centre), None),
        };
        let mut drives: Vec<&Drive> = self.drives.iter().collect();
        drives.sort_by_key(|d| d.number);
        Fix {
            epoch_unix_s,
            t_s: v(0),
            lat_deg,
            lon_deg,
            sog_kn: v(self.speed),
            cog_deg: v(self.psi) - v(self.drift),
            heading_deg: v(self.psi),
            rot_deg_min: 60.0 * v(self.r),
            starboard_deg,
            port_deg,
            shaft_rpm: drives.iter().filter_map(|d| d.shaft_rpm.map(|c| (d.number, v(c)))).collect(),
            engine_rpm: drives.iter().filter_map(|d| d.engine_rpm.map(|c| (d.number, v(c)))).collect(),
            tensions_n: self.tensions.iter().map(|&c| v(c)).collect(),
            heel_deg: v(self.phi),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sides_by_name_then_by_order() {
        assert_eq!(side_of("stbd", 0, 2), Side::Starboard);
        assert_eq!(side_of("Port", 1, 2), Side::Port);
        assert_eq!(side_of("a", 0, 2), Side::Port);
        assert_eq!(side_of("b", 1, 2), Side::Starboard);
        assert_eq!(side_of("main", 0, 1), Side::Centre);
    }
}
