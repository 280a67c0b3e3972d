//! Interactive charts: every scenario chart by name in a view (size, x range, and the
//! parameters of the sweep and Monte-Carlo), drawn as SVG with its layout, or picked at a
//! cursor position — the same chart types (`pads_charts::*::…Chart`) the CLI draws, so the
//! page's readout is the chart's own `pick`.

use crate::api::{ApiError, Pads};
use pads_charts::layout::ChartLayout;
use pads_charts::{ChartSize, ChartView};
use pads_core::error::ScenarioError;
use pads_core::tracker::{fixed_head, two_axis};
use serde::{Deserialize, Serialize};

/// The charts [`Pads::chart`] draws, by name.
pub const CHART_NAMES: [&str; 11] = [
    "sky",
    "celestial",
    "gaps",
    "attitude",
    "gyro",
    "sweep",
    "compare",
    "montecarlo",
    "heads",
    "two-axis",
    "simulation",
];

/// The charts whose x axis (time or orbit angle) zooms.
pub const ZOOMABLE: [&str; 5] = ["attitude", "gaps", "sweep", "heads", "two-axis"];

/// How a chart is drawn: its size, the x range shown (both ends or neither), and the days of a
/// sweep and the runs and seed of a Monte-Carlo.
#[derive(Debug, Clone, Deserialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
#[cfg_attr(all(test, not(target_arch = "wasm32")), ts(rename = "ChartViewSpec"))]
#[cfg_attr(all(test, not(target_arch = "wasm32")), ts(optional_fields))]
#[serde(deny_unknown_fields)]
pub struct ViewSpec {
    /// Width, px.
    pub width: f64,
    /// Height, px.
    pub height: f64,
    /// Start of the x range (data units of the chart's x axis).
    #[serde(default)]
    pub x_min: Option<f64>,
    /// End of the x range.
    #[serde(default)]
    pub x_max: Option<f64>,
    /// Days of a sweep chart.
    #[serde(default)]
    pub days: Option<f64>,
    /// Runs of a Monte-Carlo chart.
    #[serde(default)]
    pub runs: Option<f64>,
    /// Seed of a Monte-Carlo chart.
    #[serde(default)]
    pub seed: Option<f64>,
    /// Pinned designs drawn over the attitude, gap and gyro charts (`[{label, scenario}]`, at
    /// most 4: as the `…OverlaySvg` methods take them; absent or empty: the plain chart).
    #[serde(default)]
    #[cfg_attr(all(test, not(target_arch = "wasm32")), ts(type = "PinnedDesign[]"))]
    pub pins: Option<serde_json::Value>,
    /// The App. B.2 case (`"C1"` … `"C8"`) whose printed post-update σ the attitude chart
    /// draws as rings (the page's "Reproduce the report" guide); absent: none.
    #[serde(default)]
    pub b2_case: Option<String>,
    /// Gyro sample rate of a simulation chart, Hz (default 10).
    #[serde(default)]
    pub gyro_rate_hz: Option<f64>,
    /// A simulated run's error drawn on the attitude chart (absent: none).
    #[serde(default)]
    pub simulation: Option<TraceSpec>,
}

/// The simulated run whose error the attitude chart draws: `pads simulate --runs 1 --seed S
/// --gyro-rate-hz R`'s `first_run`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
#[cfg_attr(all(test, not(target_arch = "wasm32")), ts(optional_fields))]
#[serde(deny_unknown_fields)]
pub struct TraceSpec {
    /// Seed.
    pub seed: f64,
    /// Gyro sample rate, Hz (default 10).
    #[serde(default)]
    pub gyro_rate_hz: Option<f64>,
}

/// A chart drawn: its SVG and where its plots are (axis mappings for a crosshair and zoom).
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct ChartDrawing {
    /// The SVG text.
    pub svg: String,
    /// The layout.
    pub layout: ChartLayout,
}

