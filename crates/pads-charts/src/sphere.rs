//! Directions on the sky as longitude/latitude in a frame, regions of the sky (cones, latitude
//! bands) as polygons in such a frame, and the Hammer–Aitoff projection.

use crate::layout::{AxisSpec, Block, FigureSpec, LegendEntry, PanelLayout, PanelSpec, RowSpec};
use nalgebra::Vector3;
use pads_core::tracker::wrap_deg;
use std::f64::consts::SQRT_2;

/// A longitude/latitude frame: latitude from the plane ⟂ `pole`, longitude from `x` toward
/// `pole × x`.
#[derive(Debug, Clone, Copy)]
pub struct SphereFrame {
    /// Latitude +90°.
    pub pole: Vector3<f64>,
    /// Longitude 0, latitude 0.
    pub x: Vector3<f64>,
    /// Longitude +90°, latitude 0.
    pub y: Vector3<f64>,
}

impl SphereFrame {
    /// The frame of `pole` with longitude 0 along `x` (⟂ `pole`).
    pub fn new(pole: Vector3<f64>, x: Vector3<f64>) -> Self {
        Self {
            pole,
            x,
            y: pole.cross(&x),
        }
    }
    /// Right ascension and declination (the axes of the run's frame).
    pub fn equatorial() -> Self {
        Self::new(Vector3::z(), Vector3::x())
    }
    /// (longitude in [0, 360), latitude) of a unit vector, degrees.
    pub fn lon_lat(&self, u: &Vector3<f64>) -> (f64, f64) {
        let lon = u
            .dot(&self.y)
            .atan2(u.dot(&self.x))
            .to_degrees()
            .rem_euclid(360.0);
        let lat = u.dot(&self.pole).clamp(-1.0, 1.0).asin().to_degrees();
        (lon, lat)
    }
    /// Unit vector of a longitude and latitude, degrees.
    pub fn unit(&self, lon_deg: f64, lat_deg: f64) -> Vector3<f64> {
        let (so, co) = lon_deg.to_radians().sin_cos();
        let (sa, ca) = lat_deg.to_radians().sin_cos();
        (self.x * co + self.y * so) * ca + self.pole * sa
    }
}

/// Points of the circle at `half_angle_deg` from `centre`, counter-clockwise about it.
pub fn cone_boundary(
    centre: &Vector3<f64>,
    half_angle_deg: f64,
    points: usize,
) -> Vec<Vector3<f64>> {
    let helper = if centre.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let a = centre.cross(&helper).normalize();
    let b = centre.cross(&a);
    let (se, ce) = half_angle_deg.to_radians().sin_cos();
    (0..points)
        .map(|k| {
            let th = k as f64 / points as f64 * std::f64::consts::TAU;
            centre * ce + (a * th.cos() + b * th.sin()) * se
        })
        .collect()
}

/// The boundary of the region lon ∈ [lon_a, lon_b], lat ∈ [lat_lo, lat_hi] of `frame`, sampled
/// at most every `step_deg` (latitudes kept 0.01° off the poles, where longitude is undefined).
pub fn sector_boundary(
    frame: &SphereFrame,
    (lon_a, lon_b): (f64, f64),
    (lat_lo, lat_hi): (f64, f64),
    step_deg: f64,
) -> Vec<Vector3<f64>> {
    let lat_lo = lat_lo.max(-89.99);
    let lat_hi = lat_hi.min(89.99);
    let steps = |a: f64, b: f64| ((b - a).abs() / step_deg).ceil().max(1.0) as usize;
    let mut pts = Vec::new();
    let (nl, nh) = (steps(lon_a, lon_b), steps(lat_lo, lat_hi));
    for k in 0..nl {
        pts.push(frame.unit(lon_a + (lon_b - lon_a) * k as f64 / nl as f64, lat_lo));
    }
    for k in 0..nh {
        pts.push(frame.unit(lon_b, lat_lo + (lat_hi - lat_lo) * k as f64 / nh as f64));
    }
    for k in 0..nl {
        pts.push(frame.unit(lon_b - (lon_b - lon_a) * k as f64 / nl as f64, lat_hi));
    }
    for k in 0..nh {
        pts.push(frame.unit(lon_a, lat_hi - (lat_hi - lat_lo) * k as f64 / nh as f64));
    }
    pts
}

