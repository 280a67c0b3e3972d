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
//! The sun is held fixed over the orbit (as availability does); the moon (seen from the
//! spacecraft, as availability's moon test) and the earth are drawn where they are at orbit
//! angle 0. [`SkyChart`] gives the layout and a pick of the star under the cursor.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, layout,
};
use crate::pick::{DrawnStar, StarReadout, drawn_stars, marker_scale, nearest, star_readout};
use crate::plot::{
    BLUE, GREY, INK, Mark, ORANGE, PURPLE, Pen, SKY, VERMILLION, draw_over, draw_under, fmt_num,
    px, render_figure,
};
use crate::sphere::{SphereFrame, cone_boundary, region_polygons};
use crate::{ChartError, ChartSize};
use nalgebra::Vector3;
use pads_core::ResolvedScenario;
use pads_core::availability::{AvailabilityInput, AvailabilityResult, Crossing};
use pads_core::catalog::PreparedCatalog;
use pads_core::orbit::Orbit;
use pads_core::tracker::TrackerConfig;
use plotters::prelude::*;
use serde::Serialize;

pub use crate::pick::{FAINTER_THAN_LIMIT_MAG, MAX_BACKGROUND_STARS};

/// The orbit frame: latitude from the orbit plane (pole n), longitude from the ascending node.
pub fn orbit_frame(orbit: &Orbit) -> SphereFrame {
    SphereFrame::new(orbit.normal(), orbit.ascending_node())
}

