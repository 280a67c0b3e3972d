//! The mounting map (`pads_core::mounting`): a fixed head's available fraction at every body
//! direction, on the whole sphere in the Hammer–Aitoff projection (equal-area, so the share of
//! the ellipse a colour covers is the share of directions).
//!
//! Projection coordinates: longitude = the map's azimuth (from the orbit normal toward the
//! velocity, wrapped to −180…180°: orbit normal at the centre, ram to the right of it, anti-ram
//! to the left, anti-normal at both ends), latitude = elevation (zenith at the top, nadir at the
//! bottom) — the convention of `pads_core::mounting::grid`. The six reference directions are
//! marked and labelled; the current heads are drawn as rings. Each direction is a dot of the
//! lattice's spacing, coloured by available-fraction class (the classes in the legend).
//! [`MountMapChart::pick`] gives the direction nearest the cursor with all its figures.

use crate::backend::{text_height_px, text_width_px};
use crate::layout::{ChartLayout, Figure, FigureSpec, LegendEntry, layout};
use crate::plot::{
    Area, DrawResult, GREY, INK, LABEL_SIZE, Mark, VERMILLION, draw_under, fmt_num, px,
    render_figure, text,
};
use crate::sphere::{
    HAMMER_HALF_HEIGHT, HAMMER_HALF_WIDTH, fit_hammer_ellipse, hammer, hammer_figure_spec,
    inverse_hammer,
};
use crate::{ChartError, ChartSize};
use pads_core::error::ScenarioError;
use pads_core::mounting::grid::{azimuth_elevation_deg, from_azimuth_elevation_deg};
use pads_core::mounting::{MountDirection, MountMap};
use pads_core::tracker::wrap_deg;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::Serialize;

/// The available-fraction classes: lower bound, label, colour (sequential, colour-blind safe:
/// viridis samples from dark, never available, to yellow, always).
const CLASSES: [(f64, &str, RGBColor); 6] = [
    (1.0, "always", RGBColor(253, 231, 37)),
    (0.99, "≥ 99 %", RGBColor(160, 218, 57)),
    (0.9, "90–99 %", RGBColor(74, 193, 109)),
    (0.5, "50–90 %", RGBColor(31, 150, 139)),
    (f64::MIN_POSITIVE, "< 50 %", RGBColor(54, 92, 141)),
    (0.0, "never", RGBColor(68, 1, 84)),
];

/// The class index of an available fraction (0: always … 5: never).
pub fn class_of(available_fraction: f64) -> usize {
    CLASSES
        .iter()
        .position(|(lo, _, _)| available_fraction >= *lo)
        .unwrap_or(CLASSES.len() - 1)
}

/// The reference directions marked on the map: label, azimuth, elevation (degrees).
const REFERENCES: [(&str, f64, f64); 6] = [
    ("normal", 0.0, 0.0),
    ("ram", 90.0, 0.0),
    ("anti-normal", 180.0, 0.0),
    ("anti-ram", 270.0, 0.0),
    ("zenith", 0.0, 90.0),
    ("nadir", 0.0, -90.0),
];

/// The projection plane point of an azimuth and elevation (degrees).
pub fn project(azimuth_deg: f64, elevation_deg: f64) -> (f64, f64) {
    hammer(wrap_deg(azimuth_deg), elevation_deg)
}

/// What the map shows under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MountReadout {
    /// Azimuth at the cursor, degrees (0–360).
    pub azimuth_deg: f64,
    /// Elevation at the cursor, degrees.
    pub elevation_deg: f64,
    /// Index of the nearest map direction.
    pub index: usize,
    /// That direction's figures.
    pub direction: MountDirection,
    /// Its available-fraction class ("always", "≥ 99 %", …).
    pub class: &'static str,
}

/// The mounting map, laid out.
pub struct MountMapChart<'a> {
    map: &'a MountMap,
    heads: Vec<[f64; 3]>,
    fig: Figure,
}

fn spec(caption: String) -> FigureSpec {
    let mut entries: Vec<LegendEntry> = CLASSES
        .iter()
        .map(|(_, label, colour)| LegendEntry::new(*label, Mark::Dot(*colour)))
        .collect();
    entries.push(LegendEntry::new("current heads", Mark::Ring(VERMILLION)));
    hammer_figure_spec("mount", caption, entries)
}

fn caption(map: &MountMap) -> String {
    let h = &map.head;
    let dates = match map.dates.len() {
        1 => "one orbit".to_string(),
        n => format!("{n} dates"),
    };
    format!(
        "Mounting map (body frame) — {}° head, V ≤ {}, ≥ {} stars, sun {}°: mean available {} % over {} directions, {dates}",
        fmt_num(h.fov_deg, 1),
        fmt_num(h.mag_limit, 1),
        h.min_stars,
        fmt_num(h.sun_exclusion_deg, 0),
        fmt_num(100.0 * map.summary.mean_available_fraction, 1),
        map.directions.len(),
    )
}

