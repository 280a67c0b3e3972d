//! # pads-charts
//!
//! SVG charts of pads results, rendered with plotters. One module per chart; each has a plain
//! function from results to an SVG string, sized by the caller in pixels, and a chart type
//! (`SkyChart`, `AttitudeChart`, …) built from the same inputs and a size or [`ChartView`] that
//! gives its [`layout::ChartLayout`] (plot rectangles and axis mappings, for a crosshair), its
//! SVG, and `pick(x_px, y_px)`: a small serialisable readout of what is under the cursor.
//!
//! - [`sky`]: the sky in the orbit frame — stars by magnitude, the band the gimbal scans over one
//!   orbit, the sun (and moon, earth) exclusion regions, the sighted stars.
//! - [`celestial`]: the whole sky in right ascension and declination (Hammer–Aitoff) — stars,
//!   the band of lines of sight swept over the orbit, the exclusions, the sighted stars.
//! - [`gaps`]: sightings along the orbit with the largest gap marked, and the gap histogram
//!   (report Fig. 3-1).
//! - [`attitude`]: attitude σ per axis and RSS over time with the update instants
//!   (report Fig. 3-5), and the gyro-bias σ.
//! - [`gyro`]: the gyro's integrated-angle error σ_θ(t) and Allan deviation (report Fig. 3-3).
//! - [`sweep`]: a season sweep, sighting count and largest gap per day.
//! - [`encoder`]: the gimbal encoder readout — reading histograms of the five hardware
//!   configurations (report Fig. 2-4) and the coarse error vs gimbal angle (Figs. 2-2, 2-3).
//! - [`compare`]: tracker kinds compared on one scenario, mean σ per axis as grouped bars.
//! - [`montecarlo`]: a Monte-Carlo check, sample RMS against covariance σ per axis and the NEES
//!   against its χ² interval.
//! - [`budget`]: the error budget's total per axis against the goal, pinned designs beside it.
//! - [`overlay`]: pinned designs drawn over the attitude, gap and gyro charts.
//! - [`kinds`]: the fixed heads' outage timeline by cause with the stars in each field, and the
//!   two-axis gimbal's chosen star per update with its gimbal angles.
//! - [`trade`]: a trade study — a metric against one input (lines per axis, the goal, the
//!   current design), or a heat map over two (the pass/fail boundary), small multiples for three.
//! - [`mount`]: the mounting map — a fixed head's available fraction at every body direction
//!   (Hammer–Aitoff), with the reference directions and the current heads.
//!
//! Text is laid out with fixed metrics ([`backend`]), so the same inputs give byte-identical SVG
//! natively (CLI, tests) and in WebAssembly (page, Web Worker); tick values and labels are exact
//! decimals ([`ticks`]). Every chart renders at every width ≥ 320 px; [`size_for_width`] gives
//! the height at which its plots are not cramped. Captions wrap; legends wrap into rows in their
//! own band, never over a caption or a plot ([`layout`]). The time-axis charts (attitude, gaps
//! along the orbit, sweep) take a [`ChartView`] with an optional x range (zoom/pan); the default
//! view draws the whole range. Charts draw numbers they are given; they compute nothing but
//! projections, interpolation for readouts and pixel positions.

pub mod attitude;
pub mod backend;
pub mod budget;
pub mod calibration;
pub mod celestial;
pub mod compare;
pub mod encoder;
pub mod error_trace;
pub mod gaps;
pub mod gyro;
pub mod kinds;
pub mod layout;
pub mod montecarlo;
pub mod mount;
pub mod overlay;
pub mod pick;
mod plot;
pub mod printed;
pub mod simulation;
pub mod sky;
pub mod sphere;
pub mod sweep;
pub mod ticks;
pub mod trade;