fn view_error(field: &str, value: String, allowed: &str, reason: &str) -> ApiError {
    ApiError::Argument(ScenarioError::new(field, value, allowed, reason))
}

/// The printed post-update σ of App. B.2 case `case` (its rows with all three values).
pub fn b2_markers(case: &str) -> Result<pads_charts::printed::PrintedMarkers, ApiError> {
    use pads_core::analysis::report1974::b2;
    let c = b2::cases().iter().find(|c| c.case == case).ok_or_else(|| {
        let names: Vec<&str> = b2::cases().iter().map(|c| c.case.as_str()).collect();
        view_error(
            "view.b2_case",
            case.into(),
            &names.join(", "),
            "no such App. B.2 case",
        )
    })?;
    let rows: Vec<[f64; 3]> = c.rows.iter().filter_map(|r| r.post()).collect();
    let times = c
        .rows
        .iter()
        .filter(|r| r.post().is_some())
        .map(|r| r.t)
        .collect();
    Ok(pads_charts::printed::PrintedMarkers {
        label: format!("report App. B.2 case {case}: printed σ after update"),
        t: times,
        sigma_arcsec: [0, 1, 2].map(|i| rows.iter().map(|r| r[i]).collect()),
    })
}

/// Parses a view and checks it for the chart `name`.
pub fn parse_view(name: &str, text: &str) -> Result<(ViewSpec, ChartView), ApiError> {
    let spec: ViewSpec = serde_json::from_str(text).map_err(|e| {
        view_error(
            "view",
            text.chars().take(80).collect(),
            "{width, height, x_min?, x_max?, days?, runs?, seed?, pins?, b2_case?, gyro_rate_hz?, simulation?}",
            &e.to_string(),
        )
    })?;
    let size = ChartSize::new(spec.width, spec.height)?;
    let view = match (spec.x_min, spec.x_max) {
        (None, None) => ChartView::new(size),
        (Some(lo), Some(hi)) => {
            if !ZOOMABLE.contains(&name) {
                return Err(view_error(
                    "view.x_min",
                    format!("{lo} … {hi} for a {name} chart"),
                    &format!("only with {}", ZOOMABLE.join(", ")),
                    "the chart has no time axis to zoom",
                ));
            }
            ChartView::with_x_range(size, lo, hi)?
        }
        (lo, _) => {
            return Err(view_error(
                if lo.is_some() {
                    "view.x_max"
                } else {
                    "view.x_min"
                },
                "missing".into(),
                "both x_min and x_max, or neither",
                "an x range needs both ends",
            ));
        }
    };
    Ok((spec, view))
}

/// Each plot's rectangle `[left, top, width, height]`, px.
pub fn plot_rects(layout: &ChartLayout) -> Vec<[f64; 4]> {
    layout
        .panels
        .iter()
        .map(|p| {
            let r = p.plot_px;
            [r.left as f64, r.top as f64, r.width as f64, r.height as f64]
        })
        .collect()
}

/// Test points of a chart: 3 × 3 points inside each plot (at ¼, ½, ¾ of its width and
/// height, [`plot_rects`]), for comparing picks between builds.
pub fn pick_points(plots: &[[f64; 4]]) -> Vec<(f64, f64)> {
    const F: [f64; 3] = [0.25, 0.5, 0.75];
    let mut out = Vec::with_capacity(plots.len() * 9);
    for &[left, top, w, h] in plots {
        for a in F {
            for b in F {
                out.push((left + a * w, top + b * h));
            }
        }
    }
    out
}

/// What a chart call does with the chart: draw it, or pick at a cursor position.
#[derive(Debug, Clone, Copy)]
enum Mode {
    Draw,
    Pick(f64, f64),
}

