//! Numbers with a fixed number of decimals for logs, without the standard formatter's exact
//! decimal expansion (which costs about 0.3 µs a number and dominates an event log of 10⁵ lever
//! orders).
//!
//! `Fixed(x, d)` writes what `format!("{x:.d$}")` writes, sign of a negative zero included, for
//! |x| below 10¹⁵ / 10ᵈ; it rounds `x · 10ᵈ` to the nearest integer (ties away from zero), so
//! at an exact decimal tie (0.125 to two decimals) it may give the upper digit where the standard
//! formatter gives the even one [A: a log's last digit at a tie is not a result]. Larger or
//! non-finite values go to the standard formatter. Width and alignment flags are honoured
//! (`{:>10}`); a precision flag is not used.

use std::fmt;

/// `x` with `d` decimals (0 ≤ d ≤ 6).
#[derive(Clone, Copy, Debug)]
pub struct Fixed(pub f64, pub u8);

impl fmt::Display for Fixed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Fixed(x, d) = *self;
        let d = d.min(6);
        let scale = 10u64.pow(u32::from(d));
        let scaled = (x.abs() * scale as f64).round();
        if !x.is_finite() || scaled >= 1e15 {
            return f.pad(&format!("{x:.*}", usize::from(d)));
        }
        let scaled = scaled as u64;
        // Sign, up to 16 integer digits, the point and 6 decimals.
        let mut buf = [0u8; 32];
        let mut end = buf.len();
        let mut push = |b: u8| {
            end -= 1;
            buf[end] = b;
        };
        let (mut int, mut frac) = (scaled / scale, scaled % scale);
        if d > 0 {
            for _ in 0..d {
                push(b'0' + (frac % 10) as u8);
                frac /= 10;
            }
            push(b'.');
        }
        loop {
            push(b'0' + (int % 10) as u8);
            int /= 10;
            if int == 0 {
                break;
            }
        }
        if x.is_sign_negative() {
            push(b'-');
        }
        // Only ASCII digits, '.' and '-' were written.
        f.pad(std::str::from_utf8(&buf[end..]).map_err(|_| fmt::Error)?)
    }
}

#[cfg(test)]
mod tests {
    use super::Fixed;

    #[test]
    fn writes_what_the_standard_formatter_writes_away_from_ties() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..20_000 {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            let x = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi((seed % 9) as i32);
            for d in 0..=3u8 {
                let scaled = x.abs() * 10f64.powi(i32::from(d));
                if (scaled.fract() - 0.5).abs() < 1e-6 {
                    continue; // a tie to within the product's rounding: either digit is right
                }
                assert_eq!(Fixed(x, d).to_string(), format!("{x:.*}", usize::from(d)), "{x} to {d} decimals");
            }
        }
    }

    #[test]
    fn signs_widths_and_the_limits() {
        assert_eq!(Fixed(-0.0, 1).to_string(), format!("{:.1}", -0.0f64));
        assert_eq!(Fixed(-0.04, 1).to_string(), format!("{:.1}", -0.04f64));
        assert_eq!(Fixed(2.0, 0).to_string(), "2");
        assert_eq!(format!("{:>10}", Fixed(4.56789, 2)), format!("{:10.2}", 4.56789f64));
        assert_eq!(format!("{:>10}", Fixed(-12345.678, 2)), format!("{:10.2}", -12345.678f64));
        assert_eq!(Fixed(1e300, 2).to_string(), format!("{:.2}", 1e300f64));
        assert_eq!(Fixed(f64::NAN, 2).to_string(), "NaN");
        assert_eq!(Fixed(f64::NEG_INFINITY, 1).to_string(), "-inf");
    }
}
