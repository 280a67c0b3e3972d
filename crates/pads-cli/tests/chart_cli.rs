//! `pads chart`: the SVG printed is the chart library's for the same scenario and view (the page
//! calls the same functions, so the page and the CLI draw the same bytes); without `--height`
//! the size is `size_for_width`; every chart draws at the narrowest width, 320 px; `--x-range`
//! zooms the time-axis charts; bad sizes and ranges exit with status 2 and the field named.

use pads_charts::{ChartKind, ChartView, size_for_width};
use pads_core::Scenario;
use pads_core::availability;
use pads_core::catalog::Catalog;
use pads_core::covariance::{self, Schedule};
mod common;
use common::pads;

/// The report's App. B.2 case on its own star list (fast in a debug build).
const SCENARIO: &str = r#"{"fidelity": "seed1974"}"#;

fn svg_of(args: &[&str]) -> String {
    let out = pads(args, SCENARIO);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// `celestial` at a phone width is the library's celestial map at `size_for_width`.
#[test]
fn celestial_is_the_library_chart() {
    let s = Scenario::from_json(SCENARIO).unwrap().resolve().unwrap();
    let prepared = Catalog::seed1974().prepare(s.epoch.as_ref());
    let input = s.availability_input();
    let a = availability::compute(&input, &prepared);
    let size = size_for_width(ChartKind::Celestial, 390.0).unwrap();
    let expected = pads_charts::celestial::CelestialChart::new(&input, &prepared, &a, size)
        .svg()
        .unwrap();
    assert_eq!(
        svg_of(&["chart", "celestial", "--width", "390"]),
        format!("{expected}\n")
    );
}

/// Every chart at 320 px: an SVG of that width and the derived height.
#[test]
fn every_chart_draws_at_320_px() {
    for (kind, name) in [
        (ChartKind::Sky, "sky"),
        (ChartKind::Celestial, "celestial"),
        (ChartKind::Gaps, "gaps"),
        (ChartKind::Attitude, "attitude"),
        (ChartKind::Gyro, "gyro"),
        (ChartKind::Sweep, "sweep"),
        (ChartKind::MountMap, "mount-map"),
    ] {
        let svg = svg_of(&["chart", name, "--width", "320", "--days", "3"]);
        let size = size_for_width(kind, 320.0).unwrap();
        let head = format!(r#"width="320" height="{}""#, size.height_px);
        assert!(
            svg.starts_with("<svg") && svg.contains(&head),
            "{name}: {}",
            &svg[..120]
        );
    }
    for name in ["encoder-histogram", "encoder-error"] {
        let out = pads(
            &["chart", name, "--width", "320"],
            r#"{"readings": 1000, "phase_sweep_points": 3, "readings_per_phase": 200,
                "static_errors": {"curve_points": 101}}"#,
        );
        assert!(out.status.success(), "{name}");
        assert!(String::from_utf8_lossy(&out.stdout).contains(r#"width="320""#));
    }
}

/// `--x-range 6 12` on the attitude chart is the library's chart of that view (hours).
#[test]
fn x_range_zooms_the_attitude_chart() {
    let s = Scenario::from_json(SCENARIO).unwrap().resolve().unwrap();
    let prepared = Catalog::seed1974().prepare(s.epoch.as_ref());
    let a = availability::compute(&s.availability_input(), &prepared);
    let c = covariance::run(&s.covariance_config(), &Schedule::from_availability(&a)).unwrap();
    let size = size_for_width(ChartKind::Attitude, 800.0).unwrap();
    let view = ChartView::with_x_range(size, 6.0, 12.0).unwrap();
    let expected = pads_charts::attitude::covariance_chart(
        &c,
        Some(s.budget.goal_arcsec),
        Some(s.filter.settle_s),
        view,
    )
    .unwrap()
    .svg()
    .unwrap();
    assert_eq!(
        svg_of(&["chart", "attitude", "--x-range", "6", "12"]),
        format!("{expected}\n")
    );
    // Zoomed gaps and sweep draw too.
    svg_of(&["chart", "gaps", "--x-range", "-10", "90"]);
    svg_of(&["chart", "sweep", "--days", "5", "--x-range", "1", "3"]);
}

/// Too narrow, a decreasing range, a range on a chart without a time axis: exit 2, field named.
#[test]
fn bad_views_are_refused_with_the_field() {
    for (args, field) in [
        (&["chart", "sky", "--width", "319"][..], "chart.width_px"),
        (
            &["chart", "gyro", "--width", "800", "--height", "100"][..],
            "chart.height_px",
        ),
        (
            &["chart", "attitude", "--x-range", "5", "2"][..],
            "view.x_max",
        ),
        (
            &["chart", "gaps", "--x-range", "nan", "2"][..],
            "view.x_min",
        ),
        (
            &["chart", "sky", "--x-range", "0", "90"][..],
            "view.x_range",
        ),
    ] {
        let out = pads(args, SCENARIO);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(field), "{args:?}: {err}");
    }
}

/// The attitude chart is drawn from the run `pads covariance` prints, for every tracker kind: a
/// fixed-heads scenario charts the heads' schedule, not the single gimbal's (a past bug).
#[test]
fn the_attitude_chart_is_the_covariance_command_run() {
    let doc = r#"{"catalog": "seed1974", "tracker": {"kind": "fixed_head"}}"#;
    let out = pads(&["covariance"], doc);
    let c = common::json(&out);
    let m = &c["performance"]["mean_sigma_arcsec"];
    let out = pads(&["chart", "attitude"], doc);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = String::from_utf8(out.stdout).unwrap();
    let title = format!(
        "roll {:.2}″, pitch {:.2}″, yaw {:.2}″",
        m[0].as_f64().unwrap(),
        m[1].as_f64().unwrap(),
        m[2].as_f64().unwrap()
    );
    assert!(svg.contains(&title), "{title} not in the chart's title");
}

/// `mount-map` is the library's mounting map of the scenario's first head's settings, the
/// scenario's heads drawn on it, with the grid options of `pads mount-map`.
#[test]
fn mount_map_is_the_library_chart() {
    use pads_core::mounting::{MapArgs, mount_map};
    let s = Scenario::from_json(SCENARIO).unwrap().resolve().unwrap();
    let prepared = Catalog::seed1974().prepare(s.epoch.as_ref());
    let args = MapArgs {
        resolution_deg: 12.0,
        ..Default::default()
    };
    let inputs = pads_core::analysis::mounting::mount_inputs(&s, &args);
    let map = mount_map(&inputs, &prepared, &args.directions(), &mut |_, _| true).unwrap();
    let heads: Vec<[f64; 3]> = s
        .tracker_kinds
        .heads
        .iter()
        .map(|h| h.boresight_body)
        .collect();
    let size = size_for_width(ChartKind::MountMap, 500.0).unwrap();
    let expected = pads_charts::mount::mount_map_svg(&map, &heads, size).unwrap();
    assert_eq!(
        svg_of(&[
            "chart",
            "mount-map",
            "--width",
            "500",
            "--resolution-deg",
            "12"
        ]),
        format!("{expected}\n")
    );
}