/// A chart's readout (`null` outside its plots): the chart type's own, serialised as it is
/// (converted to JS directly, without an intermediate JSON value: a smaller module).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
#[cfg_attr(all(test, not(target_arch = "wasm32")), ts(rename = "ChartReadout"))]
#[serde(untagged)]
pub enum Readout {
    /// The sky map's.
    Sky(Option<pads_charts::sky::SkyReadout>),
    /// The celestial map's.
    Celestial(Option<pads_charts::celestial::CelestialReadout>),
    /// The gap chart's.
    Gaps(Option<pads_charts::gaps::GapReadout>),
    /// The attitude chart's.
    Attitude(Option<pads_charts::attitude::AttitudeReadout>),
    /// The gyro chart's.
    Gyro(Option<pads_charts::gyro::GyroReadout>),
    /// The sweep chart's.
    Sweep(Option<pads_charts::sweep::SweepReadout>),
    /// The comparison chart's.
    Compare(Option<pads_charts::compare::CompareReadout>),
    /// The Monte-Carlo chart's.
    Montecarlo(Option<pads_charts::montecarlo::MonteCarloReadout>),
    /// The fixed heads' chart's.
    Heads(Option<pads_charts::kinds::HeadsReadout>),
    /// The two-axis chart's.
    TwoAxis(Option<pads_charts::kinds::TwoAxisReadout>),
    /// The simulation (truth + EKF Monte-Carlo) chart's.
    Simulation(Option<pads_charts::simulation::SimulationReadout>),
}

/// A chart's result in a mode: its drawing, or its readout.
enum Output {
    Drawing(ChartDrawing),
    Readout(Box<Readout>),
}

macro_rules! chart_out {
    ($mode:expr, $variant:ident, $chart:expr) => {{
        let c = $chart;
        Ok(match $mode {
            Mode::Draw => Output::Drawing(ChartDrawing {
                svg: c.svg()?,
                layout: c.layout().clone(),
            }),
            Mode::Pick(x, y) => Output::Readout(Box::new(Readout::$variant(c.pick(x, y)))),
        })
    }};
}

impl Pads {
    /// The chart `name` ([`CHART_NAMES`]) of a scenario in a view (JSON [`ViewSpec`]): its SVG
    /// and layout.
    pub fn chart(&self, name: &str, text: &str, view_text: &str) -> Result<ChartDrawing, ApiError> {
        match self.chart_call(name, text, view_text, Mode::Draw)? {
            Output::Drawing(d) => Ok(d),
            Output::Readout(_) => unreachable!("a draw gives a drawing"),
        }
    }

    /// The readout of the chart `name` in a view at pixel (x, y) of the chart: the chart
    /// type's `pick` (`null` outside its plots).
    pub fn pick_chart(
        &self,
        name: &str,
        text: &str,
        view_text: &str,
        x_px: f64,
        y_px: f64,
    ) -> Result<Readout, ApiError> {
        if !(x_px.is_finite() && y_px.is_finite()) {
            return Err(view_error(
                "x_px",
                format!("{x_px}, {y_px}"),
                "finite pixel coordinates",
                "not a cursor position",
            ));
        }
        match self.chart_call(name, text, view_text, Mode::Pick(x_px, y_px))? {
            Output::Readout(r) => Ok(*r),
            Output::Drawing(_) => unreachable!("a pick gives a readout"),
        }
    }