/// Latitude intervals [lo, hi] (degrees) whose stars are seen at the given crossing: sampled
/// every 0.1°, each edge refined by bisection to 10⁻⁹°.
pub fn scanned_bands(
    orbit: &Orbit,
    tracker: &TrackerConfig,
    crossing: Crossing,
) -> Vec<(f64, f64)> {
    const STEP_DEG: f64 = 0.1;
    let rho = orbit.earth_angular_radius_deg();
    let seen = |lat: f64| {
        let gamma = match crossing {
            Crossing::First => lat,
            Crossing::Second if lat >= 0.0 => 180.0 - lat,
            Crossing::Second => -180.0 - lat,
        };
        tracker.gimbal_margin_deg(gamma) >= 0.0 && tracker.earth_margin_at_deg(gamma, rho) >= 0.0
    };
    // The edge between a (seen == s) and b (seen != s).
    let edge = |mut a: f64, mut b: f64| {
        let s = seen(a);
        while (b - a).abs() > 1e-9 {
            let m = 0.5 * (a + b);
            if seen(m) == s {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    let steps = (180.0 / STEP_DEG).round() as usize;
    let mut bands = Vec::new();
    let mut start: Option<f64> = None;
    let mut prev_lat = -90.0;
    for k in 0..=steps {
        let lat = -90.0 + k as f64 * STEP_DEG;
        match (seen(lat), start) {
            (true, None) => start = Some(if k == 0 { lat } else { edge(lat, prev_lat) }),
            (false, Some(s)) => {
                bands.push((s, edge(prev_lat, lat)));
                start = None;
            }
            _ => {}
        }
        prev_lat = lat;
    }
    if let Some(s) = start {
        bands.push((s, 90.0));
    }
    bands
}

/// Polygons (split at λ = 0/360) of the region within `half_angle_deg` of `centre`.
fn cone_polygons(
    frame: &SphereFrame,
    centre: &Vector3<f64>,
    half_angle_deg: f64,
) -> Vec<Vec<(f64, f64)>> {
    let boundary = cone_boundary(centre, half_angle_deg, 144);
    region_polygons(frame, &boundary, centre.dot(&frame.pole) > 0.0, 0.0)
}

/// Unit vector from the spacecraft to the moon at orbit angle α of a dated run with the moon
/// test on (as availability's moon test: the geocentric moon position minus the spacecraft's).
pub(crate) fn moon_from_spacecraft(
    input: &AvailabilityInput<'_>,
    orbit_angle_rad: f64,
) -> Option<Vector3<f64>> {
    let epoch = input.epoch.as_ref()?;
    input.tracker.moon_exclusion_deg?;
    let t = epoch.plus_seconds(orbit_angle_rad / input.orbit.rate_rad_s());
    let moon_km =
        pads_core::astro::moon::moon_direction(&t) * pads_core::astro::moon::moon_distance_km(&t);
    let sc_km = input.orbit.zenith_at(orbit_angle_rad) * input.orbit.radius_km;
    Some((moon_km - sc_km).normalize())
}

/// Radius of the first- and second-crossing rings beyond a star's marker at a marker scale.
fn ring_offsets_px(scale: f64) -> (u32, u32) {
    (
        (3.0 * scale).round().max(2.0) as u32,
        (6.0 * scale).round().max(4.0) as u32,
    )
}

/// The stars' markers inside `clip` (dots by brightness), then the sighted stars' rings.
pub(crate) fn draw_stars(
    root: &crate::plot::Area<'_>,
    stars: &[DrawnStar],
    clip: &crate::layout::RectPx,
    scale: f64,
) -> crate::plot::DrawResult {
    let inside = |s: &&DrawnStar| clip.contains(s.pos.0, s.pos.1);
    let at = |s: &DrawnStar| (px(s.pos.0), px(s.pos.1));
    for s in stars.iter().filter(inside) {
        let colour = if s.bright { INK } else { GREY };
        root.draw(&Circle::new(at(s), s.radius_px, colour.filled()))?;
    }
    let (ring1, ring2) = ring_offsets_px(scale);
    for s in stars.iter().filter(inside) {
        if s.first {
            root.draw(&Circle::new(
                at(s),
                s.radius_px + ring1,
                BLUE.stroke_width(2),
            ))?;
        }
        if s.second {
            root.draw(&Circle::new(
                at(s),
                s.radius_px + ring2,
                VERMILLION.stroke_width(2),
            ))?;
        }
    }
    Ok(())
}

/// Number of distinct stars among the sightings.
pub(crate) fn distinct_stars(result: &AvailabilityResult) -> usize {
    let mut ids: Vec<u32> = result
        .sightings
        .iter()
        .map(|s| s.star.catalog_index)
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids.len()
}

/// What the sky map shows under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SkyReadout {
    /// Orbit-frame longitude at the cursor, deg.
    pub orbit_lon_deg: f64,
    /// Orbit-frame latitude at the cursor, deg.
    pub orbit_lat_deg: f64,
    /// The drawn star nearest to the cursor (within [`crate::pick::PICK_RADIUS_PX`]).
    pub star: Option<StarReadout>,
}

/// The sky map of one availability run, laid out.
pub struct SkyChart<'a> {
    input: AvailabilityInput<'a>,
    catalog: &'a PreparedCatalog,
    result: &'a AvailabilityResult,
    frame: SphereFrame,
    fig: Figure,
    stars: Vec<DrawnStar>,
    /// Marker scale ([`crate::pick::marker_scale`]).
    scale: f64,
}

/// The caption of a sky map: "Sky, `view` — N sightings of M stars ≤ limit (catalog)".
pub(crate) fn caption(view: &str, mag_limit: f64, result: &AvailabilityResult) -> String {
    format!(
        "Sky, {view} — {} sightings of {} stars ≤ {} {} ({})",
        result.sightings.len(),
        distinct_stars(result),
        fmt_num(mag_limit, 1),
        result.catalog.magnitude_system.label(),
        result.catalog.name,
    )
}

fn spec(caption: String, sun_exclusion_deg: f64, moon: bool) -> FigureSpec {
    let mut entries = vec![
        LegendEntry::new("scanned, 1st crossing", Mark::Region(SKY, 0.35)),
        LegendEntry::new("2nd crossing", Mark::Region(ORANGE, 0.3)),
        LegendEntry::new(
            format!("sun {}°", fmt_num(sun_exclusion_deg, 0)),
            Mark::Region(ORANGE, 0.6),
        ),
        LegendEntry::new("earth at t = 0", Mark::Region(GREY, 0.5)),
    ];
    if moon {
        entries.push(LegendEntry::new("moon at t = 0", Mark::Region(PURPLE, 0.5)));
    }
    entries.push(LegendEntry::new("sighted 1st", Mark::Ring(BLUE)));
    entries.push(LegendEntry::new("sighted 2nd", Mark::Ring(VERMILLION)));
    FigureSpec {
        caption,
        blocks: vec![
            Block::Legend(entries),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "sky",
                    AxisSpec::degrees(0.0, 360.0),
                    AxisSpec::degrees(-90.0, 90.0),
                    "orbit longitude from the ascending node, deg (RA for an equatorial orbit, Ω = 0)",
                    "latitude above the orbit plane, deg",
                )],
                weight: 1.0,
                min_plot_h: 120,
                plot_aspect: Some(0.5),
            }),
        ],
    }
}

