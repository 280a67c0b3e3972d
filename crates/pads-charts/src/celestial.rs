//! The whole sky in right ascension and declination of the run's frame, in the Hammer–Aitoff
//! projection (equal-area; RA 0° at the centre, increasing to the left as on the sky, the
//! 180° meridian at both ends of the ellipse). Beside the orbit-frame map ([`crate::sky`]).
//!
//! Drawn:
//! - stars by magnitude (as the orbit-frame map: down to one magnitude below the tracker's
//!   limit, at most [`crate::pick::MAX_BACKGROUND_STARS`]), no constellations;
//! - the band the gimbal sweeps over one orbit: the lines of sight at every orbit angle and
//!   every gimbal angle inside the freedom that clear the earth limb plus margin. In the orbit
//!   frame these are latitude bands (the first- and second-crossing bands of
//!   [`crate::sky::scanned_bands`], united); here each band is drawn as eight 45° sectors of
//!   orbit longitude (edges at 22.5° + k·45°, so that no edge runs through a celestial pole)
//!   whose sides (small circles about the orbit pole, meridians of the orbit
//!   frame) are sampled every 2° and transformed to RA/Dec;
//! - the sun exclusion cone (the sun is held fixed over the orbit, as availability does);
//! - the earth: light, the directions the earth disc (limb plus margin) blocks at some time
//!   during the orbit — the band within ρ_E + margin of the orbit plane, as the disc moves along
//!   it; darker, the disc at the chosen orbit angle (0, the ascending node, unless
//!   [`CelestialChart::at_orbit_angle`] is used), with the nadir marked;
//! - the moon exclusion cone (dated runs with the moon test on) at the chosen orbit angle, seen
//!   from the spacecraft (as availability's moon test: parallax is up to 6° at GEO);
//! - the orbit plane, the sighted stars (a ring per crossing), the sun and moon.

use crate::layout::{ChartLayout, Figure, FigureSpec, LegendEntry, layout};
use crate::pick::{DrawnStar, StarReadout, drawn_stars, marker_scale, nearest, star_readout};
use crate::plot::{
    Area, BLUE, DrawResult, GREY, INK, LABEL_SIZE, Mark, ORANGE, PURPLE, SKY, VERMILLION,
    draw_under, fmt_num, px, render_figure, text,
};
use crate::sky::{caption, draw_stars, moon_from_spacecraft, orbit_frame, scanned_bands};
use crate::sphere::{
    HAMMER_HALF_HEIGHT, HAMMER_HALF_WIDTH, SphereFrame, cone_boundary, fit_hammer_ellipse, hammer,
    hammer_figure_spec, inverse_hammer, merge_intervals, region_polygons, sector_boundary,
};
use crate::{ChartError, ChartSize};
use nalgebra::Vector3;
use pads_core::availability::{AvailabilityInput, AvailabilityResult, Crossing};
use pads_core::catalog::PreparedCatalog;
use pads_core::error::ScenarioError;
use pads_core::tracker::wrap_deg;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::Serialize;

/// Room left and right of the ellipse for the declination labels, pixels; maps narrower than
/// [`NARROW_PX`] use the whole width and put the labels inside the ellipse.
const SIDE_PX: f64 = 30.0;
/// Below this plot width the map is "narrow": declination labels inside, RA labelled every 90°.
const NARROW_PX: i32 = 560;
/// The view's name in the caption.
const VIEW: &str = "equatorial (RA/Dec, Hammer–Aitoff)";
/// Orbit-longitude width of the sectors a band is drawn in, degrees.
const SECTOR_DEG: f64 = 45.0;
/// Orbit longitude of the first sector's edge, degrees.
const SECTOR_OFFSET_DEG: f64 = 22.5;

/// The projection plane point of a direction: x grows to the right (RA decreasing).
pub fn project(u: &Vector3<f64>) -> (f64, f64) {
    let (ra, dec) = SphereFrame::equatorial().lon_lat(u);
    project_ra_dec(ra, dec)
}

/// The projection plane point of (RA, Dec), degrees. RA in [−180°, 180°] is used as it is (so
/// that −180° and +180° are the right and left ends of the ellipse); other values are wrapped.
pub fn project_ra_dec(ra_deg: f64, dec_deg: f64) -> (f64, f64) {
    let lon = if (-180.0..=180.0).contains(&ra_deg) {
        ra_deg
    } else {
        wrap_deg(ra_deg)
    };
    let (x, y) = hammer(lon, dec_deg);
    (-x, y)
}

