#!/usr/bin/env bash
# Type-checks the page's ES modules: www/*.js are `// @ts-check` with JSDoc types taken from the
# wasm declarations (www/pkg/pads_web.d.ts, which includes crates/pads-web/src/pads.d.ts), so
# tsc --noEmit (the pinned npm typescript of tests/typecheck) checks every call into the engine
# and every result field the page reads. Then the declarations themselves (generated from the
# Rust types, crates/pads-web/src/dts.rs) against real results: the example dts_samples prints
# the API's results as constants typed with them, checked with --strict and
# exactOptionalPropertyTypes (tests/typecheck/tsconfig.samples.json). Expects www/pkg/ (`make wasm`).
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

[ -f www/pkg/pads_web.d.ts ] || { echo "typecheck: www/pkg/ is missing: run \`make wasm\` first" >&2; exit 1; }
ensure_node
cd tests/typecheck
want=$(node -p "require('./package.json').devDependencies.typescript")
have=$(node -p "try { require('./node_modules/typescript/package.json').version } catch { '' }")
[ "$have" = "$want" ] || npm ci --no-audit --no-fund
npx --no-install tsc --noEmit -p tsconfig.json
echo "typecheck: www/*.js OK (typescript $want)" >&2
mkdir -p "$ROOT/target/typecheck"
(cd "$ROOT" && cargo run -q -p pads-web --example dts_samples) > "$ROOT/target/typecheck/samples.ts"
npx --no-install tsc --noEmit -p tsconfig.samples.json
echo "typecheck: $(grep -c '^const' "$ROOT/target/typecheck/samples.ts") API results match their generated declarations" >&2
