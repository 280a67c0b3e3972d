//! The sky map: stars by magnitude, the band the gimbal scans over one orbit, the sun, moon and
//! earth exclusion regions, and the sighted stars (spec §2–3).
//!
//! Projection: equirectangular in the *orbit frame* — x = orbit longitude λ of a direction u,
//! measured in the orbit plane from the ascending node N toward n × N (the orbit angle at which
//! the zenith passes the star's projection, i.e. the orbit angle of its first crossing), y =
//! latitude asin(u·n) above the orbit plane, degrees. In this frame the region the tracker scans
//! over an orbit is a set of latitude bands: a star at latitude φ is crossed at γ₁ = φ and, half an
//! orbit later, at γ₂ = ±180° − φ (sign of φ); it is seen when γ lies in the gimbal freedom and
//! clears the earth limb plus margin. For an equatorial orbit with Ω = 0, λ is the right
//! ascension and φ the declination.
//!
//! The sun is held fixed over the orbit (as availability does); the moon and the earth are drawn
//! where they are at orbit angle 0.

use crate::plot::{
    Area, BLUE, CAPTION_SIZE, DrawResult, FONT, GREY, INK, LABEL_SIZE, Mark, ORANGE, PURPLE, SKY,
    VERMILLION, clip_to_strip, fmt_num, legend, render,
};
use crate::{ChartError, ChartSize};
use nalgebra::Vector3;
use pads_core::ResolvedScenario;
use pads_core::availability::{AvailabilityResult, Crossing};
use pads_core::catalog::PreparedCatalog;
use plotters::prelude::*;

/// At most this many background stars are drawn (brightest first); sighted stars always are.
pub const MAX_BACKGROUND_STARS: usize = 2500;
/// Background stars are drawn down to this many magnitudes fainter than the tracker's limit.
pub const FAINTER_THAN_LIMIT_MAG: f64 = 1.0;

/// Orbit-frame axes: n (orbit normal), N (ascending node), m = n × N.
struct OrbitFrame {
    n: Vector3<f64>,
    node: Vector3<f64>,
    m: Vector3<f64>,
}

impl OrbitFrame {
    fn new(scenario: &ResolvedScenario) -> Self {
        let n = scenario.orbit.normal();
        let node = scenario.orbit.ascending_node();
        Self {
            n,
            node,
            m: n.cross(&node),
        }
    }

    /// (λ in [0, 360), φ) of a unit vector, degrees.
    fn lon_lat(&self, u: &Vector3<f64>) -> (f64, f64) {
        let lon = u
            .dot(&self.m)
            .atan2(u.dot(&self.node))
            .to_degrees()
            .rem_euclid(360.0);
        let lat = u.dot(&self.n).clamp(-1.0, 1.0).asin().to_degrees();
        (lon, lat)
    }
}

