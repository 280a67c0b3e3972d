//! The views of the other tracker kinds over one orbit: the fixed heads' outage timeline by
//! cause with the stars in each head's field ([`HeadsChart`]), and the two-axis gimbal's chosen
//! star per update with its outer- and inner-gimbal angles ([`TwoAxisChart`]). Both share the
//! orbit-angle x axis (degrees from the ascending node), which follows the view's x range.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, layout,
};
use crate::pick::nearest_index;
use crate::plot::{
    Area, BLUE, DrawResult, GREEN, GREY, INK, Mark, ORANGE, PURPLE, Pen, SKY, VERMILLION,
    draw_over, draw_under, fmt_num, render_figure, text,
};
use crate::{ChartError, ChartView};
use pads_core::catalog::PreparedCatalog;
use pads_core::covariance::Schedule;
use pads_core::error::ScenarioError;
use pads_core::orbit::Orbit;
use pads_core::tracker::fixed_head::{
    FixedHeadAvailability, HeadConfig, Outage, OutageCause, boresight_inertial,
};
use pads_core::tracker::two_axis::UpdateSlot;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use serde::Serialize;

/// Samples of the stars-in-field curves over one orbit (every 2° of orbit angle).
pub const STAR_SAMPLES: usize = 181;

/// The colour and label of an outage cause.
fn cause_style(c: OutageCause) -> (RGBColor, &'static str) {
    match c {
        OutageCause::Sun => (ORANGE, "sun"),
        OutageCause::Earth => (SKY, "earth"),
        OutageCause::Moon => (PURPLE, "moon"),
        OutageCause::TooFewStars => (GREY, "too few stars"),
    }
}

const HEAD_COLOURS: [RGBColor; 4] = [BLUE, VERMILLION, GREEN, ORANGE];

/// Stars (within each head's magnitude limit) in each head's field at [`STAR_SAMPLES`] orbit
/// angles 0, 2, …, 360°: `[head][sample]`.
pub fn stars_in_field(
    orbit: &Orbit,
    heads: &[HeadConfig],
    catalog: &PreparedCatalog,
) -> Vec<Vec<usize>> {
    heads
        .iter()
        .map(|h| {
            let b = h.boresight();
            let cos_half = (0.5 * h.fov_deg).to_radians().cos();
            let n = catalog.count_brighter_than(h.mag_limit);
            let units: Vec<_> = (0..n).map(|k| catalog.unit(k)).collect();
            (0..STAR_SAMPLES)
                .map(|i| {
                    let alpha = (i as f64 * 360.0 / (STAR_SAMPLES - 1) as f64).to_radians();
                    let bi = boresight_inertial(orbit, &b, alpha);
                    units.iter().filter(|u| u.dot(&bi) >= cos_half).count()
                })
                .collect()
        })
        .collect()
}

/// What the heads chart shows under the cursor.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct HeadsReadout {
    /// "outages" or "stars".
    pub panel: &'static str,
    /// Orbit angle at the cursor, deg.
    pub orbit_angle_deg: f64,
    /// Time from the ascending node, s.
    pub t_s: f64,
    /// The head whose row is under the cursor (outages panel; index from 0).
    pub head: Option<usize>,
    /// That head's outage at the cursor, if it has one there.
    pub outage: Option<Outage>,
    /// Stars in each head's field at the nearest sample.
    pub stars_in_field: Vec<usize>,
}

/// The fixed heads' outage timeline by cause and the stars in each field, laid out.
pub struct HeadsChart<'a> {
    a: &'a FixedHeadAvailability,
    stars: Vec<Vec<usize>>,
    min_stars: Vec<usize>,
    fig: Figure,
}

