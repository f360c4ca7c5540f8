//! Flat-earth projection: the simulation's north/east metres about a geographic origin to
//! latitude and longitude on the WGS-84 ellipsoid, and back.
//!
//! The origin (φ₀, λ₀) is the scenario's `[scenario] origin_lat_deg, origin_lon_deg`. About it
//!
//! ```text
//! φ = φ₀ + x_north / M(φ₀)            M = a(1 − e²) / (1 − e² sin²φ₀)^(3/2)   (meridian radius of curvature)
//! λ = λ₀ + y_east / (N(φ₀) cos φ₀)    N = a / (1 − e² sin²φ₀)^(1/2)           (prime-vertical radius of curvature)
//! ```
//!
//! with the WGS-84 semi-major axis a = 6 378 137 m and flattening f = 1/298.257 223 563
//! (e² = f(2 − f)). The scale is the origin's everywhere. Against the ellipsoid (a point `n`
//! north along the meridian, then `e` east along its parallel) the north error is small (8 cm at
//! n = 10 km) and the east error is about `e · n · tan φ₀ / R` (R ≈ 6 371 km): at 45°, 0.6 m at
//! 2 km × 2 km, 16 m at 10 km × 10 km, where the parallel's radius has changed by 0.16 %. An
//! escort run's few kilometres are drawn true to a chart plotter's eye; a run tens of kilometres
//! across is off by tens of metres or more.
//! Longitude is wrapped into [−180°, 180°); latitude is held within [−90°, 90°].

/// WGS-84 semi-major axis [m].
pub const WGS84_A_M: f64 = 6_378_137.0;
/// WGS-84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;

/// The first eccentricity squared e² = f(2 − f).
fn e2() -> f64 {
    WGS84_F * (2.0 - WGS84_F)
}

/// Meridian radius of curvature M(φ) [m].
pub fn meridian_radius_m(lat_deg: f64) -> f64 {
    let s = lat_deg.to_radians().sin();
    WGS84_A_M * (1.0 - e2()) / (1.0 - e2() * s * s).powf(1.5)
}

/// Prime-vertical radius of curvature N(φ) [m].
pub fn prime_vertical_radius_m(lat_deg: f64) -> f64 {
    let s = lat_deg.to_radians().sin();
    WGS84_A_M / (1.0 - e2() * s * s).sqrt()
}

/// The projection about one origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlatEarth {
    lat0_deg: f64,
    lon0_deg: f64,
    /// Metres per radian of latitude at the origin (M).
    m_per_rad_lat: f64,
    /// Metres per radian of longitude at the origin (N cos φ₀).
    m_per_rad_lon: f64,
}

impl FlatEarth {
    /// About the origin (φ₀, λ₀) [deg].
    pub fn new(lat0_deg: f64, lon0_deg: f64) -> Self {
        Self {
            lat0_deg,
            lon0_deg,
            m_per_rad_lat: meridian_radius_m(lat0_deg),
            m_per_rad_lon: prime_vertical_radius_m(lat0_deg) * lat0_deg.to_radians().cos(),
        }
    }

    /// The origin (φ₀, λ₀) [deg].
    pub fn origin_deg(&self) -> (f64, f64) {
        (self.lat0_deg, self.lon0_deg)
    }

    /// Latitude and longitude [deg] of the point `north_m`, `east_m` from the origin.
    pub fn to_geo(&self, north_m: f64, east_m: f64) -> (f64, f64) {
        let lat = (self.lat0_deg + (north_m / self.m_per_rad_lat).to_degrees()).clamp(-90.0, 90.0);
        let lon = wrap_lon(self.lon0_deg + (east_m / self.m_per_rad_lon).to_degrees());
        (lat, lon)
    }

    /// North and east [m] from the origin of a latitude and longitude [deg] (the inverse of
    /// [`FlatEarth::to_geo`]; the longitude difference is taken the short way round).
    pub fn to_local(&self, lat_deg: f64, lon_deg: f64) -> (f64, f64) {
        let north = (lat_deg - self.lat0_deg).to_radians() * self.m_per_rad_lat;
        let east = wrap_lon(lon_deg - self.lon0_deg).to_radians() * self.m_per_rad_lon;
        (north, east)
    }
}

