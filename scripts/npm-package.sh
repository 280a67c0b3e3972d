#!/usr/bin/env bash
# Builds the npm package `pads-web` as target/npm/pads-web-<version>.tgz (`npm pack`): the wasm
# module and wasm-bindgen's glue and declarations from `make wasm` (www/pkg/), the entry point
# crates/pads-web/npm/index.js (+ index.d.ts: `Pads.create()`, `init()`), the npm README and a
# package.json whose version is the workspace's (Cargo.toml).
set -euo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"

# The wasm build (make npm-package has just run it: PADS_SKIP_WASM=1).
[ "${PADS_SKIP_WASM:-0}" = 1 ] || bash scripts/build-wasm.sh
ensure_node
version="$(awk -F'"' '/^version = / { print $2; exit }' Cargo.toml)"
stage="$ROOT/target/npm/stage"
rm -rf "$stage"
mkdir -p "$stage"
cp www/pkg/pads_web.js www/pkg/pads_web.d.ts www/pkg/pads_web_bg.wasm www/pkg/pads_web_bg.wasm.d.ts \
  crates/pads-web/npm/index.js crates/pads-web/npm/index.d.ts crates/pads-web/npm/README.md "$stage/"
PADS_VERSION="$version" node -e '
const fs = require("fs");
const files = ["index.js", "index.d.ts", "pads_web.js", "pads_web.d.ts", "pads_web_bg.wasm",
  "pads_web_bg.wasm.d.ts", "README.md"];
const pkg = {
  name: "pads-web",
  version: process.env.PADS_VERSION,
  description: "Spacecraft attitude determination mission design (star availability, covariance, error budgets, trade studies, charts) in WebAssembly, for browsers and Node",
  license: "MIT OR Apache-2.0",
  repository: { type: "git", url: "https://github.com/pads-tool/pads" },
  type: "module",
  main: "./index.js",
  module: "./index.js",
  types: "./index.d.ts",
  exports: {
    ".": { types: "./index.d.ts", default: "./index.js" },
    "./pads_web.js": { types: "./pads_web.d.ts", default: "./pads_web.js" },
    "./pads_web_bg.wasm": "./pads_web_bg.wasm",
    "./package.json": "./package.json",
  },
  files,
  sideEffects: false,
  engines: { node: ">=18" },
  keywords: ["attitude-determination", "star-tracker", "gyro", "kalman", "spacecraft", "wasm"],
};
fs.writeFileSync(process.argv[1] + "/package.json", JSON.stringify(pkg, null, 2) + "\n");
' "$stage"
rm -f "target/npm/pads-web-$version.tgz"
(cd "$stage" && npm pack --silent --pack-destination "$ROOT/target/npm" >/dev/null)
echo "npm-package: target/npm/pads-web-$version.tgz ($(stat -c %s "target/npm/pads-web-$version.tgz") bytes)" >&2
