//! What is under the cursor: the readout types shared by the charts' `pick` functions, and the
//! stars the sky charts draw (so that picking finds exactly the drawn markers).

use nalgebra::Vector3;
use pads_core::availability::{AvailabilityResult, Crossing, Sighting};
use pads_core::catalog::PreparedCatalog;
use serde::Serialize;

/// A marker is picked when the cursor is at most this far from its centre, pixels.
pub const PICK_RADIUS_PX: f64 = 16.0;

/// At most this many background stars are drawn (brightest first); sighted stars always are.
pub const MAX_BACKGROUND_STARS: usize = 2500;
/// Background stars are drawn down to this many magnitudes fainter than the tracker's limit.
pub const FAINTER_THAN_LIMIT_MAG: f64 = 1.0;

/// One sighting of a star.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SightingReadout {
    /// Time from the ascending-node crossing, s.
    pub t_s: f64,
    /// Orbit angle from the ascending node, deg.
    pub orbit_angle_deg: f64,
    /// Gimbal-plane angle γ, deg.
    pub gimbal_deg: f64,
    /// Gimbal angle relative to the boresight (the encoder reading), deg.
    pub gimbal_relative_deg: f64,
    /// Which crossing.
    pub crossing: Crossing,
    /// Orbit angle to the next sighting, deg.
    pub gap_after_deg: f64,
}

impl From<&Sighting> for SightingReadout {
    fn from(s: &Sighting) -> Self {
        Self {
            t_s: s.t_s,
            orbit_angle_deg: s.orbit_angle_deg,
            gimbal_deg: s.gimbal_deg,
            gimbal_relative_deg: s.gimbal_relative_deg,
            crossing: s.crossing,
            gap_after_deg: s.gap_after_deg,
        }
    }
}

/// A star under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct StarReadout {
    /// Display name (proper name, or the catalog number).
    pub name: String,
    /// Catalog number (HIP for Hipparcos).
    pub id: u32,
    /// The catalog number with the catalog's prefix ("HIP 32349").
    pub catalog_id: String,
    /// Magnitude, in the catalog's system.
    pub mag: f64,
    /// Right ascension of the run's frame, deg.
    pub ra_deg: f64,
    /// Declination, deg.
    pub dec_deg: f64,
    /// Distance of the marker from the cursor, pixels.
    pub distance_px: f64,
    /// Its sightings over the orbit (empty: not sighted).
    pub sightings: Vec<SightingReadout>,
}

/// The readout of entry `k` of a prepared catalog.
pub(crate) fn star_readout(
    catalog: &PreparedCatalog,
    k: usize,
    result: &AvailabilityResult,
    distance_px: f64,
) -> StarReadout {
    let star = catalog.star(k);
    let index = catalog.star_index[k];
    let (ra_deg, dec_deg) = pads_core::catalog::ra_dec_deg(&catalog.unit(k));
    let prefix = &catalog.catalog.id_prefix;
    StarReadout {
        name: catalog.catalog.display_name(star),
        id: star.id,
        catalog_id: if prefix.is_empty() {
            format!("#{}", star.id)
        } else {
            format!("{prefix} {}", star.id)
        },
        mag: star.mag,
        ra_deg,
        dec_deg,
        distance_px,
        sightings: result
            .sightings
            .iter()
            .filter(|s| s.star.catalog_index == index)
            .map(SightingReadout::from)
            .collect(),
    }
}

/// A star as the sky charts draw it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct DrawnStar {
    /// Entry in the prepared catalog.
    pub k: usize,
    pub u: Vector3<f64>,
    pub radius_px: u32,
    /// Brighter than the tracker's limit.
    pub bright: bool,
    /// Sighted at the first crossing.
    pub first: bool,
    /// Sighted at the second crossing.
    pub second: bool,
    /// Marker centre, pixels (set by the chart from its layout).
    pub pos: (f64, f64),
}

/// Marker radius of a star of magnitude `mag` on a map drawn at `scale` (1 on a map 720 px
/// wide or more, down to 0.55 on a phone), pixels.
pub(crate) fn star_radius_px(mag: f64, scale: f64) -> u32 {
    ((4.6 - 0.8 * mag) * scale).round().clamp(1.0, 7.0) as u32
}

/// Marker scale of a map `width_px` wide.
pub(crate) fn marker_scale(width_px: f64) -> f64 {
    (width_px / 720.0).clamp(0.55, 1.0)
}