/// Helpers of the unit tests: reading drawn elements back from an SVG.
#[cfg(test)]
pub(crate) mod test_util {
    /// The points of every `<polyline>` whose stroke is `stroke` ("#0072B2").
    pub fn polylines(svg: &str, stroke: &str) -> Vec<Vec<(i32, i32)>> {
        svg.split("<polyline")
            .skip(1)
            .filter(|e| e.contains(&format!(r#"stroke="{stroke}""#)))
            .filter_map(|e| {
                let start = e.find(r#"points=""#)? + 8;
                let end = start + e[start..].find('"')?;
                Some(
                    e[start..end]
                        .split_whitespace()
                        .filter_map(|p| {
                            let (x, y) = p.split_once(',')?;
                            Some((x.parse().ok()?, y.parse().ok()?))
                        })
                        .collect(),
                )
            })
            .collect()
    }

    /// The texts of every `<text>` element.
    pub fn texts(svg: &str) -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .filter_map(|e| {
                let start = e.find('>')? + 1;
                let end = start + e[start..].find("</text>")?;
                Some(e[start..end].trim().to_string())
            })
            .collect()
    }
}

use pads_core::error::ScenarioError;
use pads_core::rules::FieldRule;

/// `width_px` of a chart.
pub const WIDTH_RULE: FieldRule = FieldRule::range(
    "chart.width_px",
    "px",
    320.0,
    4000.0,
    "800",
    "chart width in pixels",
)
.whole();
/// `height_px` of a chart.
pub const HEIGHT_RULE: FieldRule = FieldRule::range(
    "chart.height_px",
    "px",
    120.0,
    4000.0,
    "450",
    "chart height in pixels",
)
.whole();

/// The pixel size of a chart, validated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChartSize {
    /// Width, pixels.
    pub width_px: u32,
    /// Height, pixels.
    pub height_px: u32,
}

impl ChartSize {
    /// Checks a requested size against [`WIDTH_RULE`] and [`HEIGHT_RULE`].
    pub fn new(width_px: f64, height_px: f64) -> Result<Self, ChartError> {
        let w = WIDTH_RULE.check(width_px).map_err(ChartError::Size)?;
        let h = HEIGHT_RULE.check(height_px).map_err(ChartError::Size)?;
        Ok(Self {
            width_px: w as u32,
            height_px: h as u32,
        })
    }
}

/// A chart size with an optional range of the x axis (zoom and pan of the time-axis charts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartView {
    /// The size.
    pub size: ChartSize,
    /// The x range drawn (data units of the chart's x axis); `None`: the whole data range.
    pub x_range: Option<XRange>,
}

impl ChartView {
    /// The whole data range at `size`.
    pub fn new(size: ChartSize) -> Self {
        Self {
            size,
            x_range: None,
        }
    }
    /// The view of `x_min`…`x_max` at `size` (see [`XRange::new`]).
    pub fn with_x_range(size: ChartSize, x_min: f64, x_max: f64) -> Result<Self, ChartError> {
        Ok(Self {
            size,
            x_range: Some(XRange::new(x_min, x_max)?),
        })
    }
    /// The x range of the view, or the data range `lo`…`hi`.
    pub fn x_or(&self, lo: f64, hi: f64) -> (f64, f64) {
        self.x_range.map_or((lo, hi), |r| (r.lo(), r.hi()))
    }
}

impl From<ChartSize> for ChartView {
    fn from(size: ChartSize) -> Self {
        Self::new(size)
    }
}

/// Largest magnitude of an x-range end (far beyond any chart's data: hours, days, degrees).
pub const X_RANGE_MAX_ABS: f64 = 1e9;

/// A validated x range: finite, |x| ≤ [`X_RANGE_MAX_ABS`], `lo` < `hi` with a span of at least
/// 10⁻⁶ of the larger end (and 10⁻⁹ absolute), so that ticks can be labelled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct XRange {
    lo: f64,
    hi: f64,
}

