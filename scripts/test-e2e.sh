#!/usr/bin/env bash
# The page end to end (tests/e2e): installs Chromium and the pinned playwright-core if missing,
# and runs the node test against scripts/serve.py. Expects www/pkg/ (`make wasm`).
# Screenshots and timings: target/e2e/.
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

ensure_apt chromium
ensure_brotli
ensure_node
cargo build -q -p pads-cli
cd tests/e2e
# playwright-core (no browser download: it never fetches one) and axe-core; exact versions from the lock.
want=$(node -p "Object.entries(require('./package.json').devDependencies).map(([k, v]) => k + '@' + v).join(' ')")
have=$(node -p "Object.keys(require('./package.json').devDependencies).map((k) => { try { return k + '@' + require('./node_modules/' + k + '/package.json').version } catch { return '' } }).join(' ')")
[ "$have" = "$want" ] || npm ci --no-audit --no-fund
npm test
