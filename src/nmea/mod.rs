//! # NMEA 0183 output over UDP
//!
//! Off unless asked: `--nmea udp://HOST:PORT` sends the tug's sentences (the trainee's tug: the
//! first tug unless the instructor hands over another), `--nmea-ship udp://HOST:PORT` the
//! ship's (the first vessel that is not a tug), on `tugsim run` (headless or the trainer) and
//! `tugsim replay`. Without either flag [`NmeaOutput::open`] returns `None` before any socket is
//! made.
//!
//! * **What:** [`sentences`] (RMC, GGA, VTG, HDT, ROT, RSA, RPM, XDR) built from the vessel's
//!   columns of the run's CSV row ([`state`]), the position through the flat-earth
//!   [`projection`] about the scenario's `origin_lat_deg`, `origin_lon_deg`.
//! * **When:** every `1/rate` of simulated time (`--nmea-rate-hz`, 1–10, default 2), at the
//!   step whose index is a multiple of `round(1 / (rate · dt))`: the timestamps are simulated
//!   time after an epoch (`--nmea-epoch`, default the wall clock's UTC second at the start; at
//!   the trainer's reset a default epoch moves on to the wall clock, after the last time sent).
//! * **Pacing:** a headless run or replay goes as fast as it computes unless `--nmea-realtime`
//!   holds simulated time to wall time ([`sink::Pacer`]); the trainer is paced by its own clock.
//! * **Where:** [`sink`]: one datagram per sentence, never blocking.

pub mod projection;
pub mod sentences;
pub mod sink;
pub mod state;

use anyhow::{Result, bail};
use tugsim_sim::scenario::Scenario;
use tugsim_sim::world::World;

use projection::FlatEarth;
use sentences::Talkers;
use sink::{Pacer, Target, UdpSink};
use state::VesselColumns;

/// Default sentence rate [Hz] of simulated time.
pub const DEFAULT_RATE_HZ: f64 = 2.0;

/// The NMEA options of `tugsim run` and `tugsim replay`.
#[derive(clap::Args, Clone, Debug, Default, PartialEq)]
pub struct NmeaArgs {
    /// NMEA 0183 output of the tug over UDP: udp://HOST:PORT (udp://:PORT or PORT alone:
    /// 127.0.0.1). Off unless given.
    #[arg(long, value_name = "udp://HOST:PORT", value_parser = parse_target)]
    pub nmea: Option<Target>,
    /// NMEA 0183 output of the ship (talkers GN/IN), to its own destination (or the tug's).
    #[arg(long, value_name = "udp://HOST:PORT", value_parser = parse_target)]
    pub nmea_ship: Option<Target>,
    /// Sentence groups (one of each sentence) per second of simulated time, 1-10 (default 2).
    #[arg(long, value_name = "HZ", value_parser = parse_rate)]
    pub nmea_rate_hz: Option<f64>,
    /// Headless run or replay: hold simulated time to wall time (for a chart plotter).
    #[arg(long)]
    pub nmea_realtime: bool,
    /// UTC of simulated time 0 in the sentences, e.g. 2026-06-01T12:00:00Z (default: the start).
    #[arg(long, value_name = "UTC", value_parser = parse_epoch)]
    pub nmea_epoch: Option<i64>,
}

impl NmeaArgs {
    /// True when a destination is given.
    pub fn enabled(&self) -> bool {
        self.nmea.is_some() || self.nmea_ship.is_some()
    }

    /// The options other than the destinations need one.
    pub fn check(&self) -> Result<()> {
        if !self.enabled() && (self.nmea_rate_hz.is_some() || self.nmea_realtime || self.nmea_epoch.is_some()) {
            bail!("--nmea-rate-hz, --nmea-realtime and --nmea-epoch go with --nmea or --nmea-ship (no NMEA output is asked)");
        }
        Ok(())
    }
}

fn parse_target(s: &str) -> Result<Target, String> {
    sink::parse_target(s).map_err(|e| format!("{e:#}"))
}

fn parse_rate(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(r) if (1.0..=10.0).contains(&r) => Ok(r),
        _ => Err(format!("expected a rate in [1, 10] Hz, got \"{s}\"")),
    }
}

fn parse_epoch(s: &str) -> Result<i64, String> {
    s.parse::<jiff::Timestamp>()
        .map(|t| t.as_second())
        .map_err(|e| format!("expected a UTC time such as 2026-06-01T12:00:00Z, got \"{s}\" ({e})"))
}

/// Steps between two sentence groups: `round(1 / (rate · dt))`, at least one.
pub fn steps_between(rate_hz: f64, dt_s: f64) -> u64 {
    ((1.0 / (rate_hz * dt_s)).round() as u64).max(1)
}

/// Which vessel a stream follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Follows {
    /// The trainee's tug.
    Tug,
    /// The ship (the first vessel that is not a tug).
    Ship,
}

impl Follows {
    fn vessel(self, world: &World) -> Option<usize> {
        match self {
            Self::Tug => world.trainee_tug(),
            Self::Ship => world.vessels().iter().position(|v| v.kind() != "tug"),
        }
    }
}

/// One vessel's stream.
#[derive(Debug)]
struct Stream {
    follows: Follows,
    talkers: Talkers,
    columns: Option<VesselColumns>,
    sink: UdpSink,
}

/// The NMEA output of a run, open while it runs.
#[derive(Debug)]
pub struct NmeaOutput {
    streams: Vec<Stream>,
    every: u64,
    last_step: Option<u64>,
    epoch_unix_s: i64,
    /// `--nmea-epoch` given: kept through a reset (the stream restarts at it).
    epoch_given: bool,
    /// The UTC [s] of the last group sent.
    last_sent_unix_s: f64,
    projection: FlatEarth,
    names: Vec<String>,
    values: Vec<f64>,
    pacer: Option<Pacer>,
    dt_s: f64,
    warned: bool,
}

