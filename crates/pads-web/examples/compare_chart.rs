//! Native reference of the wasm tracker-comparison chart (scripts/test-wasm.sh): prints the SVG
//! the API draws for a scenario file, width and height, e.g.
//! `cargo run -p pads-web --example compare_chart -- scenario.json 800 450`.

use pads_web::api::Engine;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: compare_chart SCENARIO.json WIDTH HEIGHT";
    let [path, width, height] = args.as_slice() else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let number = |s: &String| -> f64 {
        s.parse().unwrap_or_else(|_| {
            eprintln!("not a number: {s}\n{usage}");
            std::process::exit(2)
        })
    };
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| {
        eprintln!("{path}: {e}");
        std::process::exit(1)
    });
    match Engine::new().compare_chart_svg(&text, number(width), number(height)) {
        Ok(svg) => println!("{svg}"),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
