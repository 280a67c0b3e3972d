//! A trade study: gimbal freedom × gyro grade for the report's baseline — every point's
//! attitude accuracy and budget verdict (as `pads trade --vary …`), on one thread here (the
//! `parallel` feature runs `pads trade --jobs N` on every core).
//!
//! `cargo run --release -p pads-core --example trade_grid`

use pads_core::analysis::trade::{PointOutcome, TradeRange};
use pads_core::prelude::*;
use pads_core::scenario::trade::{TradeDefinition, TradeValue};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let definition = TradeDefinition::from_json(
        r#"{"scenario": {},
            "vary": [{"path": "tracker.gimbal_freedom_deg", "values": "20:90:10"},
                     {"path": "gyro.preset", "values": ["report_case1", "astrix200", "stim300"]}],
            "metrics": ["rss_mean_sigma_arcsec", "budget_total_arcsec", "pass"]}"#,
    )?;
    let engine = Engine::new();
    let points = engine.trade_plan(&definition)?.points;
    let chunk = engine.trade(
        &definition,
        &TradeRange::Span {
            start: 0,
            count: points,
        },
        &mut |_, _| true,
    )?;
    println!(
        "{:>8}  {:<14} {:>10}  {:>7}  verdict",
        "gimbal", "gyro", "RSS σ″", "pitch″"
    );
    for p in &chunk.points {
        let gimbal = p.values[0].number().unwrap_or(f64::NAN);
        let gyro = match &p.values[1] {
            TradeValue::Name(n) => n.clone(),
            TradeValue::Number(x) => x.to_string(),
        };
        match &p.outcome {
            PointOutcome::Metrics(m) => println!(
                "{:>7}°  {gyro:<14} {:>10.2}  {:>7.2}  {}",
                format!("±{gimbal}"),
                m.rss_mean_sigma_arcsec.unwrap_or(f64::NAN),
                m.budget_total_arcsec.map_or(f64::NAN, |b| b[1]),
                if m.pass == Some(true) { "pass" } else { "fail" }
            ),
            PointOutcome::Error(e) => println!("±{gimbal}°  {gyro:<14} error: {e:?}"),
        }
    }
    println!(
        "{} points, {} star schedules computed",
        chunk.points.len(),
        chunk.schedules_computed
    );
    Ok(())
}
