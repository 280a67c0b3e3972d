#!/usr/bin/env bash
# Builds crates/pads-web for wasm32 and writes the page's module into www/pkg/ (git-ignored):
# cargo (the wasm profile: release, for size) → [wasm-opt -Oz, with WASM_OPT=1] → wasm-bindgen --target web.
# Installs what is missing (see toolchain.sh). Prints the sizes.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

ensure_wasm_toolchain
ensure_wasm_bindgen

"${WASM_CARGO[@]}" build --profile wasm -p pads-web --target "$WASM_TARGET" \
  --target-dir "$WASM_TARGET_DIR" "${WASM_BUILD_STD[@]}"
wasm="$WASM_TARGET_DIR/$WASM_TARGET/wasm/pads_web.wasm"

# Optional size optimisation (WASM_OPT=1): wasm-opt on cargo's module, *before* wasm-bindgen.
# After wasm-bindgen, Debian's binaryen 108 retypes wasm-bindgen's externref table and the module
# then fails to instantiate ("Table.set(): Argument 1 is invalid"). It saves little here: most of
# the module is the embedded, already compressed star catalog (see BENCHMARKS.md).
if [ "${WASM_OPT:-0}" = 1 ]; then
  ensure_apt binaryen
  mkdir -p "$WASM_TARGET_DIR/opt"
  wasm-opt -Oz --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue \
    "$wasm" -o "$WASM_TARGET_DIR/opt/pads_web.wasm"
  wasm="$WASM_TARGET_DIR/opt/pads_web.wasm"
fi

rm -rf www/pkg
wasm-bindgen --target web --remove-name-section --remove-producers-section --out-dir www/pkg "$wasm"

# The module precompressed at brotli's highest quality (a minute; scripts/serve.py sends it):
# 6 % smaller than the quality a server can afford per request.
ensure_brotli
if python3 -c 'import brotli' 2>/dev/null; then
  python3 -c 'import brotli, sys; d = open(sys.argv[1], "rb").read(); open(sys.argv[1] + ".br", "wb").write(brotli.compress(d, quality=11))' \
    www/pkg/pads_web_bg.wasm
fi

raw=$(stat -c %s www/pkg/pads_web_bg.wasm)
gz=$(gzip -9 -c www/pkg/pads_web_bg.wasm | wc -c)
jsgz=$(cat www/pkg/pads_web.js www/*.js www/*.html www/*.css 2>/dev/null | gzip -9 | wc -c)
echo "www/pkg/pads_web_bg.wasm: $raw bytes, $gz gzip -9; page JS/HTML/CSS: $jsgz gzip -9" >&2