/// A longitude wrapped into [−180°, 180°).
pub fn wrap_lon(lon_deg: f64) -> f64 {
    (lon_deg + 180.0).rem_euclid(360.0) - 180.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The length of one degree of latitude and of longitude on WGS-84 by the published series
    /// (the US National Geospatial-Intelligence Agency's): 111 132.954 − 559.822 cos 2φ +
    /// 1.175 cos 4φ and 111 412.84 cos φ − 93.5 cos 3φ + 0.118 cos 5φ metres; the closed-form
    /// radii agree within the series' rounding (4 cm).
    #[test]
    fn the_radii_give_the_published_lengths_of_a_degree() {
        let one = 1f64.to_radians();
        for phi in [0.0f64, 15.0, 30.0, 45.0, 51.95, 60.0, 75.0, 89.0] {
            let c = |k: f64| (k * phi).to_radians().cos();
            let lat_series = 111_132.954 - 559.822 * c(2.0) + 1.175 * c(4.0);
            let lon_series = 111_412.84 * c(1.0) - 93.5 * c(3.0) + 0.118 * c(5.0);
            let lat = meridian_radius_m(phi) * one;
            let lon = prime_vertical_radius_m(phi) * phi.to_radians().cos() * one;
            assert!((lat - lat_series).abs() < 0.04, "{phi}°: {lat} vs {lat_series} m");
            assert!((lon - lon_series).abs() < 0.04, "{phi}°: {lon} vs {lon_series} m");
        }
    }

    #[test]
    fn a_point_goes_there_and_back_in_every_quadrant() {
        for (lat0, lon0) in [(51.95, 4.05), (-33.03, -71.63), (0.0, 0.0), (60.0, 179.99), (-89.0, -180.0)] {
            let p = FlatEarth::new(lat0, lon0);
            assert_eq!(p.to_geo(0.0, 0.0), (lat0, wrap_lon(lon0)));
            for (n, e) in [(1234.5, -678.9), (-5000.0, 5000.0), (0.0, 2500.0)] {
                let (lat, lon) = p.to_geo(n, e);
                assert!((-180.0..180.0).contains(&lon), "{lon}");
                let (n2, e2) = p.to_local(lat, lon);
                assert!((n2 - n).abs() < 1e-6 && (e2 - e).abs() < 1e-6, "{lat0},{lon0}: ({n},{e}) → ({lat},{lon}) → ({n2},{e2})");
                // North is north and east is east, in both hemispheres.
                assert_eq!((lat - lat0).partial_cmp(&0.0), n.partial_cmp(&0.0), "{lat0},{lon0}: {n} north");
                assert_eq!(wrap_lon(lon - lon0).partial_cmp(&0.0), e.partial_cmp(&0.0), "{lat0},{lon0}: {e} east");
            }
        }
    }

    #[test]
    fn one_nautical_mile_north_is_about_one_minute_of_latitude() {
        // 1852 m is the mean minute of latitude; at 45° M is within 0.1 % of the mean.
        let p = FlatEarth::new(45.0, 10.0);
        let (lat, lon) = p.to_geo(1852.0, 0.0);
        assert!(((lat - 45.0) * 60.0 - 1.0).abs() < 1e-3, "{}", (lat - 45.0) * 60.0);
        assert_eq!(lon, 10.0);
    }

    /// The documented error against the ellipsoid: `n` north along the meridian (its arc
    /// integrated over M), then `e` east along that parallel (N cos φ there).
    #[test]
    fn the_error_is_the_documented_one() {
        let (lat0, n, e) = (45.0f64, 10_000.0, 10_000.0);
        let mut phi = lat0.to_radians();
        for _ in 0..1000 {
            phi += (n / 1000.0) / meridian_radius_m(phi.to_degrees());
        }
        let p = FlatEarth::new(lat0, 0.0);
        let (lat, lon) = p.to_geo(n, e);
        let north_error = (lat.to_radians() - phi) * meridian_radius_m(lat);
        let east_true_rad = e / (prime_vertical_radius_m(phi.to_degrees()) * phi.cos());
        let east_error = (lon.to_radians() - east_true_rad) * prime_vertical_radius_m(phi.to_degrees()) * phi.cos();
        assert!(north_error.abs() < 0.1, "{north_error}");
        let estimate = e * n * lat0.to_radians().tan() / 6_371_000.0;
        assert!((east_error.abs() / estimate - 1.0).abs() < 0.01, "{east_error} vs {estimate}");
        assert!((east_error.abs() - 15.7).abs() < 0.1, "{east_error}");
    }

    #[test]
    fn longitude_wraps_across_the_antimeridian() {
        let p = FlatEarth::new(0.0, 179.999);
        let (_, lon) = p.to_geo(0.0, 1000.0);
        assert!(lon < -179.99, "{lon}");
        let (_, e) = p.to_local(0.0, lon);
        assert!((e - 1000.0).abs() < 1e-6, "{e}");
    }
}
