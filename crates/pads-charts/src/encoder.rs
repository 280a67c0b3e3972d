//! The gimbal encoder readout (report §2.2): the histograms of repeated readings at one angle
//! for each hardware configuration, overlaid (report Fig. 2-4), and the coarse channel's
//! error-vs-angle curves (report Figs. 2-2 and 2-3).
//!
//! The charts draw what the core's [`EncoderResult`] holds: the histograms' bin centres (offset
//! from the exact phase, counts) and fractions, the static curves' samples (gimbal angle, deg;
//! coarse error, deg). Histograms are drawn as outlines (steps one count wide), so five overlaid
//! distributions stay readable; the legend is above the plot, one entry per row when they do
//! not fit side by side.

use crate::layout::{
    AxisSpec, Block, ChartLayout, Figure, FigureSpec, LegendEntry, PanelSpec, RowSpec, layout,
};
use crate::plot::{
    BLUE, GREEN, Mark, ORANGE, PURPLE, Pen, VERMILLION, draw_over, draw_under, fmt_num,
    render_figure,
};
use crate::{ChartError, ChartSize};
use pads_core::encoder::{EncoderResult, HistogramBin, StaticCurve};
use pads_core::error::ScenarioError;
use plotters::prelude::*;

/// One configuration's histogram.
#[derive(Debug, Clone, Copy)]
pub struct HistogramSeries<'a> {
    /// Legend label.
    pub label: &'a str,
    /// Bins, one count wide, in increasing offset (as the core returns them).
    pub bins: &'a [HistogramBin],
}

/// One error-vs-angle curve.
#[derive(Debug, Clone, Copy)]
pub struct ErrorCurve<'a> {
    /// Legend label.
    pub label: &'a str,
    /// Gimbal angles, deg.
    pub gimbal_deg: &'a [f64],
    /// Coarse-channel error at each angle, deg.
    pub error_deg: &'a [f64],
}

const COLOURS: [RGBColor; 5] = [BLUE, VERMILLION, GREEN, ORANGE, PURPLE];

/// A configuration name as shown: `passive_phase_shifter` → `passive phase shifter`.
fn display_name(name: &str) -> String {
    name.replace('_', " ").replace("vco", "VCO")
}

/// The histogram chart of an encoder run: every configuration's histogram of all readings at
/// the fixed angle, labelled with its std and 100-sample peak-to-peak.
pub fn encoder_histogram_svg(r: &EncoderResult, size: ChartSize) -> Result<String, ChartError> {
    encoder_histogram_chart(r, size)?.svg()
}

/// [`encoder_histogram_svg`], laid out.
pub fn encoder_histogram_chart(
    r: &EncoderResult,
    size: ChartSize,
) -> Result<EncoderChart, ChartError> {
    let labels: Vec<String> = r
        .configurations
        .iter()
        .map(|c| {
            format!(
                "{}: σ {} counts, p-p {}",
                display_name(&c.name),
                fmt_num(c.std_counts, 2),
                fmt_num(c.peak_to_peak_counts, 1)
            )
        })
        .collect();
    let series: Vec<HistogramSeries<'_>> = r
        .configurations
        .iter()
        .zip(&labels)
        .map(|(c, label)| HistogramSeries {
            label,
            bins: &c.histogram,
        })
        .collect();
    let title = format!(
        "Encoder readings at {}° ({} per configuration, {}-speed channel; report Fig. 2-4)",
        fmt_num(r.fixed_angle.angle_deg, 2),
        r.config.readings,
        r.fixed_angle.channel_speed
    );
    histogram_chart(&series, &title, size)
}

/// The error-vs-angle chart of an encoder run: the coarse channel's error over the travel in
/// each hardware state, labelled with its peak-to-peak.
pub fn encoder_error_curve_svg(r: &EncoderResult, size: ChartSize) -> Result<String, ChartError> {
    encoder_error_curve_chart(r, size)?.svg()
}

