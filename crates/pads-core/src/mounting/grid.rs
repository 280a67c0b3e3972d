//! Directions on the sphere for the mounting map, and the azimuth / elevation convention.
//!
//! The grid is a **Fibonacci lattice** (golden-angle spiral): point i of N has
//! y = 1 − (2i + 1)/N and longitude i·π(3 − √5) about the y axis. Every point stands for an equal
//! area 4π/N of the sphere (the y values are uniform, so are the areas of the bands they split),
//! neighbours are 3.8/√N rad apart on average with no crowding at the poles, and any N is
//! possible — HEALPix would give the same equal areas but only N = 12·4ᵏ, and a latitude–
//! longitude grid crowds its poles. So an average over the grid is an area average over the
//! sphere, and a resolution R (degrees) is N = round(4π / R²) directions: each stands for about
//! an R × R patch. The lattice axis is the orbit normal (+y): every point has its own angle from
//! the orbit normal, the angle the star band a boresight sees depends on most.
//!
//! Body frame: the orbit frame r of the spec (§2) held by an earth-pointing spacecraft, +z nadir,
//! +y orbit normal, +x = y × z (against the velocity). **Elevation** is the angle above the
//! local horizontal plane (x–y) toward the zenith (−z): +90° zenith, −90° nadir. **Azimuth** is
//! measured in that plane from the orbit normal (+y) toward the velocity (−x): 0° orbit normal,
//! 90° ram (velocity), 180° anti-normal, 270° anti-ram — for a prograde equatorial orbit the
//! compass azimuth (north 0°, east 90°).

use crate::rules::FieldRule;
use serde::{Deserialize, Serialize};

/// `resolution_deg`: the spacing of the map's directions.
pub const RESOLUTION: FieldRule = FieldRule::range(
    "resolution_deg",
    "deg",
    1.0,
    30.0,
    "4 (2 578 directions)",
    "mounting map: spacing of the directions, N = round(4π/R²) on a Fibonacci lattice (`pads mount-map --resolution-deg`, `pads place-heads`)",
);

/// Default resolution of the map, degrees (2 578 directions).
pub const DEFAULT_RESOLUTION_DEG: f64 = 4.0;

/// Number of lattice directions for a resolution (validate it with [`RESOLUTION`] first).
pub fn direction_count(resolution_deg: f64) -> usize {
    let r = resolution_deg.to_radians();
    ((4.0 * std::f64::consts::PI / (r * r)).round() as usize).max(1)
}

/// `v / |v|` as the scenario normalises a head's boresight, made a fixed point of that step,
/// so that a direction written into a scenario resolves to the very same vector (and
/// `pads availability` with it gives the map's figures exactly): the step is repeated until the
/// vector no longer changes; where it cycles between two roundings instead, the nearest vector
/// (within 2 ulp per component) that the step leaves unchanged is taken.
pub fn normalised(v: [f64; 3]) -> [f64; 3] {
    let step = |u: [f64; 3]| {
        let norm = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
        [u[0] / norm, u[1] / norm, u[2] / norm]
    };
    let mut u = v;
    for _ in 0..8 {
        let next = step(u);
        if next == u {
            return u;
        }
        u = next;
    }
    let nudge = |x: f64, k: i64| {
        if x == 0.0 || k == 0 {
            x
        } else {
            f64::from_bits((x.to_bits() as i64 + k) as u64)
        }
    };
    let mut order: Vec<[i64; 3]> = Vec::with_capacity(125);
    for a in -2..=2 {
        for b in -2..=2 {
            for c in -2..=2 {
                order.push([a, b, c]);
            }
        }
    }
    order.sort_by_key(|k| (k[0].abs() + k[1].abs() + k[2].abs(), *k));
    order
        .iter()
        .map(|k| [nudge(u[0], k[0]), nudge(u[1], k[1]), nudge(u[2], k[2])])
        .find(|w| step(*w) == *w)
        .unwrap_or(u)
}

/// The `count` directions of the Fibonacci lattice (unit vectors in the body frame).
pub fn fibonacci_directions(count: usize) -> Vec<[f64; 3]> {
    let golden_angle = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..count)
        .map(|i| {
            let y = 1.0 - (2 * i + 1) as f64 / count as f64;
            let r = (1.0 - y * y).max(0.0).sqrt();
            let (s, c) = (i as f64 * golden_angle).sin_cos();
            normalised([r * c, y, r * s])
        })
        .collect()
}

/// Azimuth and elevation of a body direction, degrees (see the module documentation):
/// azimuth in [0°, 360°) from +y toward −x, elevation in [−90°, 90°] toward −z.
pub fn azimuth_elevation_deg(b: [f64; 3]) -> (f64, f64) {
    let n = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    let elevation = (-b[2] / n).clamp(-1.0, 1.0).asin().to_degrees() + 0.0;
    let azimuth = (-b[0]).atan2(b[1]).to_degrees().rem_euclid(360.0) + 0.0;
    (azimuth, elevation)
}

