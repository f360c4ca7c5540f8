//! The NMEA 0183 sentences of one vessel at one instant, written with `nmea-kit`.
//!
//! | sentence | talker | fields (resolution) |
//! |---|---|---|
//! | `RMC` | position | UTC time (0.01 s), status `A`, latitude and longitude (0.00001′), SOG (0.1 kn), COG true (0.1°), date, no variation, mode `S` (simulator), navigational status `V` (none given) |
//! | `GGA` | position | UTC time, latitude, longitude, quality `8` (simulation), 12 satellites and HDOP 1.0 (placeholders, so that receivers take the fix), altitude 0.0 m |
//! | `VTG` | position | COG true (0.1°), no magnetic course, SOG (0.1 kn, 0.1 km/h), mode `S` |
//! | `HDT` | instruments | true heading (0.1°) |
//! | `ROT` | instruments | rate of turn (0.1 °/min, − bow to port), `A` |
//! | `RSA` | instruments | starboard (or single) and port angle (0.1°), `A`; a vessel with one rudder gives only the first |
//! | `RPM` | instruments | one per shaft (`S`) and per engine (`E`), numbered as NMEA 0183 says (0 single or centreline, odd starboard, even port: a twin-drive tug's starboard drive 1, port 2), rpm (0.1), no pitch, `A` |
//! | `XDR` | instruments | the towline tension at this vessel's end, type `N` in newtons (1 N), named `TOWLINE` (`TOWLINE2`, … for more lines), and the heel, type `A` in degrees (0.1°, + starboard down), named `ROLL` |
//!
//! The UTC time is an epoch plus the simulated time. Every sentence ends in `*hh\r\n`, the
//! checksum being the XOR of the characters between `$` and `*`.

use anyhow::{Result, anyhow};
use nmea_kit::NmeaEncodable;
use nmea_kit::nmea::sentences::{Gga, Hdt, Rmc, Rot, Rpm, Rsa, Vtg, Xdr, XdrGroup};

/// The talker IDs of one vessel's stream: `position` for RMC, GGA and VTG, `instruments` for the
/// others.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Talkers {
    /// Talker of the position sentences (a GNSS receiver's).
    pub position: &'static str,
    /// Talker of the heading, rate of turn, rudder, rpm and transducer sentences.
    pub instruments: &'static str,
}

/// The tug's talkers: `GP` and `II`.
pub const TUG_TALKERS: Talkers = Talkers { position: "GP", instruments: "II" };
/// The ship's talkers: `GN` and `IN` (distinct from the tug's, so both streams can share a port).
pub const SHIP_TALKERS: Talkers = Talkers { position: "GN", instruments: "IN" };

/// One vessel at one instant, in the units of the run's CSV.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Fix {
    /// UTC of the fix, whole seconds since 1970-01-01.
    pub epoch_unix_s: i64,
    /// Simulated time [s] (added to the epoch).
    pub t_s: f64,
    /// Latitude [deg, + north].
    pub lat_deg: f64,
    /// Longitude [deg, + east].
    pub lon_deg: f64,
    /// Speed over the ground [kn].
    pub sog_kn: f64,
    /// Course over the ground, true [deg].
    pub cog_deg: f64,
    /// True heading [deg].
    pub heading_deg: f64,
    /// Rate of turn [deg/min, + to starboard].
    pub rot_deg_min: f64,
    /// Starboard (or single) rudder or drive angle [deg].
    pub starboard_deg: Option<f64>,
    /// Port rudder or drive angle [deg].
    pub port_deg: Option<f64>,
    /// Shaft speeds [rpm] with their numbers.
    pub shaft_rpm: Vec<(u8, f64)>,
    /// Engine speeds [rpm] with their numbers.
    pub engine_rpm: Vec<(u8, f64)>,
    /// Towline tensions at this vessel's end [N].
    pub tensions_n: Vec<f64>,
    /// Heel [deg, + starboard down].
    pub heel_deg: f64,
}

/// `x` rounded to a multiple of `step`, as the `f32` the sentence prints.
fn round_to(x: f64, step: f64) -> Option<f32> {
    x.is_finite().then(|| ((x / step).round() * step) as f32)
}

/// An angle in [0, 360) to 0.1° (360.0 after rounding is 0.0).
fn bearing(deg: f64) -> Option<f32> {
    let b = round_to(deg.rem_euclid(360.0), 0.1)?;
    Some(if b >= 360.0 { 0.0 } else { b })
}

/// An angle in (−180, 180] to 0.1°.
fn relative(deg: f64) -> Option<f32> {
    let d = deg.rem_euclid(360.0);
    round_to(if d > 180.0 { d - 360.0 } else { d }, 0.1)
}

/// Degrees as NMEA `(D)DDMM.MMMMM` (a magnitude, 0.00001′) and its hemisphere letter.
fn ddmm(deg: f64, positive: char, negative: char) -> (f64, char) {
    let units = (deg.abs() * 60.0 * 1e5).round() as i64;
    let (d, m) = (units / 6_000_000, units % 6_000_000);
    // Through the decimal text, so that the value printed is exactly these digits.
    let value = format!("{d}{:02}.{:05}", m / 100_000, m % 100_000).parse().unwrap_or(0.0);
    (value, if deg < 0.0 && units > 0 { negative } else { positive })
}