/// [`encoder_error_curve_svg`], laid out.
pub fn encoder_error_curve_chart(
    r: &EncoderResult,
    size: ChartSize,
) -> Result<EncoderChart, ChartError> {
    let data: Vec<(String, Vec<f64>, Vec<f64>)> = r
        .static_errors
        .iter()
        .map(|c: &StaticCurve| {
            (
                format!(
                    "{}: {}° p-p",
                    display_name(&c.name),
                    fmt_num(c.coarse_p_p_deg, 2)
                ),
                c.samples.iter().map(|s| s.gimbal_deg).collect(),
                c.samples.iter().map(|s| s.coarse_error_deg).collect(),
            )
        })
        .collect();
    let curves: Vec<ErrorCurve<'_>> = data
        .iter()
        .map(|(label, x, y)| ErrorCurve {
            label,
            gimbal_deg: x,
            error_deg: y,
        })
        .collect();
    error_curve_chart(
        &curves,
        "Coarse-channel error vs gimbal angle (as found: report Fig. 2-2; capacitor fixed: Fig. 2-3)",
        size,
    )
}

/// A laid-out encoder chart (histograms or error curves): its layout and SVG.
pub struct EncoderChart {
    fig: Figure,
    /// Each series' polyline (data coordinates) and colour.
    lines: Vec<(Vec<(f64, f64)>, RGBColor)>,
}

impl EncoderChart {
    /// Where the caption, legend and the panel ("histogram" or "error") are.
    pub fn layout(&self) -> &ChartLayout {
        &self.fig.layout
    }

    /// The SVG.
    pub fn svg(&self) -> Result<String, ChartError> {
        render_figure(&self.fig, |root| {
            draw_under(root, &self.fig)?;
            let pen = Pen {
                area: root,
                panel: &self.fig.layout.panels[0],
            };
            for (points, colour) in &self.lines {
                pen.line(points.iter().copied(), colour.stroke_width(2))?;
            }
            draw_over(root, &self.fig)
        })
    }
}

fn spec(title: &str, labels: Vec<String>, panel: PanelSpec) -> FigureSpec {
    FigureSpec {
        caption: title.to_string(),
        blocks: vec![
            Block::Legend(
                labels
                    .into_iter()
                    .zip(COLOURS.iter().cycle())
                    .map(|(l, c)| LegendEntry::new(l, Mark::Line(*c)))
                    .collect(),
            ),
            Block::Row(RowSpec {
                panels: vec![panel],
                weight: 1.0,
                min_plot_h: 180,
                plot_aspect: None,
            }),
        ],
    }
}

fn histogram_panel(x: (f64, f64), y_hi: f64) -> PanelSpec {
    PanelSpec::new(
        "histogram",
        AxisSpec::linear(x.0, x.1),
        AxisSpec::linear(0.0, y_hi),
        "reading − exact phase, counts (1 count = 1 LSB)",
        "readings, %",
    )
}

fn error_panel(x: (f64, f64), y: (f64, f64)) -> PanelSpec {
    PanelSpec::new(
        "error",
        AxisSpec::linear(x.0, x.1),
        AxisSpec::linear(y.0, y.1),
        "gimbal angle, deg",
        "coarse error, deg",
    )
}

/// The layout of a typical histogram chart, for sizing.
pub(crate) fn sample_histogram_spec() -> FigureSpec {
    spec(
        "Encoder readings at 7.50° (100000 per configuration, 64-speed channel; report Fig. 2-4)",
        [
            "as built: σ 1.92 counts, p-p 11.0",
            "passive phase shifter: σ 0.52 counts, p-p 3.0",
            "VCO: σ 0.50 counts, p-p 3.0",
            "digital filter: σ 0.33 counts, p-p 2.0",
            "all corrections: σ 0.29 counts, p-p 2.0",
        ]
        .map(String::from)
        .to_vec(),
        histogram_panel((-8.0, 8.0), 40.0),
    )
}

/// The layout of a typical error-curve chart, for sizing.
pub(crate) fn sample_error_spec() -> FigureSpec {
    spec(
        "Coarse-channel error vs gimbal angle (as found: report Fig. 2-2; capacitor fixed: Fig. 2-3)",
        [
            "as found: 0.80° p-p",
            "capacitor fixed: 0.12° p-p",
            "shielded: 0.05° p-p",
        ]
        .map(String::from)
        .to_vec(),
        error_panel((-45.0, 45.0), (-0.5, 0.5)),
    )
}