fn heads_spec(caption: String, heads: usize, x: (f64, f64), star_max: f64) -> FigureSpec {
    let mut top = PanelSpec::new(
        "outages",
        AxisSpec::degrees(x.0, x.1),
        AxisSpec::bare(0.0, heads.max(1) as f64),
        "",
        "head",
    );
    top.x_labels = false;
    let mut legend: Vec<LegendEntry> = [
        OutageCause::Sun,
        OutageCause::Earth,
        OutageCause::Moon,
        OutageCause::TooFewStars,
    ]
    .into_iter()
    .map(|c| {
        let (col, l) = cause_style(c);
        LegendEntry::new(l, Mark::Region(col, 0.8))
    })
    .collect();
    legend.push(LegendEntry::new("attitude", Mark::Region(GREEN, 0.25)));
    let mut lines: Vec<LegendEntry> = (0..heads.min(4))
        .map(|i| LegendEntry::new(format!("head {}", i + 1), Mark::Line(HEAD_COLOURS[i])))
        .collect();
    lines.push(LegendEntry::new("fewest needed", Mark::Dashed(INK)));
    FigureSpec {
        caption,
        blocks: vec![
            Block::Legend(legend),
            Block::Row(RowSpec {
                panels: vec![top],
                weight: 0.45,
                min_plot_h: (36 * heads.max(1) as i32).clamp(90, 160),
                plot_aspect: None,
            }),
            Block::Legend(lines),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "stars",
                    AxisSpec::degrees(x.0, x.1),
                    AxisSpec::linear(0.0, star_max),
                    "orbit angle from the ascending node, deg",
                    "stars in field",
                )],
                weight: 0.55,
                min_plot_h: 110,
                plot_aspect: None,
            }),
        ],
    }
}

/// The layout of a typical heads chart, for sizing.
pub(crate) fn sample_heads_spec() -> FigureSpec {
    heads_spec(
        "3 fixed heads — attitude 100.0 % of the orbit, longest gap with no head 0.0 min".into(),
        3,
        (0.0, 360.0),
        20.0,
    )
}

impl<'a> HeadsChart<'a> {
    /// The chart of `a` (the availability of `heads`), `stars` from [`stars_in_field`].
    pub fn new(
        a: &'a FixedHeadAvailability,
        heads: &[HeadConfig],
        stars: Vec<Vec<usize>>,
        view: ChartView,
    ) -> Result<Self, ChartError> {
        if a.heads.is_empty() || a.heads.len() != heads.len() || stars.len() != heads.len() {
            return Err(ChartError::Data(ScenarioError::new(
                "tracker.heads",
                format!("{} heads", a.heads.len()),
                "at least one head, with its availability and star counts",
                "nothing to chart",
            )));
        }
        let n = a.heads.len();
        let caption = format!(
            "{n} fixed head{} — attitude {} % of the orbit, longest gap with no head {} min",
            if n == 1 { "" } else { "s" },
            fmt_num(100.0 * a.any_available_fraction, 1),
            fmt_num(a.max_combined_outage_s / 60.0, 1),
        );
        let min_stars: Vec<usize> = heads.iter().map(|h| h.min_stars).collect();
        let most = stars
            .iter()
            .flatten()
            .copied()
            .chain(min_stars.iter().copied())
            .max()
            .unwrap_or(1)
            .max(1);
        let spec = heads_spec(
            caption,
            n,
            view.x_or(0.0, 360.0),
            (most as f64 * 1.15).ceil(),
        );
        Ok(Self {
            a,
            stars,
            min_stars,
            fig: layout(&spec, view.size.width_px, view.size.height_px),
        })
    }