/// The region bounded by the closed curve `boundary` as polygons in (longitude, latitude) of
/// `frame`, longitudes within [`lon_min`, `lon_min` + 360]. `contains_pole` says whether the
/// region holds the frame's +90° pole: a boundary that winds once around the poles is closed
/// along the edge of the pole inside (+90° or −90°). Edges are densified to at most 2° so that a
/// projection of the vertices follows the region's sides.
pub fn region_polygons(
    frame: &SphereFrame,
    boundary: &[Vector3<f64>],
    contains_pole: bool,
    lon_min: f64,
) -> Vec<Vec<(f64, f64)>> {
    if boundary.len() < 3 {
        return vec![];
    }
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(boundary.len() + 4);
    for u in boundary {
        let (lon, lat) = frame.lon_lat(u);
        let lon = match pts.last() {
            Some(&(prev, _)) => prev + wrap_deg(lon - prev),
            None => lon,
        };
        pts.push((lon, lat));
    }
    let (first, last) = (pts[0], pts[pts.len() - 1]);
    let winding = last.0 + wrap_deg(first.0 - last.0) - first.0;
    if winding.abs() > 180.0 {
        // Around a pole: close along the edge of the pole inside the region.
        let pole_lat = if contains_pole { 90.0 } else { -90.0 };
        let end = first.0 + winding;
        pts.push((end, first.1));
        pts.push((end, pole_lat));
        pts.push((first.0, pole_lat));
    }
    let mut out = Vec::new();
    for k in -3..=3 {
        let offset = 360.0 * k as f64;
        let shifted: Vec<(f64, f64)> = pts.iter().map(|&(x, y)| (x + offset, y)).collect();
        let clipped = crate::plot::clip_to_strip(&shifted, lon_min, lon_min + 360.0);
        if !clipped.is_empty() {
            out.push(densify(&clipped, 2.0));
        }
    }
    out
}

/// A closed polygon with extra vertices so that no edge is longer than `max_deg`.
fn densify(poly: &[(f64, f64)], max_deg: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(poly.len() * 2);
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let n = ((b.0 - a.0).hypot(b.1 - a.1) / max_deg).ceil().max(1.0) as usize;
        for k in 0..n {
            let t = k as f64 / n as f64;
            out.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
        }
    }
    out
}

/// Union of closed intervals, sorted and merged.
pub fn merge_intervals(mut v: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (lo, hi) in v {
        match out.last_mut() {
            Some(last) if lo <= last.1 => last.1 = last.1.max(hi),
            _ => out.push((lo, hi)),
        }
    }
    out
}

/// Half-width of the Hammer–Aitoff ellipse in projection units (2√2); its half-height is √2.
pub const HAMMER_HALF_WIDTH: f64 = 2.0 * SQRT_2;
/// Half-height of the Hammer–Aitoff ellipse in projection units.
pub const HAMMER_HALF_HEIGHT: f64 = SQRT_2;

/// A figure of one Hammer–Aitoff map under its legend: the panel `id`, unframed and without
/// ticks, its plot at 2:1 (the sky's celestial view, the mounting map).
pub(crate) fn hammer_figure_spec(
    id: &'static str,
    caption: String,
    legend: Vec<LegendEntry>,
) -> FigureSpec {
    let mut panel = PanelSpec::new(
        id,
        AxisSpec::bare(-HAMMER_HALF_WIDTH, HAMMER_HALF_WIDTH),
        AxisSpec::bare(-HAMMER_HALF_HEIGHT, HAMMER_HALF_HEIGHT),
        "",
        "",
    );
    panel.frame = false;
    FigureSpec {
        caption,
        blocks: vec![
            Block::Legend(legend),
            Block::Row(RowSpec {
                panels: vec![panel],
                weight: 1.0,
                min_plot_h: 120,
                plot_aspect: Some(0.5),
            }),
        ],
    }
}

/// Fits the ellipse into a laid-out Hammer panel, `side_px` free left and right and 2 px above
/// and below: the panel's axes become projection units at one scale (x and y alike). Returns
/// the ellipse's width in pixels.
pub(crate) fn fit_hammer_ellipse(p: &mut PanelLayout, side_px: f64) -> f64 {
    let r = p.plot_px;
    let scale = ((r.width as f64 - 2.0 * side_px) / (2.0 * HAMMER_HALF_WIDTH))
        .min((r.height as f64 - 4.0) / (2.0 * HAMMER_HALF_HEIGHT))
        .max(1e-3);
    let (hw, hh) = (r.width as f64 / 2.0 / scale, r.height as f64 / 2.0 / scale);
    p.x.lo = -hw;
    p.x.hi = hw;
    p.y.lo = -hh;
    p.y.hi = hh;
    2.0 * HAMMER_HALF_WIDTH * scale
}

/// Hammer–Aitoff projection of longitude λ ∈ [−180°, 180°] and latitude φ (degrees):
/// x = 2√2 cos φ sin(λ/2) / √(1 + cos φ cos(λ/2)), y = √2 sin φ / √(1 + cos φ cos(λ/2)).
/// The whole sky fills the ellipse (x/2√2)² + (y/√2)² ≤ 1.
pub fn hammer(lon_deg: f64, lat_deg: f64) -> (f64, f64) {
    let (sl, cl) = (lon_deg.to_radians() / 2.0).sin_cos();
    let (sp, cp) = lat_deg.to_radians().sin_cos();
    let d = (1.0 + cp * cl).sqrt();
    (2.0 * SQRT_2 * cp * sl / d, SQRT_2 * sp / d)
}