/// The layout of a typical map, for sizing.
pub(crate) fn sample_spec() -> FigureSpec {
    spec("Mounting map (body frame) — 20° head, V ≤ 6, ≥ 3 stars, sun 45°: mean available 82.2 % over 2578 directions, one orbit".into())
}

impl<'a> MountMapChart<'a> {
    /// The chart of `map` (at least one direction) with the current heads' boresights (body
    /// frame unit vectors).
    pub fn new(map: &'a MountMap, heads: &[[f64; 3]], size: ChartSize) -> Result<Self, ChartError> {
        if map.directions.is_empty() {
            return Err(ChartError::Data(ScenarioError::new(
                "directions",
                "0 directions",
                "at least 1 direction",
                "nothing to chart",
            )));
        }
        if let Some((i, _)) = heads
            .iter()
            .enumerate()
            .find(|(_, b)| !b.iter().all(|x| x.is_finite()) || b.iter().all(|x| *x == 0.0))
        {
            return Err(ChartError::Data(ScenarioError::new(
                format!("heads[{i}]"),
                format!("{:?}", heads[i]),
                "a finite, non-zero direction",
                "a head's boresight",
            )));
        }
        let mut fig = layout(&spec(caption(map)), size.width_px, size.height_px);
        // The ellipse fills the plot at 2:1.
        if let Some(p) = fig.layout.panels.first_mut() {
            fit_hammer_ellipse(p, 2.0);
        }
        Ok(Self {
            map,
            heads: heads.to_vec(),
            fig,
        })
    }

    /// Where the caption, legend and map are; the panel's axes map the projection plane to
    /// pixels (x: Hammer x, azimuth growing to the right; y: Hammer y) — see [`project`].
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The direction nearest the point under the cursor; `None` outside the ellipse.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<MountReadout> {
        let p = self.fig.layout.panels.first()?;
        let (lon, lat) = inverse_hammer(p.x.from_px(x_px), p.y.from_px(y_px))?;
        let azimuth_deg = lon.rem_euclid(360.0);
        let u = from_azimuth_elevation_deg(azimuth_deg, lat);
        let dot = |b: &[f64; 3]| b[0] * u[0] + b[1] * u[1] + b[2] * u[2];
        let (index, d) = self
            .map
            .directions
            .iter()
            .enumerate()
            .max_by(|a, b| dot(&a.1.boresight_body).total_cmp(&dot(&b.1.boresight_body)))?;
        Some(MountReadout {
            azimuth_deg,
            elevation_deg: lat,
            index,
            direction: d.clone(),
            class: CLASSES[class_of(d.available_fraction)].1,
        })
    }

    /// The pixel position of a direction's dot.
    pub fn position_px(&self, d: &MountDirection) -> Option<(f64, f64)> {
        let p = self.fig.layout.panels.first()?;
        let (x, y) = project(d.azimuth_deg, d.elevation_deg);
        Some(p.to_px(x, y))
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        draw_under(root, &self.fig)?;
        let Some(p) = self.fig.layout.panels.first() else {
            return Ok(());
        };
        let to_px = |(x, y): (f64, f64)| {
            let (a, b) = p.to_px(x, y);
            (px(a), px(b))
        };
        // The ellipse.
        let outline: Vec<(i32, i32)> = (0..=180)
            .map(|k| {
                let t = k as f64 * std::f64::consts::TAU / 180.0;
                to_px((HAMMER_HALF_WIDTH * t.cos(), HAMMER_HALF_HEIGHT * t.sin()))
            })
            .collect();
        root.draw(&Polygon::new(
            outline.clone(),
            RGBColor(245, 245, 245).filled(),
        ))?;
        // Each direction stands for 4π/N sr: a cell of that area in azimuth × elevation
        // (s/cos e by s, s = √(4π/N)), a little larger so that neighbours close the gaps,
        // projected corner by corner; the rim is drawn over the cells.
        let s_deg = (4.0 * std::f64::consts::PI / self.map.directions.len() as f64)
            .sqrt()
            .to_degrees()
            * 1.3;
        for d in &self.map.directions {
            let colour = CLASSES[class_of(d.available_fraction)].2;
            let el = d.elevation_deg;
            let e0 = (el - s_deg / 2.0).max(-90.0);
            let e1 = (el + s_deg / 2.0).min(90.0);
            let cos = e0.abs().min(e1.abs()).to_radians().cos().max(1e-3);
            let half_az = (s_deg / 2.0 / cos).min(180.0);
            // Keep the cell on one side of the ±180° seam.
            let lon = wrap_deg(d.azimuth_deg);
            let (a0, a1) = ((lon - half_az).max(-180.0), (lon + half_az).min(180.0));
            let mut cell = Vec::with_capacity(6);
            for k in 0..=2 {
                cell.push(to_px(hammer(a0 + (a1 - a0) * k as f64 / 2.0, e0)));
            }
            for k in 0..=2 {
                cell.push(to_px(hammer(a1 - (a1 - a0) * k as f64 / 2.0, e1)));
            }
            root.draw(&Polygon::new(cell, colour.filled()))?;
        }
        root.draw(&PathElement::new(outline, GREY.stroke_width(1)))?;
        // The reference directions.
        for (label, az, el) in REFERENCES {
            let (x, y) = to_px(project(az, el));
            root.draw(&PathElement::new(
                vec![(x - 5, y), (x + 5, y)],
                INK.stroke_width(2),
            ))?;
            root.draw(&PathElement::new(
                vec![(x, y - 5), (x, y + 5)],
                INK.stroke_width(2),
            ))?;
            let w = text_width_px(label, LABEL_SIZE) as i32 + 6;
            let th = text_height_px(LABEL_SIZE) as i32 + 2;
            let top = if el < 0.0 { y - 7 - th } else { y + 7 };
            let left = if az == 180.0 { x - w } else { x - w / 2 };
            root.draw(&Rectangle::new(
                [(left, top), (left + w, top + th)],
                WHITE.mix(0.8).filled(),
            ))?;
            text(
                root,
                label,
                (left + w / 2, top + th / 2),
                LABEL_SIZE,
                HPos::Center,
                VPos::Center,
            )?;
        }
        // The current heads.
        for (i, b) in self.heads.iter().enumerate() {
            let n = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
            let (az, el) = azimuth_elevation_deg([b[0] / n, b[1] / n, b[2] / n]);
            let (x, y) = to_px(project(az, el));
            root.draw(&Circle::new((x, y), 8, VERMILLION.stroke_width(3)))?;
            text(
                root,
                &format!("{}", i + 1),
                (x + 10, y - 10),
                LABEL_SIZE,
                HPos::Left,
                VPos::Bottom,
            )?;
        }
        Ok(())
    }
}

