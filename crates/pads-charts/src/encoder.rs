//! The gimbal encoder readout (report §2.2): the histograms of repeated readings at one angle
//! for each hardware configuration, overlaid (report Fig. 2-4), and the coarse channel's
//! error-vs-angle curves (report Figs. 2-2 and 2-3).
//!
//! The charts draw what the core's [`EncoderResult`] holds: the histograms' bin centres (offset
//! from the exact phase, counts) and fractions, the static curves' samples (gimbal angle, deg;
//! coarse error, deg). Histograms are drawn as outlines (steps one count wide), so five overlaid
//! distributions stay readable; the legend is a column at the top right.

use crate::backend::{text_height_px, text_width_px};
use crate::plot::{
    Area, BLUE, CAPTION_SIZE, DrawResult, FONT, GREEN, INK, LABEL_SIZE, ORANGE, PURPLE, VERMILLION,
    fmt_num, legend, render,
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
    histogram_svg(&series, &title, size)
}

/// The error-vs-angle chart of an encoder run: the coarse channel's error over the travel in
/// each hardware state, labelled with its peak-to-peak.
pub fn encoder_error_curve_svg(r: &EncoderResult, size: ChartSize) -> Result<String, ChartError> {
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
    error_curve_svg(
        &curves,
        "Coarse-channel error vs gimbal angle (as found: report Fig. 2-2; capacitor fixed: Fig. 2-3)",
        size,
    )
}

/// Overlaid histograms (outlines), fraction of readings in % against the offset from the exact
/// phase in counts.
pub fn histogram_svg(
    series: &[HistogramSeries<'_>],
    title: &str,
    size: ChartSize,
) -> Result<String, ChartError> {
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
    render(size, |root| {
        let root = root.titled(title, (FONT, CAPTION_SIZE))?;
        let mut chart = ChartBuilder::on(&root)
            .margin(10)
            .margin_right(20)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(x_lo..x_hi, 0.0..y_hi)?;
        chart
            .configure_mesh()
            .x_desc("reading − exact phase, counts (1 count = 1 LSB)")
            .y_desc("readings, %")
            .x_labels(12)
            .y_labels(6)
            .label_style((FONT, LABEL_SIZE))
            .x_label_formatter(&|v| fmt_num(*v, 0))
            .y_label_formatter(&|v| fmt_num(*v, if y_hi < 5.0 { 1 } else { 0 }))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (s, colour) in series.iter().zip(COLOURS.iter().cycle()) {
            chart.draw_series(LineSeries::new(steps(s.bins), colour.stroke_width(2)))?;
        }
        // The plotting area's top-right corner: the root's width less the right margin, the top
        // margin (the builder's margins above).
        let (w, _) = root.dim_in_pixel();
        let entries: Vec<(&str, RGBColor)> = series
            .iter()
            .zip(COLOURS.iter().cycle())
            .map(|(s, c)| (s.label, *c))
            .collect();
        legend_column(&root, w as i32 - 28, 16, &entries)
    })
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

/// A legend of lines in a column, its top-right corner at `(right_px, top_px)` of `area`, on a
/// white box so that it stays readable over the curves.
fn legend_column(
    area: &Area<'_>,
    right_px: i32,
    top_px: i32,
    entries: &[(&str, RGBColor)],
) -> DrawResult {
    const SWATCH: i32 = 18;
    const GAP: i32 = 6;
    const PAD: i32 = 6;
    let h = text_height_px(LABEL_SIZE) as i32;
    let line = h + 4;
    // The fixed metrics are a typical face's; leave 15 % for a wider one.
    let width = entries
        .iter()
        .map(|(l, _)| text_width_px(l, LABEL_SIZE) as i32 * 115 / 100)
        .max()
        .unwrap_or(0)
        + SWATCH
        + GAP;
    let left = right_px - width - 2 * PAD;
    let bottom = top_px + line * entries.len() as i32 + 2 * PAD - 4;
    area.draw(&Rectangle::new(
        [(left, top_px), (right_px, bottom)],
        WHITE.mix(0.85).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(left, top_px), (right_px, bottom)],
        RGBColor(200, 200, 200).stroke_width(1),
    ))?;
    let style = (FONT, LABEL_SIZE).into_font().color(&INK);
    for (i, (label, colour)) in entries.iter().enumerate() {
        let y = top_px + PAD + line * i as i32;
        let x = left + PAD;
        area.draw(&PathElement::new(
            vec![(x, y + h / 2), (x + SWATCH, y + h / 2)],
            colour.stroke_width(2),
        ))?;
        area.draw(&Text::new(
            label.to_string(),
            (x + SWATCH + GAP, y),
            style.clone().pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Top,
            )),
        ))?;
    }
    Ok(())
}

/// Error-vs-angle curves, error in deg against gimbal angle in deg.
pub fn error_curve_svg(
    curves: &[ErrorCurve<'_>],
    title: &str,
    size: ChartSize,
) -> Result<String, ChartError> {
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
    // Room above the curves for the legend row.
    let (y0, y1) = (y0 - pad, y1 + 2.0 * pad);
    render(size, |root| {
        let root = root.titled(title, (FONT, CAPTION_SIZE))?;
        let (w, _) = root.dim_in_pixel();
        let mut chart = ChartBuilder::on(&root)
            .margin(10)
            .margin_top(28)
            .margin_right(20)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let decimals = if y1 - y0 < 0.5 { 2 } else { 1 };
        chart
            .configure_mesh()
            .x_desc("gimbal angle, deg")
            .y_desc("coarse error, deg")
            .x_labels(10)
            .y_labels(8)
            .label_style((FONT, LABEL_SIZE))
            .x_label_formatter(&|v| fmt_num(*v, 0))
            .y_label_formatter(&|v| fmt_num(*v, decimals))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()?;
        for (c, colour) in curves.iter().zip(COLOURS.iter().cycle()) {
            chart.draw_series(LineSeries::new(
                c.gimbal_deg
                    .iter()
                    .copied()
                    .zip(c.error_deg.iter().copied()),
                colour.stroke_width(2),
            ))?;
        }
        let entries: Vec<(String, crate::plot::Mark)> = curves
            .iter()
            .zip(COLOURS.iter().cycle())
            .map(|(c, col)| (c.label.to_string(), crate::plot::Mark::Line(*col)))
            .collect();
        legend(&root, w as i32 - 60, 4, &entries)
    })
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