/// (RA in [0, 360), Dec) of a projection plane point, `None` outside the ellipse.
pub fn unproject(x: f64, y: f64) -> Option<(f64, f64)> {
    inverse_hammer(-x, y).map(|(lon, lat)| (lon.rem_euclid(360.0), lat))
}

/// What the celestial map shows under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CelestialReadout {
    /// Right ascension at the cursor, deg.
    pub ra_deg: f64,
    /// Declination at the cursor, deg.
    pub dec_deg: f64,
    /// The drawn star nearest to the cursor (within [`crate::pick::PICK_RADIUS_PX`]).
    pub star: Option<StarReadout>,
}

/// The celestial map of one availability run, laid out.
pub struct CelestialChart<'a> {
    input: AvailabilityInput<'a>,
    catalog: &'a PreparedCatalog,
    result: &'a AvailabilityResult,
    orbit_angle_deg: f64,
    fig: Figure,
    stars: Vec<DrawnStar>,
    /// Marker scale ([`crate::pick::marker_scale`]).
    scale: f64,
}

fn spec(caption: String, sun_exclusion_deg: f64, moon: bool, at: &str) -> FigureSpec {
    let mut entries = vec![
        LegendEntry::new("swept by the gimbal", Mark::Region(SKY, 0.4)),
        LegendEntry::new(
            format!("sun {}°", fmt_num(sun_exclusion_deg, 0)),
            Mark::Region(ORANGE, 0.5),
        ),
        LegendEntry::new(format!("earth at {at}"), Mark::Region(GREY, 0.55)),
        LegendEntry::new("earth during the orbit", Mark::Region(GREY, 0.2)),
    ];
    if moon {
        entries.push(LegendEntry::new(
            format!("moon at {at}"),
            Mark::Region(PURPLE, 0.4),
        ));
    }
    entries.push(LegendEntry::new("orbit plane", Mark::Dashed(GREY)));
    entries.push(LegendEntry::new("sighted 1st", Mark::Ring(BLUE)));
    entries.push(LegendEntry::new("sighted 2nd", Mark::Ring(VERMILLION)));
    hammer_figure_spec("celestial", caption, entries)
}

/// The layout of a typical celestial map, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec(
        "Sky, equatorial (RA/Dec, Hammer–Aitoff) — 114 sightings of 57 stars ≤ 3.5 V (hipparcos)"
            .into(),
        45.0,
        true,
        "t = 0",
    )
}

impl<'a> CelestialChart<'a> {
    /// The chart of `result`, computed with `input` from `catalog`; earth and moon at orbit
    /// angle 0.
    pub fn new(
        input: &AvailabilityInput<'a>,
        catalog: &'a PreparedCatalog,
        result: &'a AvailabilityResult,
        size: ChartSize,
    ) -> Self {
        Self::build(input, catalog, result, size, 0.0)
    }

    /// The chart with the earth and moon drawn at orbit angle `orbit_angle_deg` (0 ≤ α < 360,
    /// degrees from the ascending node; t = α/ω₀).
    pub fn at_orbit_angle(
        input: &AvailabilityInput<'a>,
        catalog: &'a PreparedCatalog,
        result: &'a AvailabilityResult,
        size: ChartSize,
        orbit_angle_deg: f64,
    ) -> Result<Self, ChartError> {
        if !(orbit_angle_deg.is_finite() && (0.0..360.0).contains(&orbit_angle_deg)) {
            return Err(ChartError::Data(ScenarioError::new(
                "view.orbit_angle_deg",
                format!("{orbit_angle_deg}"),
                "0 ≤ x < 360",
                "orbit angle of the earth and moon drawn",
            )));
        }
        Ok(Self::build(input, catalog, result, size, orbit_angle_deg))
    }