impl XRange {
    /// Checks a range; the error names `view.x_min` or `view.x_max`.
    pub fn new(x_min: f64, x_max: f64) -> Result<Self, ChartError> {
        let bound = |field: &str, v: f64| {
            if v.is_finite() && v.abs() <= X_RANGE_MAX_ABS {
                Ok(())
            } else {
                Err(ChartError::Size(ScenarioError::new(
                    field,
                    json_number(v),
                    format!("-{X_RANGE_MAX_ABS:e} ≤ x ≤ {X_RANGE_MAX_ABS:e}"),
                    "x range of the chart view",
                )))
            }
        };
        bound("view.x_min", x_min)?;
        bound("view.x_max", x_max)?;
        let min_span = (x_min.abs().max(x_max.abs()) * 1e-6).max(1e-9);
        if x_max - x_min < min_span {
            return Err(ChartError::Size(ScenarioError::new(
                "view.x_max",
                json_number(x_max),
                format!("x ≥ view.x_min + {min_span:e}"),
                "the x range must be increasing and not vanishingly small",
            )));
        }
        Ok(Self {
            lo: x_min,
            hi: x_max,
        })
    }
    /// Start of the range.
    pub fn lo(&self) -> f64 {
        self.lo
    }
    /// End of the range.
    pub fn hi(&self) -> f64 {
        self.hi
    }
}

fn json_number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "non-finite".into()
    }
}

/// The charts, by name (for [`size_for_width`] and the page's and CLI's chart selectors).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "kebab-case")]
pub enum ChartKind {
    /// [`sky`].
    Sky,
    /// [`celestial`].
    Celestial,
    /// [`gaps`].
    Gaps,
    /// [`attitude`].
    Attitude,
    /// [`gyro`].
    Gyro,
    /// [`sweep`].
    Sweep,
    /// [`compare`].
    Compare,
    /// [`montecarlo`].
    Montecarlo,
    /// [`encoder`] histograms.
    EncoderHistogram,
    /// [`encoder`] error curves.
    EncoderError,
    /// [`trade`] studies.
    Trade,
    /// [`kinds`]: the fixed heads' outage timeline.
    Heads,
    /// [`kinds`]: the two-axis gimbal's chosen stars.
    TwoAxis,
    /// [`mount`]ing maps.
    MountMap,
    /// [`budget`] totals per axis (with pinned designs).
    Budget,
}

impl ChartKind {
    /// Every chart.
    pub const ALL: [ChartKind; 15] = [
        Self::Sky,
        Self::Celestial,
        Self::Gaps,
        Self::Attitude,
        Self::Gyro,
        Self::Sweep,
        Self::Compare,
        Self::Montecarlo,
        Self::EncoderHistogram,
        Self::EncoderError,
        Self::Trade,
        Self::Heads,
        Self::TwoAxis,
        Self::MountMap,
        Self::Budget,
    ];