/// The layout of a typical sky map, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec(
        "Sky, orbit frame — 114 sightings of 57 stars ≤ 3.5 V (hipparcos)".into(),
        45.0,
        true,
    )
}

impl<'a> SkyChart<'a> {
    /// The chart of `result`, computed with `input` from `catalog`.
    pub fn new(
        input: &AvailabilityInput<'a>,
        catalog: &'a PreparedCatalog,
        result: &'a AvailabilityResult,
        size: ChartSize,
    ) -> Self {
        let t = input.tracker;
        let spec = spec(
            caption("orbit frame", t.mag_limit, result),
            t.sun_exclusion_deg,
            moon_from_spacecraft(input, 0.0).is_some(),
        );
        let fig = layout(&spec, size.width_px, size.height_px);
        let p = fig.panel("sky");
        let scale = marker_scale(p.plot_px.width as f64);
        let frame = orbit_frame(input.orbit);
        let mut stars = drawn_stars(catalog, t.mag_limit, result, scale);
        for s in &mut stars {
            let (lon, lat) = frame.lon_lat(&s.u);
            s.pos = p.to_px(lon, lat);
        }
        Self {
            input: *input,
            catalog,
            result,
            frame,
            fig,
            stars,
            scale,
        }
    }

    /// Where the caption, legend and plot are, and the axes (x: orbit longitude, deg; y:
    /// latitude, deg).
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The orbit-frame position under the cursor and the nearest drawn star; `None` outside
    /// the plot.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<SkyReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let star = nearest(self.stars.iter().map(|s| s.pos), x_px, y_px)
            .map(|(i, d)| star_readout(self.catalog, self.stars[i].k, self.result, d));
        Some(SkyReadout {
            orbit_lon_deg: p.x.from_px(x_px),
            orbit_lat_deg: p.y.from_px(y_px),
            star,
        })
    }

    fn draw(&self, root: &crate::plot::Area<'_>) -> crate::plot::DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        let pen = Pen {
            area: root,
            panel: fig.panel("sky"),
        };
        let frame = &self.frame;
        let (orbit, t) = (self.input.orbit, self.input.tracker);
        for (crossing, colour) in [(Crossing::First, SKY), (Crossing::Second, ORANGE)] {
            for (lo, hi) in scanned_bands(orbit, t, crossing) {
                pen.rect((0.0, lo), (360.0, hi), colour.mix(0.18).filled())?;
            }
        }
        for poly in cone_polygons(frame, &self.input.sun, t.sun_exclusion_deg) {
            pen.polygon(&poly, ORANGE.mix(0.35).filled())?;
        }
        let earth_nadir = -orbit.zenith_at(0.0);
        let earth_r = orbit.earth_angular_radius_deg() + t.earth_margin_deg;
        for poly in cone_polygons(frame, &earth_nadir, earth_r.min(179.0)) {
            pen.polygon(&poly, GREY.mix(0.35).filled())?;
        }
        // Nadir track: the earth moves along the orbit plane.
        pen.line([(0.0, 0.0), (360.0, 0.0)], GREY.stroke_width(1))?;
        let moon = moon_from_spacecraft(&self.input, 0.0);
        if let (Some(m), Some(excl)) = (moon, t.moon_exclusion_deg) {
            for poly in cone_polygons(frame, &m, excl) {
                pen.polygon(&poly, PURPLE.mix(0.3).filled())?;
            }
        }
        let at = |u: &Vector3<f64>| frame.lon_lat(u);
        draw_stars(root, &self.stars, &pen.panel.plot_px, self.scale)?;
        let big = (7.0 * self.scale).round() as u32;
        pen.dots([at(&self.input.sun)], big, ORANGE.filled())?;
        if let Some(m) = moon {
            pen.dots([at(&m)], big - 1, PURPLE.filled())?;
        }
        draw_over(root, fig)
    }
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
    SkyChart::new(&scenario.availability_input(), catalog, result, size).svg()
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
        for crossing in [Crossing::First, Crossing::Second] {
            let b = scanned_bands(&s.orbit, &s.tracker, crossing);
            assert_eq!(b.len(), 1);
            assert!(
                (b[0].0 + 90.0).abs() < 1e-8 && (b[0].1 + 45.0).abs() < 1e-8,
                "{b:?}"
            );
        }
    }

    /// Band edges off the 0.1° sampling grid are found to 1e-8°: a gimbal of −37.123°…+45°
    /// about the zenith sees latitudes −37.123°…45° at the first crossing.
    #[test]
    fn band_edges_are_refined() {
        let s = resolved(
            r#"{"catalog": "seed1974", "tracker": {"boresight": "zenith", "gimbal_min_deg": -37.123}}"#,
        );
        let first = scanned_bands(&s.orbit, &s.tracker, Crossing::First);
        assert!((first[0].0 + 37.123).abs() < 1e-8, "{first:?}");
    }

    /// A zenith tracker ±45° sees latitudes |φ| ≤ 45° at the first crossing and nothing at the
    /// second (γ₂ = ±180° − φ lies outside ±45°).
    #[test]
    fn bands_of_a_zenith_tracker() {
        let s = resolved(r#"{"catalog": "seed1974", "tracker": {"boresight": "zenith"}}"#);
        let first = scanned_bands(&s.orbit, &s.tracker, Crossing::First);
        assert_eq!(first.len(), 1);
        assert!((first[0].0 + 45.0).abs() < 1e-8 && (first[0].1 - 45.0).abs() < 1e-8);
        assert!(scanned_bands(&s.orbit, &s.tracker, Crossing::Second).is_empty());
    }

    /// The orbit frame of an equatorial orbit with Ω = 0 is RA/Dec.
    #[test]
    fn orbit_frame_is_ra_dec_for_equatorial_orbits() {
        let s = resolved(r#"{"catalog": "seed1974"}"#);
        let f = orbit_frame(&s.orbit);
        let u = pads_core::catalog::unit_vector(123.4, -56.7);
        let (lon, lat) = f.lon_lat(&u);
        assert!((lon - 123.4).abs() < 1e-9 && (lat + 56.7).abs() < 1e-9);
    }

    /// Pick on the default scenario: at the marker of a sighted star (one with no other drawn
    /// star within the pick radius) the readout names it — name, HIP number, magnitude — with
    /// its sightings; the cursor's orbit longitude/latitude come from the layout's mapping.
    #[test]
    fn pick_names_the_star_under_the_cursor() {
        let s = resolved("{}");
        let catalog = pads_core::catalog::Catalog::hipparcos().prepare(s.epoch.as_ref());
        let input = s.availability_input();
        let r = pads_core::availability::compute(&input, &catalog);
        let chart = SkyChart::new(&input, &catalog, &r, ChartSize::new(800.0, 450.0).unwrap());
        let p = chart.layout().panels[0].clone();
        let f = orbit_frame(&s.orbit);
        let pos: Vec<(f64, f64)> = chart
            .stars
            .iter()
            .map(|d| {
                let (lon, lat) = f.lon_lat(&d.u);
                p.to_px(lon, lat)
            })
            .collect();
        let i = (0..chart.stars.len())
            .find(|&i| {
                (chart.stars[i].first || chart.stars[i].second)
                    && pos.iter().enumerate().all(|(j, q)| {
                        j == i
                            || (q.0 - pos[i].0).hypot(q.1 - pos[i].1) > crate::pick::PICK_RADIUS_PX
                    })
            })
            .expect("a sighted star apart from the others");
        let readout = chart.pick(pos[i].0 + 2.0, pos[i].1 - 1.0).unwrap();
        let star = readout.star.unwrap();
        let k = chart.stars[i].k;
        assert_eq!(star.id, catalog.star(k).id);
        assert_eq!(star.catalog_id, format!("HIP {}", catalog.star(k).id));
        assert_eq!(star.mag, catalog.mag[k]);
        let index = catalog.star_index[k];
        let sightings: Vec<f64> = r
            .sightings
            .iter()
            .filter(|x| x.star.catalog_index == index)
            .map(|x| x.t_s)
            .collect();
        assert!(!sightings.is_empty());
        assert_eq!(
            star.sightings.iter().map(|x| x.t_s).collect::<Vec<_>>(),
            sightings
        );
        assert!((star.distance_px - 5f64.sqrt()).abs() < 1e-9);
        let (lon, lat) = f.lon_lat(&catalog.unit(k));
        // 2 px right and 1 px up of the star: 2 × 360°/width and 1 × 180°/height further.
        let (w, h) = (p.plot_px.width as f64, p.plot_px.height as f64);
        assert!((readout.orbit_lon_deg - lon - 2.0 * 360.0 / w).abs() < 1e-9);
        assert!((readout.orbit_lat_deg - lat - 180.0 / h).abs() < 1e-9);
    }
}