    fn build(
        input: &AvailabilityInput<'a>,
        catalog: &'a PreparedCatalog,
        result: &'a AvailabilityResult,
        size: ChartSize,
        orbit_angle_deg: f64,
    ) -> Self {
        let t = input.tracker;
        let at = if orbit_angle_deg == 0.0 {
            "t = 0".to_string()
        } else {
            format!("α = {}°", fmt_num(orbit_angle_deg, 1))
        };
        let spec = spec(
            caption(VIEW, t.mag_limit, result),
            t.sun_exclusion_deg,
            moon_from_spacecraft(input, 0.0).is_some(),
            &at,
        );
        let mut fig = layout(&spec, size.width_px, size.height_px);
        let mut ellipse_w = 720.0;
        // The ellipse fills the plot at 2:1, with room for the declination labels.
        if let Some(p) = fig.layout.panels.first_mut() {
            let side = if p.plot_px.width < NARROW_PX {
                2.0
            } else {
                SIDE_PX
            };
            ellipse_w = fit_hammer_ellipse(p, side);
        }
        let scale = marker_scale(ellipse_w);
        let mut stars = drawn_stars(catalog, t.mag_limit, result, scale);
        if let Some(p) = fig.layout.panels.first() {
            for s in &mut stars {
                let (x, y) = project(&s.u);
                s.pos = p.to_px(x, y);
            }
        }
        Self {
            input: *input,
            catalog,
            result,
            orbit_angle_deg,
            fig,
            stars,
            scale,
        }
    }

