//! Tracker kinds compared on one scenario (`pads_core::compare`): the time-averaged attitude σ
//! per axis of each kind as grouped bars, the budget goal as a dashed line, and each kind's
//! measurements per orbit and largest gap under its group.

use crate::plot::{
    Area, BLUE, CAPTION_SIZE, DrawResult, FONT, GREEN, INK, LABEL_SIZE, Mark, ORANGE, VERMILLION,
    fmt_num, legend, render,
};
use crate::{ChartError, ChartSize};
use pads_core::analysis::compare::CompareResult;
use pads_core::error::ScenarioError;
use pads_core::tracker::kinds::TrackerKind;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

const AXES: [(&str, RGBColor); 3] = [("roll", BLUE), ("pitch", GREEN), ("yaw", ORANGE)];

/// The label of a tracker kind.
pub fn kind_label(kind: TrackerKind) -> &'static str {
    match kind {
        TrackerKind::SingleGimbal => "single-axis gimbal",
        TrackerKind::TwoAxis => "two-axis gimbal",
        TrackerKind::FixedHead => "fixed heads",
    }
}

/// The comparison chart of a result with at least one kind.
pub fn compare_chart_svg(r: &CompareResult, size: ChartSize) -> Result<String, ChartError> {
    if r.kinds.is_empty()
        || !r.goal_arcsec.is_finite()
        || r.kinds.iter().any(|k| {
            k.mean_sigma_arcsec
                .iter()
                .any(|v| !v.is_finite() || *v < 0.0)
        })
    {
        return Err(ChartError::Data(ScenarioError::new(
            "kinds",
            format!("{} kinds", r.kinds.len()),
            "at least 1 kind with finite, non-negative σ",
            "nothing to chart",
        )));
    }
    render(size, |root| draw(root, r))
}

fn draw(root: &Area<'_>, r: &CompareResult) -> DrawResult {
    let n = r.kinds.len() as f64;
    let top = r
        .kinds
        .iter()
        .flat_map(|k| k.mean_sigma_arcsec)
        .fold(r.goal_arcsec, f64::max)
        .max(1e-6)
        * 1.2;
    let mut c = ChartBuilder::on(root)
        .margin(10)
        .margin_top(30)
        .caption(
            format!(
                "Tracker kinds on this scenario — mean attitude 1σ after settling, goal {}″",
                fmt_num(r.goal_arcsec, 2)
            ),
            (FONT, CAPTION_SIZE),
        )
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(0f64..n, 0f64..top)?;
    c.configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .y_desc("mean 1σ, arcsec")
        .y_labels(6)
        .label_style((FONT, LABEL_SIZE))
        .y_label_formatter(&|v| fmt_num(*v, if *v < 1.0 { 2 } else { 1 }))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    let width = 0.8 / 3.0;
    for (i, k) in r.kinds.iter().enumerate() {
        for (a, (_, colour)) in AXES.iter().enumerate() {
            let x0 = i as f64 + 0.1 + a as f64 * width;
            c.draw_series(std::iter::once(Rectangle::new(
                [(x0, 0.0), (x0 + width * 0.9, k.mean_sigma_arcsec[a])],
                colour.filled(),
            )))?;
        }
        let style = (FONT, LABEL_SIZE)
            .into_font()
            .color(&INK)
            .pos(Pos::new(HPos::Center, VPos::Top));
        let (px, py) = c.backend_coord(&(i as f64 + 0.5, 0.0));
        root.draw(&Text::new(
            kind_label(k.kind).to_string(),
            (px, py + 6),
            style.clone(),
        ))?;
        root.draw(&Text::new(
            format!(
                "{} per orbit, gap ≤ {}°",
                k.sightings_per_orbit,
                fmt_num(k.max_gap_deg, 1)
            ),
            (px, py + 24),
            style,
        ))?;
    }
    let segments = 60;
    c.draw_series((0..segments).step_by(2).map(|s| {
        let a = n * s as f64 / segments as f64;
        let b = n * (s + 1) as f64 / segments as f64;
        PathElement::new(
            vec![(a, r.goal_arcsec), (b, r.goal_arcsec)],
            VERMILLION.stroke_width(2),
        )
    }))?;
    let (w, _) = root.dim_in_pixel();
    let mut entries: Vec<(String, Mark)> = AXES
        .iter()
        .map(|(name, colour)| (name.to_string(), Mark::Region(*colour, 1.0)))
        .collect();
    entries.push(("goal".into(), Mark::Dashed(VERMILLION)));
    legend(root, w as i32 - 22, 36, &entries)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::analysis::compare::KindSummary;

    fn kind(kind: TrackerKind, sigma: [f64; 3]) -> KindSummary {
        KindSummary {
            kind,
            sightings_per_orbit: 104,
            max_gap_deg: 12.5,
            max_gap_s: 3000.0,
            mean_sigma_arcsec: sigma,
            rms_sigma_arcsec: sigma,
            max_pre_sigma_after_settle_arcsec: sigma,
            final_bias_sigma_deg_per_h: [0.001; 3],
            budget_total_arcsec: sigma,
            meets_goal: [true; 3],
            dense: None,
            rss_mean_sigma_arcsec: sigma.iter().map(|x| x * x).sum::<f64>().sqrt(),
            hardware: pads_core::hardware::totals(&[], 0),
            on_mass_frontier: true,
            on_power_frontier: true,
            notes: vec![],
        }
    }

    /// Three kinds: one bar per kind and axis (nine filled rectangles of the axis colours, plus
    /// the three legend swatches), each kind's label and figures, the goal in the caption; no
    /// kind is refused with the field name.
    #[test]
    fn draws_a_bar_per_kind_and_axis() {
        let r = CompareResult {
            kinds: vec![
                kind(TrackerKind::SingleGimbal, [2.0, 3.0, 2.5]),
                kind(TrackerKind::TwoAxis, [1.5, 1.6, 1.7]),
                kind(TrackerKind::FixedHead, [0.8, 0.9, 1.0]),
            ],
            goal_arcsec: 3.6,
            notes: vec![],
        };
        let size = ChartSize::new(900.0, 450.0).unwrap();
        let svg = compare_chart_svg(&r, size).unwrap();
        assert!(svg.contains("goal 3.60″"), "{svg}");
        for label in ["single-axis gimbal", "two-axis gimbal", "fixed heads"] {
            assert!(svg.contains(label), "{label}");
        }
        assert_eq!(svg.matches("104 per orbit, gap ≤ 12.5°").count(), 3);
        for colour in ["#0072B2", "#009E73", "#E69F00"] {
            let bars = svg.matches(&format!(r#"fill="{colour}""#)).count();
            assert_eq!(bars, 4, "{colour}: three bars and a legend swatch");
        }
        let empty = CompareResult { kinds: vec![], ..r };
        let e = compare_chart_svg(&empty, size).unwrap_err();
        assert_eq!(e.field_error().unwrap().field, "kinds");
    }
}