    /// Where the caption, legends and panels ("outages": orbit angle, deg × head row, one unit
    /// per head, head 1 at the top; "stars": orbit angle × stars in field) are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The head row and its outage at the cursor, and the stars in every field there; `None`
    /// outside the plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<HeadsReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let alpha = p.x.from_px(x_px);
        let n = self.a.heads.len();
        let head = (p.id == "outages").then(|| {
            let row = (n as f64 - p.y.from_px(y_px)).floor();
            (row.max(0.0) as usize).min(n - 1)
        });
        let wrapped = alpha.rem_euclid(360.0);
        let outage = head.and_then(|h| {
            self.a.heads[h]
                .outages
                .iter()
                .find(|o| wrapped >= o.start_deg && wrapped <= o.end_deg)
                .cloned()
        });
        let step = 360.0 / (STAR_SAMPLES - 1) as f64;
        let i = ((wrapped / step).round() as usize).min(STAR_SAMPLES - 1);
        Some(HeadsReadout {
            panel: p.id,
            orbit_angle_deg: alpha,
            t_s: alpha / 360.0 * self.a.orbit_period_s,
            head,
            outage,
            stars_in_field: self.stars.iter().map(|s| s[i]).collect(),
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        let top = fig.panel("outages");
        let pen = Pen {
            area: root,
            panel: top,
        };
        let n = self.a.heads.len() as f64;
        for (i, h) in self.a.heads.iter().enumerate() {
            // Head 1 at the top: row i spans y = n − i − 1 … n − i.
            let (y0, y1) = (n - i as f64 - 0.85, n - i as f64 - 0.15);
            pen.rect((0.0, y0), (360.0, y1), GREEN.mix(0.25).filled())?;
            for o in &h.outages {
                let (c, _) = cause_style(o.cause);
                pen.rect((o.start_deg, y0), (o.end_deg, y1), c.mix(0.8).filled())?;
            }
            let (x, y) = (top.plot_px.left + 4, pen.at(0.0, n - i as f64 - 0.5).1);
            text(
                root,
                &format!("head {}", i + 1),
                (x, y as i32),
                12.0,
                HPos::Left,
                VPos::Center,
            )?;
        }
        let pen = Pen {
            area: root,
            panel: fig.panel("stars"),
        };
        let step = 360.0 / (STAR_SAMPLES - 1) as f64;
        for (i, s) in self.stars.iter().enumerate() {
            let c = HEAD_COLOURS[i % HEAD_COLOURS.len()];
            pen.line(
                s.iter()
                    .enumerate()
                    .map(|(k, &v)| (k as f64 * step, v as f64)),
                c.stroke_width(2),
            )?;
        }
        let mut needed = self.min_stars.clone();
        needed.sort_unstable();
        needed.dedup();
        for m in needed {
            pen.dashed(
                (0.0, m as f64),
                (360.0, m as f64),
                INK.mix(0.6).stroke_width(1),
            )?;
        }
        draw_over(root, fig)
    }
}

/// One update of the two-axis gimbal: the star its policy chose.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TwoAxisUpdate {
    /// Time from the ascending node, s.
    pub t_s: f64,
    /// Orbit angle, deg.
    pub orbit_angle_deg: f64,
    /// The star chosen.
    pub star: String,
    /// Its catalog number.
    pub id: u32,
    /// Its magnitude.
    pub mag: f64,
    /// Outer-gimbal angle, deg.
    pub outer_deg: f64,
    /// Inner-gimbal angle, deg.
    pub inner_deg: f64,
    /// Candidates the policy chose from.
    pub candidates: usize,
}

/// The chosen star per update: the schedule built from `slots` (one orbit; its sightings carry
/// the chosen angles), each matched to its slot's candidate.
pub fn two_axis_updates(
    orbit: &Orbit,
    slots: &[UpdateSlot],
    schedule: &Schedule,
    catalog: &PreparedCatalog,
) -> Vec<TwoAxisUpdate> {
    let period = orbit.period_s();
    schedule
        .sightings
        .iter()
        .filter(|s| s.t_s < period)
        .filter_map(|s| {
            let slot = slots.iter().find(|x| x.t_s == s.t_s)?;
            let inner = s.inner_deg.unwrap_or(0.0);
            let c = slot
                .candidates
                .iter()
                .find(|c| c.outer_deg == s.gimbal_deg && c.inner_deg == inner)?;
            let star = catalog.star(c.entry as usize);
            Some(TwoAxisUpdate {
                t_s: s.t_s,
                orbit_angle_deg: (s.t_s / period) * 360.0,
                star: catalog.catalog.display_name(star),
                id: star.id,
                mag: c.mag,
                outer_deg: c.outer_deg,
                inner_deg: c.inner_deg,
                candidates: slot.candidates.len(),
            })
        })
        .collect()
}

/// What the two-axis chart shows under the cursor: the update nearest in orbit angle.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TwoAxisReadout {
    /// "outer" or "inner".
    pub panel: &'static str,
    /// Orbit angle at the cursor, deg.
    pub orbit_angle_deg: f64,
    /// The nearest update.
    pub update: Option<TwoAxisUpdate>,
}

/// The two-axis gimbal's chosen star per update, laid out.
pub struct TwoAxisChart {
    updates: Vec<TwoAxisUpdate>,
    limits: [(f64, f64); 2],
    fig: Figure,
}