    /// Where the caption, legend and map are; the panel's axes map the projection plane
    /// (x: −Hammer x, so RA grows to the left; y: Hammer y) to pixels — see [`unproject`].
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// RA/Dec under the cursor and the nearest drawn star; `None` outside the sky ellipse.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<CelestialReadout> {
        let p = self.fig.layout.panels.first()?;
        let (ra_deg, dec_deg) = unproject(p.x.from_px(x_px), p.y.from_px(y_px))?;
        let star = nearest(self.stars.iter().map(|s| s.pos), x_px, y_px)
            .map(|(i, d)| star_readout(self.catalog, self.stars[i].k, self.result, d));
        Some(CelestialReadout {
            ra_deg,
            dec_deg,
            star,
        })
    }

    /// Polygons (projection plane) of the band swept by the gimbal over the orbit.
    pub fn swept_band_polygons(&self) -> Vec<Vec<(f64, f64)>> {
        let (o, t) = (self.input.orbit, self.input.tracker);
        let bands = merge_intervals(
            [Crossing::First, Crossing::Second]
                .into_iter()
                .flat_map(|c| scanned_bands(o, t, c))
                .collect(),
        );
        self.latitude_band_polygons(&bands)
    }

    /// Polygons of orbit-frame latitude bands, in sectors of orbit longitude.
    fn latitude_band_polygons(&self, bands: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let orbit = orbit_frame(self.input.orbit);
        let eq = SphereFrame::equatorial();
        let (pole_lon, pole_lat) = orbit.lon_lat(&Vector3::z());
        let mut out = Vec::new();
        for &(lo, hi) in bands {
            let sectors = (360.0 / SECTOR_DEG).round() as usize;
            for k in 0..sectors {
                // Sector edges at 22.5° + k·45°: the celestial poles lie at orbit longitude 90°
                // and 270° of every inclined orbit, inside a sector, never on an edge.
                let a = SECTOR_OFFSET_DEG + k as f64 * SECTOR_DEG;
                let b = a + SECTOR_DEG;
                let boundary = sector_boundary(&orbit, (a, b), (lo, hi), 2.0);
                let contains_pole = pole_lat > lo.max(-89.99)
                    && pole_lat < hi.min(89.99)
                    && (pole_lon - a).rem_euclid(360.0) < SECTOR_DEG;
                for poly in region_polygons(&eq, &boundary, contains_pole, -180.0) {
                    out.push(
                        poly.iter()
                            .map(|&(ra, dec)| project_ra_dec(ra, dec))
                            .collect(),
                    );
                }
            }
        }
        out
    }

    /// Polygons of a cone.
    fn cone(&self, centre: &Vector3<f64>, half_angle_deg: f64) -> Vec<Vec<(f64, f64)>> {
        let eq = SphereFrame::equatorial();
        let boundary = cone_boundary(centre, half_angle_deg, 144);
        let contains_pole = centre.z > half_angle_deg.to_radians().cos();
        region_polygons(&eq, &boundary, contains_pole, -180.0)
            .into_iter()
            .map(|poly| {
                poly.iter()
                    .map(|&(ra, dec)| project_ra_dec(ra, dec))
                    .collect()
            })
            .collect()
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        let Some(p) = fig.layout.panels.first() else {
            return Ok(());
        };
        let to_px = |(x, y): (f64, f64)| {
            let (a, b) = p.to_px(x, y);
            (px(a), px(b))
        };
        let fill = |polys: Vec<Vec<(f64, f64)>>, style: ShapeStyle| -> DrawResult {
            for poly in polys {
                let pts: Vec<(i32, i32)> = poly.into_iter().map(to_px).collect();
                root.draw(&Polygon::new(pts, style))?;
            }
            Ok(())
        };
        // The sky ellipse.
        let outline: Vec<(f64, f64)> = (0..=180)
            .map(|k| {
                let th = k as f64 / 180.0 * std::f64::consts::TAU;
                (HAMMER_HALF_WIDTH * th.cos(), HAMMER_HALF_HEIGHT * th.sin())
            })
            .collect();
        root.draw(&Polygon::new(
            outline.iter().copied().map(to_px).collect::<Vec<_>>(),
            RGBColor(251, 251, 253).filled(),
        ))?;
        let (o, t) = (self.input.orbit, self.input.tracker);
        let rho = (o.earth_angular_radius_deg() + t.earth_margin_deg).min(89.99);
        fill(
            self.latitude_band_polygons(&[(-rho, rho)]),
            GREY.mix(0.12).filled(),
        )?;
        fill(self.swept_band_polygons(), SKY.mix(0.25).filled())?;
        fill(
            self.cone(&self.input.sun, t.sun_exclusion_deg),
            ORANGE.mix(0.35).filled(),
        )?;
        let alpha = self.orbit_angle_deg.to_radians();
        let nadir = -o.zenith_at(alpha);
        fill(self.cone(&nadir, rho.min(179.0)), GREY.mix(0.4).filled())?;
        let moon = moon_from_spacecraft(&self.input, alpha);
        if let (Some(m), Some(excl)) = (moon, t.moon_exclusion_deg) {
            fill(self.cone(&m, excl), PURPLE.mix(0.3).filled())?;
        }
        self.graticule(root, &to_px)?;
        // The orbit plane (where the nadir moves), dashed.
        let orbit = orbit_frame(o);
        for k in (0..360).step_by(4) {
            let a = project(&orbit.unit(k as f64, 0.0));
            let b = project(&orbit.unit(k as f64 + 2.0, 0.0));
            if (a.0 - b.0).abs() < 1.0 {
                root.draw(&PathElement::new(
                    vec![to_px(a), to_px(b)],
                    GREY.stroke_width(1),
                ))?;
            }
        }
        draw_stars(root, &self.stars, &p.plot_px, self.scale)?;
        let big = (7.0 * self.scale).round() as u32;
        root.draw(&Circle::new(
            to_px(project(&self.input.sun)),
            big,
            ORANGE.filled(),
        ))?;
        if let Some(m) = moon {
            root.draw(&Circle::new(to_px(project(&m)), big - 1, PURPLE.filled()))?;
        }
        root.draw(&Cross::new(to_px(project(&nadir)), 4, INK.stroke_width(1)))?;
        root.draw(&PathElement::new(
            outline.into_iter().map(to_px).collect::<Vec<_>>(),
            RGBColor(120, 120, 120).stroke_width(1),
        ))?;
        Ok(())
    }

    /// Meridians every 30° of RA, parallels every 30° of Dec, their labels.
    fn graticule(&self, root: &Area<'_>, to_px: &dyn Fn((f64, f64)) -> (i32, i32)) -> DrawResult {
        let line = RGBColor(205, 205, 210);
        let narrow = self.fig.layout.panels[0].plot_px.width < NARROW_PX;
        for k in 0..12 {
            let ra = k as f64 * 30.0;
            let pts: Vec<(i32, i32)> = (-90..=90)
                .step_by(3)
                .map(|d| to_px(project_ra_dec(ra, d as f64)))
                .collect();
            let style = if k == 0 {
                GREY.stroke_width(1)
            } else {
                line.stroke_width(1)
            };
            root.draw(&PathElement::new(pts, style))?;
        }
        for d in [-60, -30, 0, 30, 60] {
            // From RA 180° (left edge) through 0 to 180° (right edge).
            let pts: Vec<(i32, i32)> = (0..=120)
                .map(|k| to_px(project_ra_dec(180.0 - k as f64 * 3.0 + 1e-9, d as f64)))
                .collect();
            let style = if d == 0 {
                GREY.stroke_width(1)
            } else {
                line.stroke_width(1)
            };
            root.draw(&PathElement::new(pts, style))?;
            if d == 0 {
                continue;
            }
            let (x, y) = to_px(project_ra_dec(180.0 - 1e-9, d as f64));
            let label = if d > 0 {
                format!("+{d}°")
            } else {
                format!("−{}°", -d)
            };
            if narrow {
                text(
                    root,
                    &label,
                    (x + 3, y),
                    LABEL_SIZE,
                    HPos::Left,
                    VPos::Center,
                )?;
            } else {
                text(
                    root,
                    &label,
                    (x - 4, y),
                    LABEL_SIZE,
                    HPos::Right,
                    VPos::Center,
                )?;
            }
        }
        // RA labels under the equator (every 30°, or 90° on a narrow map); the 180° meridian is
        // both ends of the ellipse.
        let step = if narrow { 90 } else { 30 };
        for ra in (0..360).step_by(step).filter(|&r| r != 180) {
            let (x, y) = to_px(project_ra_dec(ra as f64, 0.0));
            let label = if ra == 0 {
                "RA 0°".to_string()
            } else {
                format!("{ra}°")
            };
            text(
                root,
                &label,
                (x, y + 3),
                LABEL_SIZE,
                HPos::Center,
                VPos::Top,
            )?;
        }
        Ok(())
    }
}