    fn chart_call(
        &self,
        name: &str,
        text: &str,
        view_text: &str,
        mode: Mode,
    ) -> Result<Output, ApiError> {
        if !CHART_NAMES.contains(&name) {
            return Err(view_error(
                "chart",
                name.into(),
                &CHART_NAMES.join(", "),
                "unknown chart",
            ));
        }
        let (spec, view) = parse_view(name, view_text)?;
        let size = view.size;
        // The pinned designs' analyses (cached like every analysis), for the overlay charts.
        let pinned = match &spec.pins {
            Some(p) if matches!(name, "attitude" | "gaps" | "gyro") => {
                self.pinned(&p.to_string())?
            }
            _ => Vec::new(),
        };
        match name {
            "gyro" => {
                let r = crate::api::parse(text)?.resolve()?;
                let overlays: Vec<pads_charts::gyro::GyroOverlay<'_>> = pinned
                    .iter()
                    .map(|(label, p)| pads_charts::gyro::GyroOverlay {
                        label,
                        model: &p.resolved.gyro,
                    })
                    .collect();
                return chart_out!(
                    mode,
                    Gyro,
                    pads_charts::gyro::gyro_model_chart_with_overlays(&r.gyro, &overlays, size)?
                );
            }
            "sweep" => {
                let days = spec.days.unwrap_or(365.0);
                let r = self.sweep(text, days, &mut |_, _| true)?;
                let points: Vec<pads_charts::sweep::SweepDay> = r
                    .days
                    .iter()
                    .map(|d| pads_charts::sweep::SweepDay {
                        day: d.day as f64,
                        count: d.count,
                        max_gap_deg: d.max_gap_deg,
                    })
                    .collect();
                let title = format!("Season sweep, {} days", r.days.len());
                return chart_out!(
                    mode,
                    Sweep,
                    pads_charts::sweep::SweepChart::new(&points, &title, view)?
                );
            }
            "montecarlo" => {
                let r =
                    self.montecarlo(text, spec.runs.unwrap_or(200.0), spec.seed.unwrap_or(1.0))?;
                return chart_out!(
                    mode,
                    Montecarlo,
                    pads_charts::montecarlo::MonteCarloChart::new(&r, size)?
                );
            }
            "simulation" => {
                let r = self.simulation(
                    text,
                    spec.runs.unwrap_or(20.0),
                    spec.seed.unwrap_or(1.0),
                    spec.gyro_rate_hz
                        .unwrap_or(pads_core::simulation::DEFAULT_GYRO_RATE_HZ),
                    &mut |_, _| true,
                )?;
                return chart_out!(
                    mode,
                    Simulation,
                    pads_charts::simulation::SimulationChart::new(&r, size)?
                );
            }
            "compare" => {
                let r = self.compare_trackers(text)?;
                return chart_out!(
                    mode,
                    Compare,
                    pads_charts::compare::CompareChart::new(&r, size)?
                );
            }
            _ => {}
        }
        let a = self.analysis(text)?;
        let s = &a.resolved;
        let input = s.availability_input();
        match name {
            "sky" => chart_out!(
                mode,
                Sky,
                pads_charts::sky::SkyChart::new(&input, &a.prepared, &a.availability, size)
            ),
            "celestial" => chart_out!(
                mode,
                Celestial,
                pads_charts::celestial::CelestialChart::new(
                    &input,
                    &a.prepared,
                    &a.availability,
                    size
                )
            ),
            "gaps" => {
                let overlays: Vec<pads_charts::gaps::GapOverlay<'_>> = pinned
                    .iter()
                    .map(|(label, p)| pads_charts::gaps::GapOverlay {
                        label,
                        result: &p.availability,
                    })
                    .collect();
                chart_out!(
                    mode,
                    Gaps,
                    pads_charts::gaps::GapChart::with_overlays(
                        &a.availability,
                        &s.tracker,
                        view,
                        &overlays
                    )?
                )
            }
            "attitude" => {
                let c = a.covariance()?;
                let trace = match spec.simulation {
                    Some(t) => Some(self.simulation_trace(text, t.seed, t.gyro_rate_hz)?),
                    None => None,
                };
                let overlays = pinned
                    .iter()
                    .map(|(label, p)| {
                        let pc = p.covariance()?;
                        Ok(pads_charts::attitude::covariance_overlay(label, &pc)?)
                    })
                    .collect::<Result<Vec<_>, ApiError>>()?;
                let chart = pads_charts::attitude::covariance_chart_with_layers(
                    &c,
                    Some(s.budget.goal_arcsec),
                    Some(s.filter.settle_s),
                    view,
                    &overlays,
                    trace.as_ref(),
                )?;
                let chart = match &spec.b2_case {
                    Some(case) => chart.with_printed_markers(&b2_markers(case)?)?,
                    None => chart,
                };
                chart_out!(mode, Attitude, chart)
            }
            "heads" => {
                let heads = &s.tracker_kinds.heads;
                let fh = fixed_head::availability(
                    &s.orbit,
                    heads,
                    &s.sun_direction(),
                    s.epoch.as_ref(),
                    &a.prepared,
                );
                let stars = pads_charts::kinds::stars_in_field(&s.orbit, heads, &a.prepared);
                chart_out!(
                    mode,
                    Heads,
                    pads_charts::kinds::HeadsChart::new(&fh, heads, stars, view)?
                )
            }
            // "two-axis"
            _ => {
                let k = &s.tracker_kinds.two_axis;
                let slots = two_axis::update_slots(
                    &s.orbit,
                    k,
                    &s.sun_direction(),
                    s.epoch.as_ref(),
                    &a.prepared,
                );
                let mut kind = s.clone();
                kind.tracker_kinds.kind = pads_core::tracker::kinds::TrackerKind::TwoAxis;
                kind.schedule = None;
                let schedule = if s.tracker_kinds.kind == kind.tracker_kinds.kind {
                    a.schedule()
                } else {
                    std::rc::Rc::new(pads_core::analysis::schedule_prepared(
                        &kind,
                        &a.prepared,
                        None,
                    ))
                };
                let updates =
                    pads_charts::kinds::two_axis_updates(&s.orbit, &slots, &schedule, &a.prepared);
                let policy = match k.selection {
                    two_axis::SelectionPolicy::Brightest => "brightest",
                    two_axis::SelectionPolicy::BestConditioned => "best-conditioned",
                };
                chart_out!(
                    mode,
                    TwoAxis,
                    pads_charts::kinds::TwoAxisChart::new(
                        &updates,
                        (
                            k.boresight_deg + k.outer_min_deg,
                            k.boresight_deg + k.outer_max_deg,
                        ),
                        (k.inner_min_deg, k.inner_max_deg),
                        policy,
                        view,
                    )
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::Scenario;

    /// The API's chart is the chart type's own (the same SVG bytes as `pads chart` for the
    /// scenario and view), its layout the chart's; the pick is the chart's `pick` at the
    /// position; a view is checked with the field named.
    #[test]
    fn charts_and_picks_are_the_chart_types() {
        let e = Pads::new();
        let doc = r#"{"catalog": "seed1974", "fidelity": "seed1974"}"#;
        let view = r#"{"width": 800, "height": 440, "x_min": 2, "x_max": 6}"#;
        let d = e.chart("attitude", doc, view).unwrap();
        let a = e.analysis(doc).unwrap();
        let c = a.covariance().unwrap();
        let size = ChartSize::new(800.0, 440.0).unwrap();
        let direct = pads_charts::attitude::covariance_chart(
            &c,
            Some(a.resolved.budget.goal_arcsec),
            Some(a.resolved.filter.settle_s),
            ChartView::with_x_range(size, 2.0, 6.0).unwrap(),
        )
        .unwrap();
        assert_eq!(d.svg, direct.svg().unwrap());
        assert_eq!(&d.layout, direct.layout());
        let p = &d.layout.panels[0];
        assert_eq!((p.x.lo, p.x.hi), (2.0, 6.0));
        let (x, y) = p.to_px(4.0, p.y.lo.max(1.0));
        let r = serde_json::to_value(e.pick_chart("attitude", doc, view, x, y).unwrap()).unwrap();
        assert_eq!(
            r,
            serde_json::to_value(direct.pick(x, y)).unwrap(),
            "the readout is the chart's pick"
        );
        assert!((r["t_h"].as_f64().unwrap() - 4.0).abs() < 0.01);
        assert_eq!(
            e.pick_chart("attitude", doc, view, -5.0, -5.0).unwrap(),
            Readout::Attitude(None)
        );
        // Every chart draws in the plain view.
        let plain = r#"{"width": 640, "height": 400, "days": 3, "runs": 20, "seed": 2}"#;
        let small =
            r#"{"catalog": "seed1974", "fidelity": "seed1974", "filter": {"duration_s": 20000}}"#;
        for name in CHART_NAMES {
            let d = e
                .chart(name, small, plain)
                .unwrap_or_else(|err| panic!("{name}: {err}"));
            assert!(d.svg.starts_with("<svg"), "{name}");
            assert_eq!(d.layout.width_px, 640);
        }
        // Errors name the field.
        let err = |name: &str, v: &str| {
            e.chart(name, doc, v).unwrap_err().field_errors()[0]
                .field
                .clone()
        };
        assert_eq!(
            err(
                "sky",
                r#"{"width": 800, "height": 400, "x_min": 1, "x_max": 2}"#
            ),
            "view.x_min"
        );
        assert_eq!(
            err("gaps", r#"{"width": 800, "height": 400, "x_min": 1}"#),
            "view.x_max"
        );
        assert_eq!(
            err(
                "gaps",
                r#"{"width": 800, "height": 400, "x_min": 3, "x_max": 2}"#
            ),
            "view.x_max"
        );
        assert_eq!(
            err("gaps", r#"{"width": 100, "height": 400}"#),
            "chart.width_px"
        );
        assert_eq!(
            err("gaps", r#"{"width": 800, "height": 400, "zoom": 2}"#),
            "view"
        );
        assert_eq!(err("pie", plain), "chart");
        // The sky pick finds the star drawn under the cursor (its marker's pixel).
        let d = e.chart("sky", doc, plain).unwrap();
        let s = Scenario::from_json(doc).unwrap().resolve().unwrap();
        let chart = pads_charts::sky::SkyChart::new(
            &s.availability_input(),
            &a.prepared,
            &a.availability,
            ChartSize::new(640.0, 400.0).unwrap(),
        );
        assert_eq!(d.svg, chart.svg().unwrap());
        let frame = pads_charts::sky::orbit_frame(&s.orbit);
        let star = &a.availability.sightings[0].star;
        let k = (0..a.prepared.catalog.stars.len())
            .find(|&k| a.prepared.star_index[k] == star.catalog_index)
            .unwrap();
        let (lon, lat) = frame.lon_lat(&a.prepared.unit(k));
        let (x, y) = d.layout.panels[0].to_px(lon, lat);
        let r = serde_json::to_value(e.pick_chart("sky", doc, plain, x, y).unwrap()).unwrap();
        assert_eq!(r["star"]["name"], serde_json::json!(star.name));
    }

    /// With pins in the view, the attitude, gap and gyro charts are the `…OverlaySvg` methods'
    /// (the same pinned designs drawn over them); an empty list is the plain chart.
    #[test]
    fn pins_in_the_view_are_the_overlay_charts() {
        let e = Pads::new();
        let pins = r#"[{"label": "pin B", "scenario": {"tracker": {"mag_limit": 3.0}}}]"#;
        let view = format!(r#"{{"width": 800, "height": 450, "pins": {pins}}}"#);
        let empty = r#"{"width": 800, "height": 450, "pins": []}"#;
        assert_eq!(
            e.chart("attitude", "", &view).unwrap().svg,
            e.attitude_history_overlay_svg("", pins, 800.0, 450.0)
                .unwrap()
        );
        assert_eq!(
            e.chart("gaps", "", &view).unwrap().svg,
            e.gap_chart_overlay_svg("", pins, 800.0, 450.0).unwrap()
        );
        assert_eq!(
            e.chart("gyro", "", &view).unwrap().svg,
            e.gyro_curve_overlay_svg("", pins, 800.0, 450.0).unwrap()
        );
        assert_eq!(
            e.chart("attitude", "", empty).unwrap().svg,
            e.attitude_history_svg("", 800.0, 450.0).unwrap()
        );
        assert!(
            e.chart("attitude", "", &view)
                .unwrap()
                .svg
                .contains("pin B")
        );
    }
}