fn two_axis_spec(
    caption: String,
    x: (f64, f64),
    outer: (f64, f64),
    inner: (f64, f64),
) -> FigureSpec {
    let mut top = PanelSpec::new(
        "outer",
        AxisSpec::degrees(x.0, x.1),
        AxisSpec::degrees(outer.0, outer.1),
        "",
        "outer gimbal γ, deg",
    );
    top.x_labels = false;
    FigureSpec {
        caption,
        blocks: vec![
            Block::Legend(vec![
                LegendEntry::new("chosen star", Mark::Dot(BLUE)),
                LegendEntry::new("gimbal limits", Mark::Line(INK)),
            ]),
            Block::Row(RowSpec {
                panels: vec![top],
                weight: 0.5,
                min_plot_h: 110,
                plot_aspect: None,
            }),
            Block::Row(RowSpec {
                panels: vec![PanelSpec::new(
                    "inner",
                    AxisSpec::degrees(x.0, x.1),
                    AxisSpec::linear(inner.0, inner.1),
                    "orbit angle from the ascending node, deg",
                    "inner gimbal, deg",
                )],
                weight: 0.5,
                min_plot_h: 110,
                plot_aspect: None,
            }),
        ],
    }
}

/// The layout of a typical two-axis chart, for sizing.
pub(crate) fn sample_two_axis_spec() -> FigureSpec {
    two_axis_spec(
        "Two-axis gimbal — 19 updates per orbit, brightest of 12 candidates on average".into(),
        (0.0, 360.0),
        (-99.0, 99.0),
        (-11.0, 11.0),
    )
}

fn padded((lo, hi): (f64, f64)) -> (f64, f64) {
    let pad = 0.05 * (hi - lo).max(1.0);
    (lo - pad, hi + pad)
}

impl TwoAxisChart {
    /// The chart of `updates` within outer-gimbal limits `outer` (the gimbal-plane angle γ
    /// from zenith, as [`TwoAxisUpdate::outer_deg`]: the boresight plus its limits) and
    /// inner-gimbal limits `inner` (deg), `policy` naming the selection in the caption.
    pub fn new(
        updates: &[TwoAxisUpdate],
        outer: (f64, f64),
        inner: (f64, f64),
        policy: &str,
        view: ChartView,
    ) -> Self {
        let mean = if updates.is_empty() {
            0.0
        } else {
            updates.iter().map(|u| u.candidates as f64).sum::<f64>() / updates.len() as f64
        };
        let caption = format!(
            "Two-axis gimbal — {} updates per orbit, {policy} of {} candidates on average",
            updates.len(),
            fmt_num(mean, 1)
        );
        let spec = two_axis_spec(caption, view.x_or(0.0, 360.0), padded(outer), padded(inner));
        let mut updates = updates.to_vec();
        updates.sort_by(|a, b| a.orbit_angle_deg.total_cmp(&b.orbit_angle_deg));
        Self {
            updates,
            limits: [outer, inner],
            fig: layout(&spec, view.size.width_px, view.size.height_px),
        }
    }

