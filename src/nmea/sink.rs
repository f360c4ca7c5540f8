//! Where the sentences go: a UDP destination given as `udp://HOST:PORT`, one datagram per
//! sentence, and the real-time pacing of a headless run.
//!
//! * `udp://HOST:PORT` sends to HOST (an IPv4 or `[IPv6]` address, or a name resolved once at
//!   start); `udp://:PORT` and a bare `PORT` mean `127.0.0.1:PORT`. Nothing else is accepted.
//! * The socket is bound to an ephemeral port of the loopback interface when the destination is
//!   on it, and of every interface only when another address was given; it only sends.
//! * Sending never blocks (the trainer's physics thread sends): a datagram the system cannot
//!   take at once is dropped and counted, as is one refused because nothing listens yet (ICMP
//!   port unreachable, reported by the next send), silently; any other error is printed once.

use std::net::{IpAddr, Ipv4Addr, Ipv6Addr, SocketAddr, ToSocketAddrs, UdpSocket};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};

/// A parsed `--nmea` destination.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Target(pub SocketAddr);

impl std::fmt::Display for Target {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "udp://{}", self.0)
    }
}

/// Parses `udp://HOST:PORT`, `udp://:PORT` or `PORT` (the last two on 127.0.0.1).
pub fn parse_target(text: &str) -> Result<Target> {
    let expected = "expected udp://HOST:PORT (e.g. udp://127.0.0.1:10110), udp://:PORT or a port number";
    let port = |p: &str| -> Result<u16> {
        match p.parse::<u16>() {
            Ok(0) => bail!("port 0 in \"{text}\": give the port the receiver listens on ({expected})"),
            Ok(n) => Ok(n),
            Err(_) => bail!("\"{p}\" in \"{text}\" is not a port (1-65535); {expected}"),
        }
    };
    if text.chars().all(|c| c.is_ascii_digit()) && !text.is_empty() {
        return Ok(Target(SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), port(text)?)));
    }
    let Some((scheme, rest)) = text.split_once("://") else { bail!("\"{text}\": {expected}") };
    if !scheme.eq_ignore_ascii_case("udp") {
        bail!("\"{text}\": only udp:// is supported (NMEA 0183 over UDP), not {scheme}://; {expected}");
    }
    let rest = rest.strip_suffix('/').unwrap_or(rest);
    if rest.contains('/') || rest.contains('?') || rest.contains('@') {
        bail!("\"{text}\": no path, query or user in the URL; {expected}");
    }
    let Some((host, p)) = rest.rsplit_once(':') else { bail!("\"{text}\" has no port; {expected}") };
    let port = port(p)?;
    if host.is_empty() {
        return Ok(Target(SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), port)));
    }
    let host = host.strip_prefix('[').and_then(|h| h.strip_suffix(']')).unwrap_or(host);
    if let Ok(ip) = host.parse::<IpAddr>() {
        return Ok(Target(SocketAddr::new(ip, port)));
    }
    let mut found = (host, port).to_socket_addrs().with_context(|| format!("\"{text}\": cannot resolve the host \"{host}\""))?;
    match found.next() {
        Some(a) => Ok(Target(a)),
        None => bail!("\"{text}\": the host \"{host}\" has no address"),
    }
}

/// The sending socket of one stream.
#[derive(Debug)]
pub struct UdpSink {
    socket: UdpSocket,
    target: Target,
    /// Datagrams sent.
    pub sent: u64,
    /// Datagrams dropped (would block, refused, or another error).
    pub dropped: u64,
    warned: bool,
}

impl UdpSink {
    /// Opens the socket for `target` (see the module's notes on the address it binds).
    pub fn open(target: Target) -> Result<Self> {
        let ip = target.0.ip();
        let local = match (ip.is_loopback(), ip) {
            (true, IpAddr::V4(_)) => IpAddr::V4(Ipv4Addr::LOCALHOST),
            (true, IpAddr::V6(_)) => IpAddr::V6(Ipv6Addr::LOCALHOST),
            (false, IpAddr::V4(_)) => IpAddr::V4(Ipv4Addr::UNSPECIFIED),
            (false, IpAddr::V6(_)) => IpAddr::V6(Ipv6Addr::UNSPECIFIED),
        };
        let socket =
            UdpSocket::bind(SocketAddr::new(local, 0)).with_context(|| format!("NMEA output to {target}: cannot open a UDP socket"))?;
        if matches!(ip, IpAddr::V4(v4) if !v4.is_loopback() && !v4.is_multicast()) {
            // A LAN's broadcast address (x.x.x.255) is a usual destination for chart plotters.
            socket.set_broadcast(true).with_context(|| format!("NMEA output to {target}"))?;
        }
        socket.connect(target.0).with_context(|| format!("NMEA output to {target}: cannot reach it"))?;
        socket.set_nonblocking(true).with_context(|| format!("NMEA output to {target}"))?;
        Ok(Self { socket, target, sent: 0, dropped: 0, warned: false })
    }