/// The stars drawn: the brightest down to the limit + [`FAINTER_THAN_LIMIT_MAG`] (at most
/// [`MAX_BACKGROUND_STARS`]), and every sighted star.
pub(crate) fn drawn_stars(
    catalog: &PreparedCatalog,
    mag_limit: f64,
    result: &AvailabilityResult,
    scale: f64,
) -> Vec<DrawnStar> {
    let mut flags = vec![0u8; catalog.catalog.stars.len()];
    for s in &result.sightings {
        if let Some(f) = flags.get_mut(s.star.catalog_index as usize) {
            *f |= match s.crossing {
                Crossing::First => 1,
                Crossing::Second => 2,
            };
        }
    }
    let n = catalog
        .count_brighter_than(mag_limit + FAINTER_THAN_LIMIT_MAG)
        .min(MAX_BACKGROUND_STARS);
    let bright = catalog.count_brighter_than(mag_limit);
    let flag = |k: usize| flags[catalog.star_index[k] as usize];
    (0..n)
        .chain((n..bright).filter(|&k| flag(k) != 0))
        .map(|k| {
            let f = flag(k);
            DrawnStar {
                k,
                u: catalog.unit(k),
                radius_px: star_radius_px(catalog.mag[k], scale),
                bright: catalog.mag[k] <= mag_limit,
                first: f & 1 != 0,
                second: f & 2 != 0,
                pos: (f64::NAN, f64::NAN),
            }
        })
        .collect()
}

/// Index and distance of the point nearest to (x, y) within [`PICK_RADIUS_PX`].
pub(crate) fn nearest(
    points: impl IntoIterator<Item = (f64, f64)>,
    x: f64,
    y: f64,
) -> Option<(usize, f64)> {
    points
        .into_iter()
        .enumerate()
        .map(|(i, (px, py))| (i, (px - x).hypot(py - y)))
        .filter(|(_, d)| d.is_finite() && *d <= PICK_RADIUS_PX)
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// Linear interpolation of `ys` over increasing `xs` at `x` (`None` outside [xs₀, xsₙ]); with
/// `log_y`, in log y (the straight segment drawn on a log axis).
pub(crate) fn interpolate(xs: &[f64], ys: &[f64], x: f64, log_y: bool) -> Option<f64> {
    let n = xs.len().min(ys.len());
    if n == 0 || !(x >= xs[0] && x <= xs[n - 1]) {
        return None;
    }
    let i = xs[..n].partition_point(|&v| v <= x);
    if i == 0 {
        return Some(ys[0]);
    }
    if i >= n {
        return Some(ys[n - 1]);
    }
    let (x0, x1, y0, y1) = (xs[i - 1], xs[i], ys[i - 1], ys[i]);
    if x1 <= x0 {
        return Some(y1);
    }
    let t = (x - x0) / (x1 - x0);
    Some(if log_y && y0 > 0.0 && y1 > 0.0 {
        (y0.ln() + t * (y1.ln() - y0.ln())).exp()
    } else {
        y0 + t * (y1 - y0)
    })
}

/// Index of the value of increasing `xs` nearest to `x`.
pub(crate) fn nearest_index(xs: &[f64], x: f64) -> Option<usize> {
    if xs.is_empty() || !x.is_finite() {
        return None;
    }
    let i = xs.partition_point(|&v| v < x);
    let candidates = [i.checked_sub(1), (i < xs.len()).then_some(i)];
    candidates
        .into_iter()
        .flatten()
        .min_by(|&a, &b| (xs[a] - x).abs().total_cmp(&(xs[b] - x).abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Interpolation between samples, in log where asked (the geometric mean at the middle of
    /// a decade step), and the nearest index on either side.
    #[test]
    fn interpolation_and_nearest() {
        let xs = [0.0, 1.0, 2.0, 2.0, 4.0];
        let ys = [1.0, 3.0, 5.0, 50.0, 500.0];
        assert_eq!(interpolate(&xs, &ys, 0.5, false), Some(2.0));
        assert_eq!(interpolate(&xs, &ys, 2.0, false), Some(50.0));
        let g = interpolate(&xs, &ys, 3.0, true).unwrap();
        assert!((g - 50.0 * 10f64.sqrt()).abs() < 1e-9);
        assert_eq!(interpolate(&xs, &ys, -0.1, false), None);
        assert_eq!(interpolate(&xs, &ys, 4.1, false), None);
        assert_eq!(nearest_index(&xs, 1.4), Some(1));
        assert_eq!(nearest_index(&xs, 3.5), Some(4));
        assert_eq!(nearest_index(&xs, -9.0), Some(0));
        assert_eq!(
            nearest([(0.0, 0.0), (10.0, 0.0), (3.0, 4.0)], 2.0, 3.0),
            Some((2, 2f64.sqrt()))
        );
        assert_eq!(nearest([(100.0, 0.0)], 0.0, 0.0), None);
    }
}