/// The UTC `hhmmss.ss` and `ddmmyy` of the fix.
fn utc(fix: &Fix) -> Result<(String, String)> {
    let centis = (fix.t_s * 100.0).round() as i64;
    let seconds = fix.epoch_unix_s + centis.div_euclid(100);
    let ts = jiff::Timestamp::from_second(seconds).map_err(|e| anyhow!("time out of range: {e}"))?;
    let dt = jiff::tz::Offset::UTC.to_datetime(ts);
    let time = format!("{:02}{:02}{:02}.{:02}", dt.hour(), dt.minute(), dt.second(), centis.rem_euclid(100));
    let date = format!("{:02}{:02}{:02}", dt.day(), dt.month(), dt.year().rem_euclid(100));
    Ok((time, date))
}

/// Every sentence of `fix` with `talkers`, in the order of the table above.
pub fn sentences(fix: &Fix, talkers: Talkers) -> Result<Vec<String>> {
    let (time, date) = utc(fix)?;
    let (lat, ns) = ddmm(fix.lat_deg, 'N', 'S');
    let (lon, ew) = ddmm(fix.lon_deg, 'E', 'W');
    let sog = round_to(fix.sog_kn, 0.1);
    let cog = bearing(fix.cog_deg);
    let (p, i) = (talkers.position, talkers.instruments);
    let enc = |r: Result<String, nmea_kit::EncodeError>| r.map_err(|e| anyhow!("NMEA sentence: {e:?}"));
    let mut out = vec![
        enc(Rmc {
            time: Some(time.clone()),
            status: Some('A'),
            lat: Some(lat),
            ns: Some(ns),
            lon: Some(lon),
            ew: Some(ew),
            sog,
            cog,
            date: Some(date),
            mag_var: None,
            mag_var_ew: None,
            pos_mode: Some('S'),
            nav_status: Some('V'),
        }
        .to_sentence(p))?,
        enc(Gga {
            time: Some(time),
            lat: Some(lat),
            ns: Some(ns),
            lon: Some(lon),
            ew: Some(ew),
            quality: Some(8),
            num_sats: Some(12),
            hdop: Some(1.0),
            altitude: Some(0.0),
            alt_unit: Some('M'),
            geoid_sep: None,
            geoid_unit: None,
            dgps_age: None,
            dgps_station: None,
        }
        .to_sentence(p))?,
        enc(Vtg { course_true: cog, course_mag: None, speed_kts: sog, speed_kmh: round_to(fix.sog_kn * 1.852, 0.1), mode: Some('S') }
            .to_sentence(p))?,
        enc(Hdt { heading_true: bearing(fix.heading_deg) }.to_sentence(i))?,
        enc(Rot { rate_of_turn: round_to(fix.rot_deg_min, 0.1), valid: Some('A') }.to_sentence(i))?,
    ];
    if fix.starboard_deg.is_some() || fix.port_deg.is_some() {
        let status = |a: Option<f64>| a.map(|_| 'A').or(Some('V'));
        out.push(enc(Rsa {
            starboard_angle: fix.starboard_deg.and_then(relative),
            starboard_status: status(fix.starboard_deg),
            port_angle: fix.port_deg.and_then(relative),
            port_status: status(fix.port_deg),
        }
        .to_sentence(i))?);
    }
    for (source, speeds) in [('S', &fix.shaft_rpm), ('E', &fix.engine_rpm)] {
        for (number, rpm) in speeds {
            out.push(enc(Rpm {
                source: Some(source),
                engine_shaft_num: Some(*number),
                rpm: round_to(*rpm, 0.1),
                pitch: None,
                status: Some('A'),
            }
            .to_sentence(i))?);
        }
    }
    let mut groups: Vec<XdrGroup> = fix
        .tensions_n
        .iter()
        .enumerate()
        .map(|(k, t)| XdrGroup {
            sensor_type: Some('N'),
            value: round_to(*t, 1.0),
            unit: Some('N'),
            name: Some(if k == 0 { "TOWLINE".to_string() } else { format!("TOWLINE{}", k + 1) }),
        })
        .collect();
    groups.push(XdrGroup { sensor_type: Some('A'), value: round_to(fix.heel_deg, 0.1), unit: Some('D'), name: Some("ROLL".into()) });
    out.push(enc(Xdr { groups }.to_sentence(i))?);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The checksum by its definition: the XOR of every byte between `$` and `*`.
    fn checksum_ok(s: &str) -> bool {
        let Some(body) = s.strip_prefix('$').and_then(|b| b.strip_suffix("\r\n")) else { return false };
        let Some((fields, hex)) = body.rsplit_once('*') else { return false };
        let x = fields.bytes().fold(0u8, |a, b| a ^ b);
        hex.len() == 2 && u8::from_str_radix(hex, 16).ok() == Some(x) && hex == hex.to_ascii_uppercase()
    }

    fn fields(s: &str) -> Vec<String> {
        let body = &s[1..s.rfind('*').unwrap()];
        body.split(',').map(str::to_string).collect()
    }

    fn tug_fix() -> Fix {
        Fix {
            // 2026-12-17T21:34:56Z
            epoch_unix_s: 1_797_543_296,
            t_s: 12.345,
            lat_deg: -33.0 - 1.0 / 60.0 * 59.999_996,
            lon_deg: -71.5,
            sog_kn: 10.04,
            cog_deg: 359.97,
            heading_deg: -0.5,
            rot_deg_min: -12.34,
            starboard_deg: Some(190.0),
            port_deg: Some(-35.06),
            shaft_rpm: vec![(1, 180.0), (2, 181.25)],
            engine_rpm: vec![(1, 1600.04), (2, 1599.96)],
            tensions_n: vec![123_456.6],
            heel_deg: 2.345,
        }
    }

    #[test]
    fn every_sentence_has_its_checksum_and_talker() {
        let s = sentences(&tug_fix(), TUG_TALKERS).unwrap();
        let kinds: Vec<String> = s.iter().map(|x| fields(x)[0].clone()).collect();
        assert_eq!(kinds, ["GPRMC", "GPGGA", "GPVTG", "IIHDT", "IIROT", "IIRSA", "IIRPM", "IIRPM", "IIRPM", "IIRPM", "IIXDR"]);
        for x in &s {
            assert!(checksum_ok(x), "{x:?}");
            assert!(x.len() <= 82, "{} characters: {x:?}", x.len());
        }
        let ship = sentences(&Fix { starboard_deg: Some(5.0), port_deg: None, engine_rpm: vec![], ..tug_fix() }, SHIP_TALKERS).unwrap();
        assert!(ship.iter().all(|x| x.starts_with("$GN") || x.starts_with("$IN")), "{ship:?}");
    }

    #[test]
    fn fields_carry_the_fix_at_their_resolution() {
        let s = sentences(&tug_fix(), TUG_TALKERS).unwrap();
        let rmc = fields(&s[0]);
        // 12.345 s after 21:34:56 is 21:35:08.35 (12.345 s to the centisecond: 12.35 or 12.34
        // by the binary value; either is within the field's resolution).
        assert!(rmc[1] == "213508.35" || rmc[1] == "213508.34", "{}", rmc[1]);
        assert_eq!(rmc[2], "A");
        // 33° 59.999996′ S rounds to 34° 00.00000′ S (the minutes carry into the degrees).
        assert_eq!((rmc[3].as_str(), rmc[4].as_str()), ("3400.0", "S"));
        assert_eq!((rmc[5].as_str(), rmc[6].as_str()), ("07130.0", "W"));
        assert_eq!((rmc[7].as_str(), rmc[8].as_str()), ("10", "0"), "SOG 10.04 → 10.0, COG 359.97 → 0.0");
        assert_eq!(rmc[9], "171226");
        assert_eq!((rmc[12].as_str(), rmc[13].as_str()), ("S", "V"));
        let gga = fields(&s[1]);
        assert_eq!(gga[6], "8", "simulation mode");
        let hdt = fields(&s[3]);
        assert_eq!(hdt[1], "359.5");
        let rot = fields(&s[4]);
        assert_eq!(rot[1], "-12.3");
        let rsa = fields(&s[5]);
        assert_eq!(&rsa[1..], ["-170", "A", "-35.1", "A"]);
        let rpm: Vec<Vec<String>> = s[6..10].iter().map(|x| fields(x)).collect();
        assert_eq!(&rpm[1][1..4], ["S", "2", "181.3"]);
        assert_eq!(&rpm[2][1..4], ["E", "1", "1600"]);
        let xdr = fields(&s[10]);
        assert_eq!(&xdr[1..], ["N", "123457", "N", "TOWLINE", "A", "2.3", "D", "ROLL"]);
    }

    #[test]
    fn the_position_keeps_five_decimals_of_a_minute() {
        let fix = Fix { lat_deg: 51.0 + 30.123_456 / 60.0, lon_deg: 4.0 + 2.5 / 60.0, ..tug_fix() };
        let rmc = fields(&sentences(&fix, TUG_TALKERS).unwrap()[0]);
        assert_eq!((rmc[3].as_str(), rmc[4].as_str(), rmc[5].as_str(), rmc[6].as_str()), ("5130.12346", "N", "00402.5", "E"));
    }

    #[test]
    fn a_vessel_without_drives_sends_no_rsa_or_rpm() {
        let fix = Fix { starboard_deg: None, port_deg: None, shaft_rpm: vec![], engine_rpm: vec![], tensions_n: vec![], ..tug_fix() };
        let s = sentences(&fix, TUG_TALKERS).unwrap();
        let kinds: Vec<String> = s.iter().map(|x| fields(x)[0].clone()).collect();
        assert_eq!(kinds, ["GPRMC", "GPGGA", "GPVTG", "IIHDT", "IIROT", "IIXDR"]);
        assert_eq!(&fields(&s[5])[1..], ["A", "2.3", "D", "ROLL"]);
    }
}