/// The body direction of an azimuth and elevation, degrees.
pub fn from_azimuth_elevation_deg(azimuth_deg: f64, elevation_deg: f64) -> [f64; 3] {
    let (sa, ca) = azimuth_deg.to_radians().sin_cos();
    let (se, ce) = elevation_deg.to_radians().sin_cos();
    [-ce * sa, ce * ca, -se]
}

/// Angle between two directions, degrees (robust near 0° and 180°).
pub fn angle_between_deg(a: [f64; 3], b: [f64; 3]) -> f64 {
    let cross = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let sin = (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt();
    let cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    sin.atan2(cos).to_degrees()
}

/// A direction with its two angles, for results.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BodyDirection {
    /// Unit vector in the body frame (x against the velocity, y orbit normal, z nadir).
    pub boresight_body: [f64; 3],
    /// Azimuth from the orbit normal toward the velocity, degrees in [0, 360).
    pub azimuth_deg: f64,
    /// Elevation above the local horizontal toward the zenith, degrees.
    pub elevation_deg: f64,
}

impl BodyDirection {
    /// The direction `b` (unit) with its angles.
    pub fn new(b: [f64; 3]) -> Self {
        let (azimuth_deg, elevation_deg) = azimuth_elevation_deg(b);
        Self {
            boresight_body: b,
            azimuth_deg,
            elevation_deg,
        }
    }
}

#[cfg(test)]
mod tests {
    //! The lattice against the properties it is chosen for (equal areas: the count in any
    //! y-band is its area share to ±1, exact by construction; no gaps: every point of a dense
    //! random set is within the expected spacing) and the angles against the named directions
    //! of the convention (exact to rounding).
    use super::*;

    #[test]
    fn default_resolution_gives_at_least_2000_directions() {
        assert_eq!(direction_count(DEFAULT_RESOLUTION_DEG), 2578);
        assert_eq!(direction_count(1.0), 41_253);
        assert_eq!(direction_count(30.0), 46);
    }

    #[test]
    fn lattice_is_unit_and_equal_area() {
        let n = 2578;
        let d = fibonacci_directions(n);
        assert_eq!(d.len(), n);
        for v in &d {
            assert!((v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - 1.0).abs() < 1e-15);
        }
        // Every direction of every resolution is left unchanged by the scenario's
        // normalisation (written into a scenario, it is the same boresight).
        for r in [1.0, 2.0, 4.0, 15.0, 30.0] {
            for v in fibonacci_directions(direction_count(r)) {
                let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                assert_eq!([v[0] / norm, v[1] / norm, v[2] / norm], v, "{r}°");
            }
        }
        // A band of y has area 2π Δy: its share of the points is Δy / 2 (±1 point), whichever
        // axis the band is taken about — the lattice is not only uniform in y.
        for axis in 0..3 {
            for (lo, hi) in [(-1.0, -0.5), (-0.2, 0.3), (0.9, 1.0)] {
                let count = d.iter().filter(|v| v[axis] >= lo && v[axis] < hi).count() as f64;
                let expected = (hi - lo) / 2.0 * n as f64;
                let tol = if axis == 1 { 1.0 } else { 0.02 * n as f64 };
                assert!(
                    (count - expected).abs() <= tol,
                    "axis {axis} {lo}..{hi}: {count}"
                );
            }
        }
        // Covering: no probe direction is farther than 1.5 × the nominal spacing from a point.
        let spacing_deg = (4.0 * std::f64::consts::PI / n as f64).sqrt().to_degrees();
        for probe in fibonacci_directions(997) {
            let nearest = d
                .iter()
                .map(|v| angle_between_deg(*v, probe))
                .fold(f64::INFINITY, f64::min);
            assert!(nearest < 1.5 * spacing_deg, "{nearest} vs {spacing_deg}");
        }
    }

    #[test]
    fn azimuth_and_elevation_of_the_named_directions() {
        let cases = [
            ([0.0, 1.0, 0.0], 0.0, 0.0),    // orbit normal
            ([-1.0, 0.0, 0.0], 90.0, 0.0),  // ram (velocity = −x)
            ([0.0, -1.0, 0.0], 180.0, 0.0), // anti-normal
            ([1.0, 0.0, 0.0], 270.0, 0.0),  // anti-ram
            ([0.0, 0.0, -1.0], 0.0, 90.0),  // zenith
            ([0.0, 0.0, 1.0], 0.0, -90.0),  // nadir
        ];
        for (b, az, el) in cases {
            let (a, e) = azimuth_elevation_deg(b);
            assert!(
                (a - az).abs() < 1e-12 && (e - el).abs() < 1e-12,
                "{b:?}: {a} {e}"
            );
        }
        for v in fibonacci_directions(50) {
            let (a, e) = azimuth_elevation_deg(v);
            let back = from_azimuth_elevation_deg(a, e);
            assert!(angle_between_deg(v, back) < 1e-6, "{v:?}");
        }
    }
}
