//! Native references of the wasm charts that `pads chart` does not draw (scripts/test-wasm.sh):
//! prints the SVG the API draws, e.g.
//! `cargo run -p pads-web --example native_chart -- compare scenario.json 800 450` or
//! `cargo run -p pads-web --example native_chart -- montecarlo scenario.json 800 450 50 3`.

use pads_web::api::Pads;

fn fail(message: &str) -> ! {
    eprintln!("{message}");
    eprintln!("usage: native_chart compare|montecarlo SCENARIO.json WIDTH HEIGHT [RUNS SEED]");
    std::process::exit(2)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |i: usize| -> f64 {
        let s = args.get(i).unwrap_or_else(|| fail("missing argument"));
        s.parse()
            .unwrap_or_else(|_| fail(&format!("not a number: {s}")))
    };
    let (kind, path) = match args.as_slice() {
        [kind, path, ..] => (kind.as_str(), path),
        _ => fail("missing arguments"),
    };
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| fail(&format!("{path}: {e}")));
    let pads = Pads::new();
    let (width, height) = (number(2), number(3));
    let svg = match kind {
        "compare" => pads.compare_chart_svg(&text, width, height),
        "montecarlo" => pads.montecarlo_chart_svg(&text, number(4), number(5), width, height),
        other => fail(&format!("unknown chart {other}")),
    };
    match svg {
        Ok(svg) => println!("{svg}"),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
