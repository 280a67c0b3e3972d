#!/usr/bin/env bash
# The wasm-bindgen-test suites of pads-web (crates/pads-web/tests/{web,worker,encoder}.rs) in headless
# Chromium through chromedriver. First writes the native references they compare with: the
# native CLI's availability JSON and charts of each scenario in crates/pads-web/tests/scenarios/.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

ensure_apt chromium chromium-driver
ensure_wasm_toolchain
ensure_wasm_bindgen

ref="$ROOT/target/wasm-native-reference"
mkdir -p "$ref"
# The debug build (test-native has built it): the numbers are the same, the build much shorter.
cargo build -q -p pads-cli
pads="$ROOT/target/debug/pads"
for f in crates/pads-web/tests/scenarios/*.json; do
  name="$(basename "$f" .json)"
  "$pads" availability --scenario "$f" > "$ref/$name.availability.json"
  "$pads" covariance --scenario "$f" > "$ref/$name.covariance.json"
  "$pads" chart sky --scenario "$f" --width 800 --height 450 > "$ref/$name.sky.svg"
  "$pads" chart gaps --scenario "$f" --width 800 --height 450 > "$ref/$name.gaps.svg"
  "$pads" chart attitude --scenario "$f" --width 800 --height 450 > "$ref/$name.attitude.svg"
  "$pads" chart gyro --scenario "$f" --width 800 --height 450 > "$ref/$name.gyro.svg"
done
# The encoder simulator (tests/encoder.rs): the default document and a small custom one.
for doc in default:/dev/null small:crates/pads-web/tests/encoder/small.json; do
  name="${doc%%:*}" f="${doc#*:}"
  "$pads" encoder --config "$f" > "$ref/encoder-$name.json"
  "$pads" chart encoder-histogram --config "$f" --width 800 --height 450 > "$ref/encoder-$name.histogram.svg"
  "$pads" chart encoder-error --config "$f" --width 800 --height 450 > "$ref/encoder-$name.error.svg"
done
# The Monte-Carlo (the CLI's numbers; its chart from the API built natively, examples/native_chart.rs) and a scenario on a
# user catalog.
mc=crates/pads-web/tests/montecarlo/scenario.json
"$pads" montecarlo --scenario "$mc" --runs 50 --seed 3 > "$ref/montecarlo.json"
"$pads" calibration --scenario crates/pads-web/tests/calibration/scenario.json --format json > "$ref/calibration.json"
cargo run -q -p pads-web --example native_chart -- montecarlo "$mc" 800 450 50 3 > "$ref/montecarlo.svg"
cargo run -q -p pads-web --example native_chart -- compare crates/pads-web/tests/scenarios/baseline.json 800 450 \
  > "$ref/compare.svg"
# The interactive charts (Pads.chart / pickChart): every chart's SVG, layout and picks.
cargo run -q -p pads-web --example native_pick -- crates/pads-web/tests/scenarios/baseline.json \
  '{"width": 800, "height": 450, "days": 3, "runs": 10, "seed": 3, "gyro_rate_hz": 2}' \
  > "$ref/charts.json"
"$pads" compare --scenario crates/pads-web/tests/scenarios/baseline.json > "$ref/compare.json"
"$pads" availability --scenario crates/pads-web/tests/user-catalog/scenario.json \
  --catalog-csv crates/pads-web/tests/user-catalog/stars.csv > "$ref/user-catalog.availability.json"

# The availability of each tracker kind (Pads.kindAvailability).
for f in crates/pads-web/tests/kinds/*.json; do
  "$pads" availability --scenario "$f" > "$ref/kind-$(basename "$f" .json).availability.json"
done

# A trade study (tests/trade/study.json): its points and its chart.
study=crates/pads-web/tests/trade/study.json
"$pads" trade --definition "$study" --format json > "$ref/trade.json"
"$pads" chart trade --definition "$study" --metric budget_total_arcsec --width 800 --height 450 > "$ref/trade.svg"

export PADS_NATIVE_REFERENCE_DIR="$ref"
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
export CHROMEDRIVER=/usr/bin/chromedriver
export WASM_BINDGEN_TEST_TIMEOUT=120
# The page's optimisation without its LTO (profile wasm-test, Cargo.toml); the three browser
# suites only (the library's unit tests are native).
"${WASM_CARGO[@]}" test --profile wasm-test -p pads-web --target "$WASM_TARGET" \
  --target-dir "$WASM_TARGET_DIR" "${WASM_BUILD_STD[@]}" --test web --test worker --test encoder
