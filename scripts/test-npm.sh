#!/usr/bin/env bash
# The npm package end to end (tests/e2e/npm-package.test.mjs): installs the tarball of
# `make npm-package` offline into an empty project, compiles a TypeScript consumer with
# tsc --strict, runs it in Node and in Chromium (import map), and compares with the CLI.
# Expects target/npm/pads-web-<version>.tgz (`make npm-package`).
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

ensure_apt chromium
ensure_node
cargo build -q -p pads-cli
for d in tests/typecheck tests/e2e; do
  (cd "$d"
   for dep in typescript playwright-core; do
     want=$(node -p "require('./package.json').devDependencies['$dep'] || ''")
     [ -n "$want" ] || continue
     have=$(node -p "try { require('./node_modules/$dep/package.json').version } catch { '' }")
     [ "$have" = "$want" ] || npm ci --no-audit --no-fund
   done)
done
PADS_BIN="$ROOT/target/debug/pads" node --test --test-concurrency=1 tests/e2e/npm-package.test.mjs
