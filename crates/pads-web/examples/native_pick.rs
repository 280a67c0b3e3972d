//! Native references of the interactive charts (scripts/test-wasm.sh): for a scenario and a
//! view, prints `{name: {svg, layout, picks}}` for every chart of `Pads::chart`, the picks at
//! 3 × 3 points of each panel (`pads_web::charts::pick_points`), e.g.
//! `cargo run -p pads-web --example native_pick -- scenario.json '{"width": 800, "height": 450}'`.

use pads_web::api::Pads;
use pads_web::charts::{CHART_NAMES, pick_points, plot_rects};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [path, view] = args.as_slice() else {
        eprintln!("usage: native_pick SCENARIO.json VIEW-JSON");
        std::process::exit(2)
    };
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        eprintln!("{path}: {e}");
        std::process::exit(2)
    });
    let pads = Pads::new();
    let mut out = serde_json::Map::new();
    for name in CHART_NAMES {
        let result = pads.chart(name, &text, view).and_then(|d| {
            let picks = pick_points(&plot_rects(&d.layout))
                .into_iter()
                .map(|(x, y)| pads.pick_chart(name, &text, view, x, y))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(serde_json::json!({"svg": d.svg, "layout": d.layout, "picks": picks}))
        });
        match result {
            Ok(v) => {
                out.insert(name.to_string(), v);
            }
            Err(e) => {
                eprintln!("{name}: {e}");
                std::process::exit(1)
            }
        }
    }
    println!("{}", serde_json::Value::Object(out));
}
