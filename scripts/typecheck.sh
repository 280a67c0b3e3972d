#!/usr/bin/env bash
# Type-checks the page's ES modules: www/*.js are `// @ts-check` with JSDoc types taken from the
# wasm declarations (www/pkg/pads_web.d.ts, which includes crates/pads-web/src/pads.d.ts), so
# tsc --noEmit (the pinned npm typescript of tests/typecheck) checks every call into the engine
# and every result field the page reads. Expects www/pkg/ (`make wasm`).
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