    /// Where the caption, legend and panels ("outer", "inner": orbit angle, deg × gimbal
    /// angle, deg) are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| self.draw(root))
    }

    /// The update nearest in orbit angle to the cursor; `None` outside the plots.
    pub fn pick(&self, x_px: f64, y_px: f64) -> Option<TwoAxisReadout> {
        let p = self.fig.layout.panel_at(x_px, y_px)?;
        let alpha = p.x.from_px(x_px);
        let xs: Vec<f64> = self.updates.iter().map(|u| u.orbit_angle_deg).collect();
        Some(TwoAxisReadout {
            panel: p.id,
            orbit_angle_deg: alpha,
            update: nearest_index(&xs, alpha).map(|i| self.updates[i].clone()),
        })
    }

    fn draw(&self, root: &Area<'_>) -> DrawResult {
        let fig = &self.fig;
        draw_under(root, fig)?;
        for (id, (lo, hi), angle) in [
            ("outer", self.limits[0], 0usize),
            ("inner", self.limits[1], 1usize),
        ] {
            let panel = fig.panel(id);
            let pen = Pen { area: root, panel };
            for y in [lo, hi] {
                pen.line(
                    [(panel.x.lo, y), (panel.x.hi, y)],
                    INK.mix(0.5).stroke_width(1),
                )?;
            }
            pen.dots(
                self.updates.iter().map(|u| {
                    (
                        u.orbit_angle_deg,
                        if angle == 0 { u.outer_deg } else { u.inner_deg },
                    )
                }),
                3,
                BLUE.filled(),
            )?;
        }
        draw_over(root, fig)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ChartSize;
    use pads_core::Scenario;
    use pads_core::catalog::Catalog;
    use pads_core::tracker::{fixed_head, two_axis};

    /// The heads chart picks the outage drawn under the cursor (the core's interval and cause)
    /// and, at a sample angle, the star count computed by brute force from the catalog; the
    /// two-axis chart picks the update whose dot is under the cursor.
    #[test]
    fn picks_are_the_drawn_values() {
        let s = Scenario::from_json(r#"{"tracker": {"kind": "fixed_head", "heads": [{"boresight_body": [0, -0.707, -0.707]}, {"boresight_body": [0, 0.707, -0.707], "fov_deg": 10}]}}"#)
            .unwrap()
            .resolve()
            .unwrap();
        let prepared = Catalog::hipparcos().prepare(s.epoch.as_ref());
        let heads = &s.tracker_kinds.heads;
        let a = fixed_head::availability(&s.orbit, heads, &s.sun_direction(), None, &prepared);
        let stars = stars_in_field(&s.orbit, heads, &prepared);
        let size = ChartSize::new(800.0, 500.0).unwrap();
        let ch = HeadsChart::new(&a, heads, stars.clone(), size.into()).unwrap();
        let p = ch.layout().panel("outages").unwrap().clone();
        let (h, o) = a
            .heads
            .iter()
            .enumerate()
            .find_map(|(i, h)| h.outages.first().map(|o| (i, o.clone())))
            .expect("an outage");
        let mid = 0.5 * (o.start_deg + o.end_deg);
        let (x, y) = p.to_px(mid, heads.len() as f64 - h as f64 - 0.5);
        let r = ch.pick(x, y).unwrap();
        assert_eq!(r.head, Some(h));
        assert_eq!(r.outage, Some(o));
        let q = ch.layout().panel("stars").unwrap().clone();
        let (x, y) = q.to_px(90.0, 1.0);
        let r = ch.pick(x, y).unwrap();
        assert!((r.orbit_angle_deg - 90.0).abs() < 0.5);
        // Brute force at α = 90°: the second head's 10° field.
        let b = heads[1].boresight();
        let bi = boresight_inertial(&s.orbit, &b, 90f64.to_radians());
        let n = prepared.count_brighter_than(heads[1].mag_limit);
        let direct = (0..n)
            .filter(|&k| prepared.unit(k).dot(&bi) >= 5f64.to_radians().cos())
            .count();
        assert_eq!(r.stars_in_field[1], direct);
        assert!(ch.svg().unwrap().starts_with("<svg"));

        let s = Scenario::from_json(r#"{"tracker": {"kind": "two_axis"}}"#)
            .unwrap()
            .resolve()
            .unwrap();
        let k = &s.tracker_kinds.two_axis;
        let slots = two_axis::update_slots(&s.orbit, k, &s.sun_direction(), None, &prepared);
        let schedule = pads_core::analysis::schedule_prepared(&s, &prepared, None);
        let updates = two_axis_updates(&s.orbit, &slots, &schedule, &prepared);
        assert!(!updates.is_empty());
        assert_eq!(
            updates.len(),
            slots.iter().filter(|x| !x.candidates.is_empty()).count()
        );
        // Brightest: the first candidate of each slot.
        let first = slots.iter().find(|x| !x.candidates.is_empty()).unwrap();
        assert_eq!(updates[0].mag, first.candidates[0].mag);
        let ch = TwoAxisChart::new(
            &updates,
            (
                k.boresight_deg + k.outer_min_deg,
                k.boresight_deg + k.outer_max_deg,
            ),
            (k.inner_min_deg, k.inner_max_deg),
            "brightest",
            size.into(),
        );
        let u = &updates[updates.len() / 2];
        let p = ch.layout().panel("inner").unwrap().clone();
        let (x, y) = p.to_px(u.orbit_angle_deg, u.inner_deg);
        assert_eq!(ch.pick(x, y).unwrap().update.as_ref(), Some(u));
        let o = ch.layout().panel("outer").unwrap().clone();
        let (x, y) = o.to_px(u.orbit_angle_deg, u.outer_deg);
        assert!(
            o.plot_px.contains(x, y),
            "the outer angle is inside its panel"
        );
        assert_eq!(ch.pick(x, y).unwrap().update.as_ref(), Some(u));
        assert!(ch.svg().unwrap().starts_with("<svg"));
    }
}