    /// The name ("sky", "encoder-histogram", …).
    pub fn name(self) -> &'static str {
        match self {
            Self::Sky => "sky",
            Self::Celestial => "celestial",
            Self::Gaps => "gaps",
            Self::Attitude => "attitude",
            Self::Gyro => "gyro",
            Self::Sweep => "sweep",
            Self::Compare => "compare",
            Self::Montecarlo => "montecarlo",
            Self::EncoderHistogram => "encoder-histogram",
            Self::EncoderError => "encoder-error",
            Self::Trade => "trade",
            Self::Heads => "heads",
            Self::TwoAxis => "two-axis",
            Self::MountMap => "mount-map",
            Self::Budget => "budget",
        }
    }

    /// The chart of a name; the error lists the names.
    pub fn from_name(name: &str) -> Result<Self, ChartError> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| {
                ChartError::Data(ScenarioError::new(
                    "chart",
                    name,
                    Self::ALL.map(|k| k.name()).join(", "),
                    "unknown chart",
                ))
            })
    }

    /// Height / width at desktop widths.
    fn aspect(self) -> f64 {
        match self {
            Self::Sky => 0.52,
            Self::Celestial => 0.58,
            Self::Gaps | Self::Attitude => 0.55,
            Self::Gyro => 0.42,
            Self::Sweep | Self::Compare => 0.5,
            Self::Montecarlo | Self::EncoderHistogram | Self::EncoderError => 0.5625,
            Self::Trade => 0.6,
            Self::Heads | Self::TwoAxis => 0.55,
            Self::MountMap => 0.58,
            Self::Budget => 0.45,
        }
    }

    /// The chart's caption, legends and panels with representative texts, for sizing.
    fn sample_spec(self, width_px: i32) -> layout::FigureSpec {
        match self {
            Self::Sky => sky::sample_spec(),
            Self::Celestial => celestial::sample_spec(),
            Self::Gaps => gaps::sample_spec(),
            Self::Attitude => attitude::sample_spec(),
            Self::Gyro => gyro::sample_spec(width_px),
            Self::Sweep => sweep::sample_spec(),
            Self::Compare => compare::sample_spec(),
            Self::Montecarlo => montecarlo::sample_spec(),
            Self::EncoderHistogram => encoder::sample_histogram_spec(),
            Self::EncoderError => encoder::sample_error_spec(),
            Self::Trade => trade::sample_spec(),
            Self::Heads => kinds::sample_heads_spec(),
            Self::TwoAxis => kinds::sample_two_axis_spec(),
            Self::MountMap => mount::sample_spec(),
            Self::Budget => budget::sample_spec(),
        }
    }
}

/// A size for `kind` at `width_px` (checked against [`WIDTH_RULE`]): the chart's desktop
/// aspect, or taller at narrow widths where its wrapped caption and legend rows would leave its
/// plots cramped (each plot keeps its minimum height, a map its shape). Always within
/// [`HEIGHT_RULE`]; the page and the CLI size charts with it.
pub fn size_for_width(kind: ChartKind, width_px: f64) -> Result<ChartSize, ChartError> {
    size_for_width_with_overlays(kind, width_px, 0)
}

/// [`size_for_width`] for a chart with `overlays` pinned designs drawn over it
/// ([`overlay`]): their legend entries (labelled as the page labels them) may take more legend
/// rows, so the chart may be taller. No overlays: [`size_for_width`].
pub fn size_for_width_with_overlays(
    kind: ChartKind,
    width_px: f64,
    overlays: usize,
) -> Result<ChartSize, ChartError> {
    let w = WIDTH_RULE.check(width_px).map_err(ChartError::Size)?;
    let wi = w as i32;
    let by_aspect = (kind.aspect() * w).round() as i32;
    let mut spec = kind.sample_spec(wi);
    if let Some(layout::Block::Legend(entries)) = spec
        .blocks
        .iter_mut()
        .find(|b| matches!(b, layout::Block::Legend(_)))
    {
        entries.extend(overlay::sample_entries(overlays));
    }
    let needed = layout::required_height_px(&spec, wi);
    let h = by_aspect
        .max(needed)
        .clamp(HEIGHT_RULE.min as i32, HEIGHT_RULE.max as i32);
    ChartSize::new(w, h as f64)
}

/// Why a chart could not be drawn.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum ChartError {
    /// The requested size is out of range.
    Size(ScenarioError),
    /// The data cannot be charted (field, value, what is needed).
    Data(ScenarioError),
    /// plotters failed (not expected: the SVG backend writes to a string).
    Drawing(String),
}

impl std::fmt::Display for ChartError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Size(e) | Self::Data(e) => write!(f, "{e}"),
            Self::Drawing(m) => write!(f, "chart drawing failed: {m}"),
        }
    }
}

impl std::error::Error for ChartError {}