/// The inverse of [`hammer`]: (λ, φ) in degrees of a point inside the ellipse, `None` outside.
/// With z = √(1 − (x/4)² − (y/2)²): λ = 2 atan2(z x, 2(2z² − 1)), φ = asin(z y).
pub fn inverse_hammer(x: f64, y: f64) -> Option<(f64, f64)> {
    let e = (x / HAMMER_HALF_WIDTH).powi(2) + (y / HAMMER_HALF_HEIGHT).powi(2);
    if e.is_nan() || e > 1.0 {
        return None;
    }
    let z = (1.0 - (x / 4.0).powi(2) - (y / 2.0).powi(2)).sqrt();
    let lon = 2.0 * (z * x).atan2(2.0 * (2.0 * z * z - 1.0));
    let lat = (z * y).clamp(-1.0, 1.0).asin();
    Some((lon.to_degrees(), lat.to_degrees()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact values of the Hammer–Aitoff formulas: the centre, the ends of the equator
    /// (±2√2, 0), the poles (0, ±√2), and (λ, φ) = (90°, 0): x = 2√2 sin 45°/√(1 + cos 45°) =
    /// 2/√(1 + 1/√2); (0, 45°): y = √2 sin 45°/√(1 + cos 45°) = 1/√(1 + 1/√2). Tolerance: a few
    /// ulps of the trigonometry.
    #[test]
    fn hammer_at_known_points() {
        let close = |a: (f64, f64), b: (f64, f64)| {
            assert!(
                (a.0 - b.0).abs() < 1e-14 && (a.1 - b.1).abs() < 1e-14,
                "{a:?} {b:?}"
            );
        };
        close(hammer(0.0, 0.0), (0.0, 0.0));
        close(hammer(180.0, 0.0), (2.0 * SQRT_2, 0.0));
        close(hammer(-180.0, 0.0), (-2.0 * SQRT_2, 0.0));
        close(hammer(0.0, 90.0), (0.0, SQRT_2));
        close(hammer(123.0, -90.0), (0.0, -SQRT_2));
        let k = 1.0 / (1.0 + 1.0 / SQRT_2).sqrt();
        close(hammer(90.0, 0.0), (2.0 * k, 0.0));
        close(hammer(0.0, 45.0), (0.0, k));
    }

    /// Inverse projection round trip over a grid of the sky (away from the λ = ±180° seam,
    /// where the two edges of the ellipse are the same meridian), and points outside the
    /// ellipse refused. Tolerance: 1e-9° (the inverse's asin/atan2 near the poles).
    #[test]
    fn inverse_hammer_round_trip() {
        for i in -17..=17 {
            for j in -8..=8 {
                let (lon, lat) = (i as f64 * 10.0 + 0.5, j as f64 * 10.0 + 0.25);
                let (x, y) = hammer(lon, lat);
                let (l2, p2) = inverse_hammer(x, y).unwrap();
                assert!(
                    (l2 - lon).abs() < 1e-9 && (p2 - lat).abs() < 1e-9,
                    "{lon} {lat}"
                );
            }
        }
        assert!(inverse_hammer(2.0 * SQRT_2 + 1e-6, 0.0).is_none());
        assert!(inverse_hammer(2.0, 1.2).is_none());
        assert!(inverse_hammer(f64::NAN, 0.0).is_none());
    }

    /// A cone around the frame's pole closes along the pole edge and covers the cap: its
    /// polygon spans all longitudes; a sector's polygon keeps its corners.
    #[test]
    fn polar_cone_is_a_cap_and_sectors_keep_corners() {
        let f = SphereFrame::equatorial();
        let cap = cone_boundary(&Vector3::z(), 20.0, 144);
        let polys = region_polygons(&f, &cap, true, 0.0);
        let xs: Vec<f64> = polys.iter().flatten().map(|p| p.0).collect();
        let ys: Vec<f64> = polys.iter().flatten().map(|p| p.1).collect();
        assert!(xs.iter().cloned().fold(f64::INFINITY, f64::min) < 1.0);
        assert!(xs.iter().cloned().fold(0.0, f64::max) > 359.0);
        assert!(ys.iter().all(|&y| y >= 70.0 - 1e-9));
        let s = sector_boundary(&f, (10.0, 50.0), (-30.0, 20.0), 2.0);
        let polys = region_polygons(&f, &s, false, -180.0);
        assert_eq!(polys.len(), 1);
        for corner in [(10.0, -30.0), (50.0, 20.0)] {
            assert!(
                polys[0]
                    .iter()
                    .any(|p| (p.0 - corner.0).abs() < 1e-9 && (p.1 - corner.1).abs() < 1e-9)
            );
        }
        assert_eq!(
            merge_intervals(vec![(3.0, 5.0), (-1.0, 1.0), (0.5, 2.0)]),
            vec![(-1.0, 2.0), (3.0, 5.0)]
        );
    }
}