/// Overlaid histograms (outlines), fraction of readings in % against the offset from the exact
/// phase in counts, laid out.
pub fn histogram_chart(
    series: &[HistogramSeries<'_>],
    title: &str,
    size: ChartSize,
) -> Result<EncoderChart, ChartError> {
    for (i, s) in series.iter().enumerate() {
        let ok = !s.bins.is_empty()
            && s.bins.iter().all(|b| {
                b.offset_counts.is_finite() && b.fraction.is_finite() && b.fraction >= 0.0
            })
            && s.bins
                .windows(2)
                .all(|w| w[1].offset_counts > w[0].offset_counts);
        if !ok {
            return Err(ChartError::Data(ScenarioError::new(
                format!("histograms[{i}]"),
                format!("{} bins", s.bins.len()),
                "at least one bin, finite offsets in increasing order, fractions ≥ 0",
                "histogram cannot be drawn",
            )));
        }
    }
    if series.is_empty() {
        return Err(ChartError::Data(ScenarioError::new(
            "histograms",
            "0 series",
            "at least one histogram",
            "nothing to draw",
        )));
    }
    let all = || series.iter().flat_map(|s| s.bins.iter());
    let x_lo = all().map(|b| b.offset_counts).fold(f64::INFINITY, f64::min) - 1.0;
    let x_hi = all()
        .map(|b| b.offset_counts)
        .fold(f64::NEG_INFINITY, f64::max)
        + 1.0;
    let y_hi = all()
        .map(|b| b.fraction * 100.0)
        .fold(0.0, f64::max)
        .max(1e-9)
        * 1.15;
    let spec = spec(
        title,
        series.iter().map(|s| s.label.to_string()).collect(),
        histogram_panel((x_lo, x_hi), y_hi),
    );
    Ok(EncoderChart {
        fig: layout(&spec, size.width_px, size.height_px),
        lines: series
            .iter()
            .zip(COLOURS.iter().cycle())
            .map(|(s, c)| (steps(s.bins), *c))
            .collect(),
    })
}

/// Overlaid histograms (outlines), fraction of readings in % against the offset from the exact
/// phase in counts.
pub fn histogram_svg(
    series: &[HistogramSeries<'_>],
    title: &str,
    size: ChartSize,
) -> Result<String, ChartError> {
    histogram_chart(series, title, size)?.svg()
}

/// The outline of a histogram of one-count-wide bins: a step path from zero to zero.
fn steps(bins: &[HistogramBin]) -> Vec<(f64, f64)> {
    let mut p = Vec::with_capacity(2 * bins.len() + 2);
    if let Some(first) = bins.first() {
        p.push((first.offset_counts - 0.5, 0.0));
    }
    for b in bins {
        let y = b.fraction * 100.0;
        p.push((b.offset_counts - 0.5, y));
        p.push((b.offset_counts + 0.5, y));
    }
    if let Some(last) = bins.last() {
        p.push((last.offset_counts + 0.5, 0.0));
    }
    p
}

/// Error-vs-angle curves, error in deg against gimbal angle in deg, laid out.
pub fn error_curve_chart(
    curves: &[ErrorCurve<'_>],
    title: &str,
    size: ChartSize,
) -> Result<EncoderChart, ChartError> {
    for (i, c) in curves.iter().enumerate() {
        let ok = c.gimbal_deg.len() == c.error_deg.len()
            && c.gimbal_deg.len() >= 2
            && c.gimbal_deg
                .iter()
                .chain(c.error_deg)
                .all(|v| v.is_finite());
        if !ok {
            return Err(ChartError::Data(ScenarioError::new(
                format!("static_errors[{i}]"),
                format!("{} x, {} y", c.gimbal_deg.len(), c.error_deg.len()),
                "equal lengths ≥ 2, finite values",
                "curve cannot be drawn",
            )));
        }
    }
    if curves.is_empty() {
        return Err(ChartError::Data(ScenarioError::new(
            "static_errors",
            "0 curves",
            "at least one curve",
            "nothing to draw",
        )));
    }
    let min_max = |v: &mut dyn Iterator<Item = f64>| {
        v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        })
    };
    let (x0, x1) = min_max(&mut curves.iter().flat_map(|c| c.gimbal_deg.iter().copied()));
    let (y0, y1) = min_max(&mut curves.iter().flat_map(|c| c.error_deg.iter().copied()));
    let x1 = if x1 > x0 { x1 } else { x0 + 1.0 };
    let pad = ((y1 - y0) * 0.08).max(1e-3);
    let spec = spec(
        title,
        curves.iter().map(|c| c.label.to_string()).collect(),
        error_panel((x0, x1), (y0 - pad, y1 + pad)),
    );
    Ok(EncoderChart {
        fig: layout(&spec, size.width_px, size.height_px),
        lines: curves
            .iter()
            .zip(COLOURS.iter().cycle())
            .map(|(c, colour)| {
                (
                    c.gimbal_deg
                        .iter()
                        .copied()
                        .zip(c.error_deg.iter().copied())
                        .collect(),
                    *colour,
                )
            })
            .collect(),
    })
}

/// Error-vs-angle curves, error in deg against gimbal angle in deg.
pub fn error_curve_svg(
    curves: &[ErrorCurve<'_>],
    title: &str,
    size: ChartSize,
) -> Result<String, ChartError> {
    error_curve_chart(curves, title, size)?.svg()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bin(offset_counts: f64, fraction: f64) -> HistogramBin {
        HistogramBin {
            reading_counts: offset_counts.round() as i64,
            offset_counts,
            offset_arcsec: offset_counts * 0.309,
            readings: (fraction * 100.0) as usize,
            fraction,
        }
    }

    /// The outline of bins at −1, 0, 1 counts: from zero at −1.5 up and along each bin to zero
    /// at +1.5, in %.
    #[test]
    fn histogram_outline_is_a_step_path() {
        let bins = [bin(-1.0, 0.25), bin(0.0, 0.5), bin(1.0, 0.25)];
        assert_eq!(
            steps(&bins),
            vec![
                (-1.5, 0.0),
                (-1.5, 25.0),
                (-0.5, 25.0),
                (-0.5, 50.0),
                (0.5, 50.0),
                (0.5, 25.0),
                (1.5, 25.0),
                (1.5, 0.0)
            ]
        );
    }

    #[test]
    fn draws_labels_and_refuses_bad_data() {
        let bins = [bin(-1.0, 0.25), bin(0.0, 0.5), bin(1.0, 0.25)];
        let size = ChartSize::new(800.0, 450.0).unwrap();
        let s = [HistogramSeries {
            label: "as built test",
            bins: &bins,
        }];
        let svg = histogram_svg(&s, "histogram test", size).unwrap();
        assert!(svg.contains("histogram test") && svg.contains("as built test"));
        let unordered = [bin(0.0, 0.5), bin(-1.0, 0.5)];
        let s = [
            s[0],
            HistogramSeries {
                label: "x",
                bins: &unordered,
            },
        ];
        let e = histogram_svg(&s, "t", size).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "histograms[1]");
        assert!(histogram_svg(&[], "t", size).is_err());

        let x = [-45.0, 0.0, 45.0];
        let y = [0.1, -0.2, 0.3];
        let c = [ErrorCurve {
            label: "capacitor fixed test",
            gimbal_deg: &x,
            error_deg: &y,
        }];
        let svg = error_curve_svg(&c, "error test", size).unwrap();
        assert!(svg.contains("error test") && svg.contains("capacitor fixed test"));
        let short = [ErrorCurve {
            label: "x",
            gimbal_deg: &x[..2],
            error_deg: &y,
        }];
        let e = error_curve_svg(&short, "t", size).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "static_errors[0]");
    }

    /// The charts of the default run name the five configurations with the std the result
    /// holds, and the three hardware states.
    #[test]
    fn encoder_charts_of_the_default_run() {
        let r = pads_core::encoder::simulate(&pads_core::encoder::EncoderConfig::default());
        let size = ChartSize::new(900.0, 450.0).unwrap();
        let svg = encoder_histogram_svg(&r, size).unwrap();
        for c in &r.configurations {
            let label = format!(
                "{}: σ {} counts",
                display_name(&c.name),
                fmt_num(c.std_counts, 2)
            );
            assert!(svg.contains(&label), "{label}");
        }
        let svg = encoder_error_curve_svg(&r, size).unwrap();
        for name in ["as found", "capacitor fixed", "shielded"] {
            assert!(svg.contains(name), "{name}");
        }
    }
}