    /// The destination.
    pub fn target(&self) -> Target {
        self.target
    }

    /// Sends one sentence (one datagram); never blocks, never fails (see the module's notes).
    pub fn send(&mut self, sentence: &str) {
        match self.socket.send(sentence.as_bytes()) {
            Ok(_) => self.sent += 1,
            Err(e) => {
                self.dropped += 1;
                let quiet = matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::ConnectionRefused);
                if !quiet && !self.warned {
                    self.warned = true;
                    eprintln!("NMEA output to {}: {e} (the sentences that cannot be sent are dropped; not said again)", self.target);
                }
            }
        }
    }
}

/// Holds a headless run to real time: simulated time `t` waits for wall time `start + (t − t₀)`.
#[derive(Debug)]
pub struct Pacer {
    start: Instant,
    t0_s: f64,
}

impl Pacer {
    /// Starts at simulated time `t0_s`, now.
    pub fn new(t0_s: f64) -> Self {
        Self { start: Instant::now(), t0_s }
    }

    /// Sleeps until simulated time `t_s` is due (at once if it is late).
    pub fn wait_for(&self, t_s: f64) {
        let due = self.start + Duration::from_secs_f64((t_s - self.t0_s).max(0.0));
        let now = Instant::now();
        if due > now {
            std::thread::sleep(due - now);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn urls_and_ports() {
        let lo = |p| Target(SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), p));
        assert_eq!(parse_target("udp://127.0.0.1:10110").unwrap(), lo(10110));
        assert_eq!(parse_target("udp://:10110").unwrap(), lo(10110));
        assert_eq!(parse_target("10110").unwrap(), lo(10110));
        assert_eq!(parse_target("UDP://192.168.1.255:2000/").unwrap().0, "192.168.1.255:2000".parse().unwrap());
        assert_eq!(parse_target("udp://[::1]:10110").unwrap().0, "[::1]:10110".parse().unwrap());
        assert!(parse_target("udp://localhost:10110").unwrap().0.ip().is_loopback());
        for (bad, says) in [
            ("tcp://127.0.0.1:10110", "only udp://"),
            ("udp://127.0.0.1", "no port"),
            ("udp://127.0.0.1:0", "port 0"),
            ("udp://127.0.0.1:70000", "not a port"),
            ("127.0.0.1:10110", "expected udp://"),
            ("udp://127.0.0.1:10110/x", "no path"),
            ("", "expected udp://"),
        ] {
            let e = parse_target(bad).unwrap_err().to_string();
            assert!(e.contains(says), "{bad:?}: {e}");
        }
    }

    #[test]
    fn a_sink_sends_one_datagram_per_sentence_and_drops_what_is_refused() {
        let rx = UdpSocket::bind("127.0.0.1:0").unwrap();
        rx.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
        let mut sink = UdpSink::open(Target(rx.local_addr().unwrap())).unwrap();
        assert!(sink.socket.local_addr().unwrap().ip().is_loopback(), "loopback destination, loopback socket");
        sink.send("$IIHDT,1.0,T*1F\r\n");
        sink.send("$IIHDT,2.0,T*1C\r\n");
        let mut buf = [0u8; 256];
        let n = rx.recv(&mut buf).unwrap();
        assert_eq!(&buf[..n], b"$IIHDT,1.0,T*1F\r\n");
        let n = rx.recv(&mut buf).unwrap();
        assert_eq!(&buf[..n], b"$IIHDT,2.0,T*1C\r\n");
        assert_eq!((sink.sent, sink.dropped), (2, 0));
        // Nothing listens any more: the sends go on without an error or a block.
        drop(rx);
        for _ in 0..5 {
            sink.send("$IIHDT,3.0,T*1D\r\n");
        }
        assert_eq!(sink.sent + sink.dropped, 7);
    }

    #[test]
    fn a_pacer_waits_for_wall_time() {
        let p = Pacer::new(10.0);
        p.wait_for(10.05);
        assert!(p.start.elapsed() >= Duration::from_millis(50));
    }
}