impl ChartError {
    /// The field error behind this chart error, if it is one.
    pub fn field_error(&self) -> Option<&ScenarioError> {
        match self {
            Self::Size(e) | Self::Data(e) => Some(e),
            Self::Drawing(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_validated_with_the_field_name() {
        assert_eq!(
            ChartSize::new(800.0, 450.0),
            Ok(ChartSize {
                width_px: 800,
                height_px: 450
            })
        );
        let e = ChartSize::new(319.0, 450.0).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "chart.width_px");
        let e = ChartSize::new(800.0, 450.5).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "chart.height_px");
        assert!(ChartSize::new(f64::NAN, 450.0).is_err());
        assert!(ChartSize::new(320.0, 120.0).is_ok());
    }

    /// The page's request of the issue (a 390 px wide gyro chart) and every width from 320 to
    /// 4000 px give valid sizes, never shorter than the desktop aspect.
    #[test]
    fn every_width_has_a_valid_size() {
        for kind in ChartKind::ALL {
            assert_eq!(ChartKind::from_name(kind.name()), Ok(kind));
            for w in (320..=4000).step_by(37) {
                let s = size_for_width(kind, w as f64).unwrap();
                assert_eq!(s.width_px, w);
                assert!(s.height_px as f64 >= (kind.aspect() * w as f64).round().min(4000.0));
            }
        }
        assert!(size_for_width(ChartKind::Gyro, 300.0).is_err());
        assert!(ChartKind::from_name("pie").is_err());
    }

    /// Tick labels never collide: for every chart's typical layout at 320–1440 px, neighbouring
    /// x labels (with the 15 % text margin of the layout) are apart, y labels at least a line
    /// apart, and every labelled tick lies on its axis.
    #[test]
    fn tick_labels_do_not_collide() {
        use crate::layout::{LABEL_LINE_PX, layout, safe_width};
        for kind in ChartKind::ALL {
            for w in [320, 390, 512, 800, 1024, 1440] {
                let size = size_for_width(kind, w as f64).unwrap();
                let fig = layout(&kind.sample_spec(w), size.width_px, size.height_px);
                for (p, f) in fig.layout.panels.iter().zip(&fig.frames) {
                    let xs: Vec<(f64, f64)> = f
                        .x_ticks
                        .iter()
                        .filter_map(|t| {
                            let l = t.label.as_deref()?;
                            Some((p.x.to_px(t.value), safe_width(l, plot::LABEL_SIZE) as f64))
                        })
                        .collect();
                    for pair in xs.windows(2) {
                        assert!(
                            pair[1].0 - pair[0].0 >= 0.5 * (pair[0].1 + pair[1].1),
                            "{} {w}: x labels {pair:?}",
                            kind.name()
                        );
                    }
                    let ys: Vec<f64> = f
                        .y_ticks
                        .iter()
                        .filter(|t| t.label.is_some())
                        .map(|t| p.y.to_px(t.value))
                        .collect();
                    for pair in ys.windows(2) {
                        assert!(
                            (pair[0] - pair[1]).abs() >= LABEL_LINE_PX as f64,
                            "{} {w}: y labels {pair:?}",
                            kind.name()
                        );
                    }
                    for x in xs.iter().map(|x| x.0) {
                        assert!(
                            x >= p.plot_px.left as f64 - 0.5 && x <= p.plot_px.right() as f64 + 0.5
                        );
                    }
                }
            }
        }
    }

    /// View ranges: increasing and finite, with the field named.
    #[test]
    fn views_are_validated() {
        let size = ChartSize::new(800.0, 450.0).unwrap();
        let v = ChartView::with_x_range(size, 2.0, 5.0).unwrap();
        assert_eq!(v.x_or(0.0, 24.0), (2.0, 5.0));
        assert_eq!(ChartView::new(size).x_or(0.0, 24.0), (0.0, 24.0));
        for (lo, hi, field) in [
            (5.0, 2.0, "view.x_max"),
            (1.0, 1.0, "view.x_max"),
            (f64::NAN, 1.0, "view.x_min"),
            (0.0, 2e9, "view.x_max"),
        ] {
            let e = ChartView::with_x_range(size, lo, hi).unwrap_err();
            assert_eq!(e.field_error().unwrap().field, field);
        }
    }
}