/// The celestial map of one availability run (see the module documentation); `catalog` must be
/// the prepared catalog `result` was computed from.
pub fn celestial_map_svg(
    input: &AvailabilityInput<'_>,
    catalog: &PreparedCatalog,
    result: &AvailabilityResult,
    size: ChartSize,
) -> Result<String, ChartError> {
    CelestialChart::new(input, catalog, result, size).svg()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::Scenario;
    use pads_core::availability;
    use pads_core::catalog::Catalog;

    /// Even–odd point-in-polygon.
    fn inside(poly: &[(f64, f64)], (x, y): (f64, f64)) -> bool {
        let mut c = false;
        for i in 0..poly.len() {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            if (a.1 > y) != (b.1 > y) && x < a.0 + (y - a.1) / (b.1 - a.1) * (b.0 - a.0) {
                c = !c;
            }
        }
        c
    }

    /// Projection and its inverse agree on RA/Dec (RA grows to the left: RA 90° lies left of
    /// the centre).
    #[test]
    fn projection_is_ra_left() {
        let (x, _) = project_ra_dec(90.0, 0.0);
        assert!(x < 0.0);
        for (ra, dec) in [(10.0, 20.0), (250.0, -70.0), (359.0, 5.0), (100.0, 89.0)] {
            let (x, y) = project_ra_dec(ra, dec);
            let (r2, d2) = unproject(x, y).unwrap();
            assert!(
                (r2 - ra).abs() < 1e-9 && (d2 - dec).abs() < 1e-9,
                "{ra} {dec}"
            );
        }
    }

    /// Every sighted star lies inside the drawn band (the union of the swept-band polygons, in
    /// the projection plane), and a grid of directions is inside it exactly when its orbit-frame
    /// latitude is in a band, for the default scenario (GEO, equatorial: the band holds the
    /// south celestial pole, closed along the pole edge) and an inclined, dated LEO run with a
    /// zenith gimbal (the band is tilted against RA/Dec and holds the north celestial pole).
    /// Stars within 0.01° of a band edge
    /// (orbit-frame latitude) are skipped: the sides are chords of small circles sampled every
    /// 2°, off the true edge by less than 0.01°.
    #[test]
    fn sighted_stars_land_inside_the_drawn_band() {
        for json in [
            "{}",
            r#"{"orbit": {"altitude_km": 700, "inclination_deg": 51.6, "raan_deg": 40},
                "epoch_utc": "2024-03-20T00:00:00Z",
                "tracker": {"boresight": "zenith", "gimbal_min_deg": -30, "gimbal_max_deg": 60,
                            "moon_exclusion_deg": 15}}"#,
        ] {
            let s = Scenario::from_json(json).unwrap().resolve().unwrap();
            let catalog = Catalog::hipparcos().prepare(s.epoch.as_ref());
            let input = s.availability_input();
            let r = availability::compute(&input, &catalog);
            assert!(r.sightings.len() > 20, "{json}: {}", r.sightings.len());
            let chart =
                CelestialChart::new(&input, &catalog, &r, ChartSize::new(800.0, 500.0).unwrap());
            let polys = chart.swept_band_polygons();
            let frame = orbit_frame(&s.orbit);
            let bands: Vec<(f64, f64)> = [Crossing::First, Crossing::Second]
                .into_iter()
                .flat_map(|c| scanned_bands(&s.orbit, &s.tracker, c))
                .collect();
            let mut checked = 0;
            for sighting in &r.sightings {
                let k = catalog
                    .star_index
                    .iter()
                    .position(|&i| i == sighting.star.catalog_index)
                    .unwrap();
                let u = catalog.unit(k);
                let (_, lat) = frame.lon_lat(&u);
                if bands
                    .iter()
                    .any(|&(lo, hi)| (lat - lo).abs() < 0.01 || (lat - hi).abs() < 0.01)
                {
                    continue;
                }
                let p = project(&u);
                assert!(
                    polys.iter().any(|poly| inside(poly, p)),
                    "{json}: {} at {:?}",
                    sighting.star.name,
                    pads_core::catalog::ra_dec_deg(&u)
                );
                checked += 1;
            }
            assert!(
                checked * 10 >= r.sightings.len() * 9,
                "{checked} of {}",
                r.sightings.len()
            );
            // A grid of directions (orbit frame, every 10° of longitude and 5° of latitude):
            // inside a drawn polygon exactly when inside a band. Skipped: within 1° of a band
            // edge (chords), of the RA 180° seam (both ellipse ends) or of a celestial pole.
            let merged = merge_intervals(bands.clone());
            for lon in (0..36).map(|k| k as f64 * 10.0 + 3.0) {
                for lat in (-17..=17).map(|k| k as f64 * 5.0 + 1.5) {
                    if merged
                        .iter()
                        .any(|&(lo, hi)| (lat - lo).abs() < 1.0 || (lat - hi).abs() < 1.0)
                    {
                        continue;
                    }
                    let u = frame.unit(lon, lat);
                    let (ra, dec) = pads_core::catalog::ra_dec_deg(&u);
                    if (ra - 180.0).abs() < 1.0 || dec.abs() > 89.0 {
                        continue;
                    }
                    let in_band = merged.iter().any(|&(lo, hi)| lat > lo && lat < hi);
                    let drawn = polys.iter().any(|poly| inside(poly, project(&u)));
                    assert_eq!(
                        drawn, in_band,
                        "{json}: orbit ({lon}, {lat}) = RA/Dec ({ra}, {dec})"
                    );
                }
            }
        }
    }

    /// Picking a sighted star's marker gives its name, catalog number, magnitude and
    /// sightings; a point outside the ellipse gives nothing.
    #[test]
    fn pick_names_the_star() {
        let s = Scenario::default().resolve().unwrap();
        let catalog = Catalog::hipparcos().prepare(s.epoch.as_ref());
        let input = s.availability_input();
        let r = availability::compute(&input, &catalog);
        let chart =
            CelestialChart::new(&input, &catalog, &r, ChartSize::new(800.0, 500.0).unwrap());
        let sighting = &r.sightings[0];
        let k = catalog
            .star_index
            .iter()
            .position(|&i| i == sighting.star.catalog_index)
            .unwrap();
        let p = &chart.layout().panels[0];
        let (x, y) = project(&catalog.unit(k));
        let (cx, cy) = p.to_px(x, y);
        let readout = chart.pick(cx, cy).unwrap();
        let star = readout.star.unwrap();
        assert_eq!(star.id, sighting.star.id);
        assert_eq!(star.name, sighting.star.name);
        assert!(star.catalog_id.starts_with("HIP "));
        assert_eq!(star.mag, sighting.star.mag);
        assert!(star.sightings.iter().any(|x| x.t_s == sighting.t_s));
        assert!(chart.pick(1.0, 1.0).is_none());
    }
}