/// The mounting map as SVG.
pub fn mount_map_svg(
    map: &MountMap,
    heads: &[[f64; 3]],
    size: ChartSize,
) -> Result<String, ChartError> {
    MountMapChart::new(map, heads, size)?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_cover_every_fraction() {
        assert_eq!(CLASSES[class_of(1.0)].1, "always");
        assert_eq!(CLASSES[class_of(0.995)].1, "≥ 99 %");
        assert_eq!(CLASSES[class_of(0.9)].1, "90–99 %");
        assert_eq!(CLASSES[class_of(0.7)].1, "50–90 %");
        assert_eq!(CLASSES[class_of(1e-9)].1, "< 50 %");
        assert_eq!(CLASSES[class_of(0.0)].1, "never");
    }

    #[test]
    fn reference_directions_project_where_the_caption_says() {
        // Orbit normal at the centre, ram right of it, zenith at the top.
        assert_eq!(project(0.0, 0.0), (0.0, 0.0));
        let (x, y) = project(90.0, 0.0);
        assert!(x > 0.0 && y.abs() < 1e-12);
        let (x, y) = project(270.0, 0.0);
        assert!(x < 0.0 && y.abs() < 1e-12);
        let (_, y) = project(0.0, 90.0);
        assert!((y - HAMMER_HALF_HEIGHT).abs() < 1e-12);
    }

    /// A pick at a direction's own position returns that direction (the nearest by angle), and
    /// a pick outside the ellipse returns nothing.
    #[test]
    fn pick_returns_the_direction_under_the_cursor() {
        use pads_core::catalog::Catalog;
        use pads_core::mounting::{MapArgs, mount_map};
        let s = pads_core::Scenario::default().resolve().unwrap();
        let prepared = Catalog::seed1974().prepare(s.epoch.as_ref());
        let args = MapArgs {
            resolution_deg: 15.0,
            ..Default::default()
        };
        let inputs = pads_core::analysis::mounting::mount_inputs(&s, &args);
        let map = mount_map(&inputs, &prepared, &args.directions(), &mut |_, _| true).unwrap();
        let chart = MountMapChart::new(&map, &[], ChartSize::new(900.0, 520.0).unwrap()).unwrap();
        for (i, d) in map.directions.iter().enumerate().step_by(7) {
            let (x, y) = chart.position_px(d).unwrap();
            let r = chart.pick(x, y).unwrap();
            assert_eq!(r.index, i, "direction {i} at ({x}, {y})");
            assert_eq!(r.direction, *d);
        }
        let p = chart.layout().panels[0].plot_px;
        assert!(
            chart
                .pick(p.left as f64 + 1.0, p.top as f64 + 1.0)
                .is_none()
        );
        // A bad head is refused with its index.
        let e = MountMapChart::new(
            &map,
            &[[0.0, 0.0, 0.0]],
            ChartSize::new(900.0, 520.0).unwrap(),
        )
        .err()
        .unwrap();
        assert_eq!(e.field_error().unwrap().field, "heads[0]");
    }
}