impl NmeaOutput {
    /// Opens the streams asked for (`None`, and no socket, when none is); `paced` takes
    /// `--nmea-realtime` (headless runs and replays; the trainer paces itself).
    pub fn open(args: &NmeaArgs, scenario: &Scenario, world: &World, paced: bool) -> Result<Option<Self>> {
        args.check()?;
        if !args.enabled() {
            return Ok(None);
        }
        let mut streams = Vec::new();
        for (target, follows, talkers) in
            [(args.nmea, Follows::Tug, sentences::TUG_TALKERS), (args.nmea_ship, Follows::Ship, sentences::SHIP_TALKERS)]
        {
            let Some(target) = target else { continue };
            if follows.vessel(world).is_none() {
                match follows {
                    Follows::Tug => bail!("--nmea: {} has no tug (the ship's sentences go with --nmea-ship)", scenario.name),
                    Follows::Ship => bail!("--nmea-ship: {} has no ship (a vessel that is not a tug)", scenario.name),
                }
            }
            streams.push(Stream { follows, talkers, columns: None, sink: UdpSink::open(target)? });
        }
        let (lat0, lon0) = scenario.origin_deg;
        let epoch_unix_s = match args.nmea_epoch {
            Some(e) => e,
            None => jiff::Timestamp::now().as_second(),
        };
        Ok(Some(Self {
            streams,
            every: steps_between(args.nmea_rate_hz.unwrap_or(DEFAULT_RATE_HZ), world.dt_s()),
            last_step: None,
            epoch_unix_s,
            epoch_given: args.nmea_epoch.is_some(),
            last_sent_unix_s: f64::NEG_INFINITY,
            projection: FlatEarth::new(lat0, lon0),
            names: world.channel_names(),
            values: Vec::new(),
            pacer: (paced && args.nmea_realtime).then(|| Pacer::new(world.time_s())),
            dt_s: world.dt_s(),
            warned: false,
        }))
    }

    /// What is sent where, for the run's opening line.
    pub fn describe(&self) -> String {
        let parts: Vec<String> = self
            .streams
            .iter()
            .map(|s| format!("{} to {}", if s.follows == Follows::Tug { "tug" } else { "ship" }, s.sink.target()))
            .collect();
        let every_s = self.every as f64 * self.dt_s;
        format!("NMEA 0183 output: {} (every {every_s:.2} s of simulated time)", parts.join(", "))
    }

    /// After a step (and at the start): the sentences when they are due, then, paced, the
    /// wait for wall time. Never fails: a datagram that cannot go is dropped.
    pub fn after_step(&mut self, world: &World) {
        let step = world.step_index();
        if step.is_multiple_of(self.every) && self.last_step != Some(step) {
            if self.last_step.is_some_and(|l| step < l) && !self.epoch_given {
                // The trainer's reset: simulated time starts again, the UTC goes on (a chart
                // plotter drops fixes that go back in time).
                let now = jiff::Timestamp::now().as_second();
                let after = (self.last_sent_unix_s + 1.0).ceil() as i64;
                self.epoch_unix_s = now.max(after) - world.time_s().floor() as i64;
            }
            self.last_step = Some(step);
            self.last_sent_unix_s = self.epoch_unix_s as f64 + world.time_s();
            self.send(world);
        }
        if let Some(p) = &self.pacer {
            p.wait_for(world.time_s());
        }
    }

    fn send(&mut self, world: &World) {
        world.channel_values(&mut self.values);
        for s in &mut self.streams {
            let Some(index) = s.follows.vessel(world) else { continue };
            if s.columns.as_ref().is_none_or(|c| c.index != index) {
                s.columns = VesselColumns::find(world, &self.names, index);
            }
            let Some(columns) = &s.columns else { continue };
            let fix = columns.fix(&self.values, &self.projection, self.epoch_unix_s);
            match sentences::sentences(&fix, s.talkers) {
                Ok(list) => list.iter().for_each(|x| s.sink.send(x)),
                Err(e) => {
                    s.sink.dropped += 1;
                    if !self.warned {
                        self.warned = true;
                        eprintln!("NMEA output at t = {:.2} s: {e:#} (not said again)", fix.t_s);
                    }
                }
            }
        }
    }

    /// Datagrams sent and dropped, over every stream.
    pub fn counts(&self) -> (u64, u64) {
        self.streams.iter().fold((0, 0), |(a, b), s| (a + s.sink.sent, b + s.sink.dropped))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rate_is_a_whole_number_of_steps() {
        assert_eq!(steps_between(2.0, 0.02), 25);
        assert_eq!(steps_between(10.0, 0.05), 2);
        assert_eq!(steps_between(3.0, 0.02), 17, "0.34 s, the nearest whole number of steps to 1/3 s");
        assert_eq!(steps_between(10.0, 0.1), 1);
        assert_eq!(parse_rate("0.5").unwrap_err(), "expected a rate in [1, 10] Hz, got \"0.5\"");
        assert!(parse_rate("11").is_err() && parse_rate("x").is_err() && parse_rate("10").is_ok());
    }

    #[test]
    fn the_epoch_is_a_utc_time() {
        assert_eq!(parse_epoch("2026-12-17T21:34:56Z").unwrap(), 1_797_543_296);
        assert!(parse_epoch("yesterday").unwrap_err().contains("2026-06-01T12:00:00Z"));
    }
}