/// Latitude intervals [lo, hi] (degrees) whose stars are seen at the given crossing.
pub fn scanned_bands(scenario: &ResolvedScenario, crossing: Crossing) -> Vec<(f64, f64)> {
    const STEP_DEG: f64 = 0.1;
    let t = &scenario.tracker;
    let rho = scenario.orbit.earth_angular_radius_deg();
    let seen = |lat: f64| {
        let gamma = match crossing {
            Crossing::First => lat,
            Crossing::Second if lat >= 0.0 => 180.0 - lat,
            Crossing::Second => -180.0 - lat,
        };
        t.gimbal_margin_deg(gamma) >= 0.0 && t.earth_margin_at_deg(gamma, rho) >= 0.0
    };
    let steps = (180.0 / STEP_DEG).round() as usize;
    let mut bands = Vec::new();
    let mut start: Option<f64> = None;
    for k in 0..=steps {
        let lat = -90.0 + k as f64 * STEP_DEG;
        match (seen(lat), start) {
            (true, None) => start = Some(lat),
            (false, Some(s)) => {
                bands.push((s, lat - STEP_DEG));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        bands.push((s, 90.0));
    }
    bands
}

/// Polygons (already split at λ = 0/360) of the region within `half_angle_deg` of `centre`.
fn cone_polygons(
    frame: &OrbitFrame,
    centre: &Vector3<f64>,
    half_angle_deg: f64,
) -> Vec<Vec<(f64, f64)>> {
    const POINTS: usize = 144;
    // Orthonormal a, b ⟂ centre.
    let helper = if centre.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let a = centre.cross(&helper).normalize();
    let b = centre.cross(&a);
    let (se, ce) = half_angle_deg.to_radians().sin_cos();
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(POINTS + 4);
    for k in 0..POINTS {
        let th = k as f64 / POINTS as f64 * std::f64::consts::TAU;
        let u = centre * ce + (a * th.cos() + b * th.sin()) * se;
        let (lon, lat) = frame.lon_lat(&u);
        let lon = match pts.last() {
            Some(&(prev, _)) => prev + pads_core::tracker::wrap_deg(lon - prev),
            None => lon,
        };
        pts.push((lon, lat));
    }
    let (first, last) = (pts[0], pts[POINTS - 1]);
    let winding = last.0 + pads_core::tracker::wrap_deg(first.0 - last.0) - first.0;
    if winding.abs() > 180.0 {
        // The cone contains a pole of the orbit frame: close the polygon along that pole's edge.
        let pole_lat = if centre.dot(&frame.n) > 0.0 {
            90.0
        } else {
            -90.0
        };
        let end = first.0 + winding;
        pts.push((end, first.1));
        pts.push((end, pole_lat));
        pts.push((first.0, pole_lat));
    }
    let mut out = Vec::new();
    for offset in [-720.0, -360.0, 0.0, 360.0, 720.0] {
        let shifted: Vec<(f64, f64)> = pts.iter().map(|&(x, y)| (x + offset, y)).collect();
        let clipped = clip_to_strip(&shifted, 0.0, 360.0);
        if !clipped.is_empty() {
            out.push(clipped);
        }
    }
    out
}

/// Marker radius of a star of magnitude `mag`, pixels.
fn star_radius_px(mag: f64) -> u32 {
    (4.6 - 0.8 * mag).round().clamp(1.0, 7.0) as u32
}

/// The sky map of one availability run (see the module documentation).
///
/// `catalog` must be the prepared catalog `result` was computed from.
pub fn sky_map_svg(
    scenario: &ResolvedScenario,
    catalog: &PreparedCatalog,
    result: &AvailabilityResult,
    size: ChartSize,
) -> Result<String, ChartError> {
    render(size, |root| draw(root, scenario, catalog, result))
}

fn draw(
    root: &Area<'_>,
    scenario: &ResolvedScenario,
    catalog: &PreparedCatalog,
    result: &AvailabilityResult,
) -> DrawResult {
    let frame = OrbitFrame::new(scenario);
    let t = &scenario.tracker;
    let caption = format!(
        "Sky, orbit frame — {} sightings of {} stars ≤ {} {} ({})",
        result.sightings.len(),
        distinct_stars(result),
        fmt_num(t.mag_limit, 1),
        result.catalog.magnitude_system.label(),
        result.catalog.name,
    );
    let mut chart = ChartBuilder::on(root)
        .margin(10)
        .margin_top(34)
        .caption(caption, (FONT, CAPTION_SIZE))
        .x_label_area_size(38)
        .y_label_area_size(48)
        .build_cartesian_2d(0f64..360f64, -90f64..90f64)?;
    chart
        .configure_mesh()
        .x_labels(13)
        .y_labels(7)
        .x_desc("orbit longitude from the ascending node, deg (RA for an equatorial orbit, Ω = 0)")
        .y_desc("latitude above the orbit plane, deg")
        .label_style((FONT, LABEL_SIZE))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;

    // Scanned bands.
    for (crossing, colour) in [(Crossing::First, SKY), (Crossing::Second, ORANGE)] {
        for (lo, hi) in scanned_bands(scenario, crossing) {
            chart.draw_series(std::iter::once(Rectangle::new(
                [(0.0, lo), (360.0, hi)],
                colour.mix(0.18).filled(),
            )))?;
        }
    }

    // Exclusion regions.
    let sun = scenario.sun_direction();
    for poly in cone_polygons(&frame, &sun, t.sun_exclusion_deg) {
        chart.draw_series(std::iter::once(Polygon::new(
            poly,
            ORANGE.mix(0.35).filled(),
        )))?;
    }
    let earth_nadir = -scenario.orbit.zenith_at(0.0);
    let earth_r = scenario.orbit.earth_angular_radius_deg() + t.earth_margin_deg;
    for poly in cone_polygons(&frame, &earth_nadir, earth_r.min(179.0)) {
        chart.draw_series(std::iter::once(Polygon::new(poly, GREY.mix(0.35).filled())))?;
    }
    // Nadir track: the earth moves along the orbit plane.
    chart.draw_series(std::iter::once(PathElement::new(
        vec![(0.0, 0.0), (360.0, 0.0)],
        GREY.stroke_width(1),
    )))?;
    let moon = match (scenario.epoch.as_ref(), t.moon_exclusion_deg) {
        (Some(epoch), Some(excl)) => {
            let m = pads_core::astro::moon::moon_direction(epoch);
            for poly in cone_polygons(&frame, &m, excl) {
                chart.draw_series(std::iter::once(Polygon::new(
                    poly,
                    PURPLE.mix(0.3).filled(),
                )))?;
            }
            Some(m)
        }
        _ => None,
    };

    // Background stars, brightest first.
    let faint = t.mag_limit + FAINTER_THAN_LIMIT_MAG;
    let n = catalog.count_brighter_than(faint).min(MAX_BACKGROUND_STARS);
    let mut stars = Vec::with_capacity(n);
    for k in 0..n {
        let (lon, lat) = frame.lon_lat(&catalog.unit(k));
        let mag = catalog.mag[k];
        let colour = if mag <= t.mag_limit { INK } else { GREY };
        stars.push(Circle::new(
            (lon, lat),
            star_radius_px(mag),
            colour.filled(),
        ));
    }
    chart.draw_series(stars)?;

    // Sighted stars: a ring per crossing.
    let mut sighted = vec![0u8; catalog.catalog.stars.len()];
    for s in &result.sightings {
        if let Some(flag) = sighted.get_mut(s.star.catalog_index as usize) {
            *flag |= match s.crossing {
                Crossing::First => 1,
                Crossing::Second => 2,
            };
        }
    }
    let bright = catalog.count_brighter_than(t.mag_limit);
    let mut rings = Vec::new();
    for k in 0..bright {
        let flag = sighted[catalog.star_index[k] as usize];
        if flag == 0 {
            continue;
        }
        let (lon, lat) = frame.lon_lat(&catalog.unit(k));
        let r = star_radius_px(catalog.mag[k]);
        if flag & 1 != 0 {
            rings.push(Circle::new((lon, lat), r + 3, BLUE.stroke_width(2)));
        }
        if flag & 2 != 0 {
            rings.push(Circle::new((lon, lat), r + 6, VERMILLION.stroke_width(2)));
        }
    }
    chart.draw_series(rings)?;

    // Sun and moon centres.
    let (slon, slat) = frame.lon_lat(&sun);
    chart.draw_series(std::iter::once(Circle::new(
        (slon, slat),
        7,
        ORANGE.filled(),
    )))?;
    if let Some(m) = moon {
        let (mlon, mlat) = frame.lon_lat(&m);
        chart.draw_series(std::iter::once(Circle::new(
            (mlon, mlat),
            6,
            PURPLE.filled(),
        )))?;
    }

    let (w, _) = root.dim_in_pixel();
    let mut entries = vec![
        ("scanned, 1st crossing".to_string(), Mark::Region(SKY, 0.35)),
        ("2nd crossing".to_string(), Mark::Region(ORANGE, 0.3)),
        (
            format!("sun {}°", fmt_num(t.sun_exclusion_deg, 0)),
            Mark::Region(ORANGE, 0.6),
        ),
        ("earth at t = 0".to_string(), Mark::Region(GREY, 0.5)),
    ];
    if moon.is_some() {
        entries.push(("moon at t = 0".to_string(), Mark::Region(PURPLE, 0.5)));
    }
    entries.push(("sighted 1st".to_string(), Mark::Dot(BLUE)));
    entries.push(("sighted 2nd".to_string(), Mark::Dot(VERMILLION)));
    legend(root, w as i32 - 12, 8, &entries)?;
    Ok(())
}

/// Number of distinct stars among the sightings.
fn distinct_stars(result: &AvailabilityResult) -> usize {
    let mut ids: Vec<u32> = result
        .sightings
        .iter()
        .map(|s| s.star.catalog_index)
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids.len()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::Scenario;

    fn resolved(json: &str) -> ResolvedScenario {
        Scenario::from_json(json).unwrap().resolve().unwrap()
    }

    /// Spec §3: equatorial orbit, boresight S ±45° sees every star with δ ≤ −45° at both
    /// crossings, and nothing else. The band edges are sampled at 0.1°, so they are exact here.
    #[test]
    fn bands_of_the_report_baseline() {
        let s = resolved(r#"{"fidelity": "seed1974"}"#);
        assert_eq!(scanned_bands(&s, Crossing::First), vec![(-90.0, -45.0)]);
        let second = scanned_bands(&s, Crossing::Second);
        assert_eq!(second.len(), 1);
        assert!((second[0].0 + 90.0).abs() < 1e-9 && (second[0].1 + 45.0).abs() < 1e-9);
    }

    /// A zenith tracker ±45° sees latitudes |φ| ≤ 45° at the first crossing and nothing at the
    /// second (γ₂ = ±180° − φ lies outside ±45°).
    #[test]
    fn bands_of_a_zenith_tracker() {
        let s = resolved(r#"{"catalog": "seed1974", "tracker": {"boresight": "zenith"}}"#);
        let first = scanned_bands(&s, Crossing::First);
        assert_eq!(first.len(), 1);
        assert!((first[0].0 + 45.0).abs() < 1e-9 && (first[0].1 - 45.0).abs() < 1e-9);
        assert!(scanned_bands(&s, Crossing::Second).is_empty());
    }

    /// The orbit frame of an equatorial orbit with Ω = 0 is RA/Dec.
    #[test]
    fn orbit_frame_is_ra_dec_for_equatorial_orbits() {
        let s = resolved(r#"{"catalog": "seed1974"}"#);
        let f = OrbitFrame::new(&s);
        let u = pads_core::catalog::unit_vector(123.4, -56.7);
        let (lon, lat) = f.lon_lat(&u);
        assert!((lon - 123.4).abs() < 1e-9 && (lat + 56.7).abs() < 1e-9);
    }

    /// A cone around the orbit pole closes along the pole edge and covers the cap: its polygon
    /// spans all longitudes.
    #[test]
    fn polar_cone_is_a_cap() {
        let s = resolved(r#"{"catalog": "seed1974"}"#);
        let f = OrbitFrame::new(&s);
        let polys = cone_polygons(&f, &Vector3::new(0.0, 0.0, 1.0), 20.0);
        let xs: Vec<f64> = polys.iter().flatten().map(|p| p.0).collect();
        let ys: Vec<f64> = polys.iter().flatten().map(|p| p.1).collect();
        assert!(xs.iter().cloned().fold(f64::INFINITY, f64::min) < 1.0);
        assert!(xs.iter().cloned().fold(0.0, f64::max) > 359.0);
        assert!(ys.iter().all(|&y| y >= 70.0 - 1e-9));
    }
}
