#!/usr/bin/env bash
# The pads-core crate as a crate user gets it: `cargo package --list` has the library, the
# embedded data and the examples, and nothing from outside the crate or the test fixtures.
set -euo pipefail
cd "$(dirname "$0")/.."
list=$(cargo package -p pads-core --list --allow-dirty 2>/dev/null)
for f in src/lib.rs data/hipparcos8.bin data/seed1974.csv data/b2-rows.json README.md \
  examples/availability.rs examples/covariance_budget.rs examples/trade_grid.rs examples/simulation.rs; do
  grep -qx "$f" <<<"$list" || { echo "package-check: $f missing from the pads-core package" >&2; exit 1; }
done
if grep -q '^tests/' <<<"$list"; then
  echo "package-check: the integration tests (and their fixtures) are in the package" >&2; exit 1
fi
echo "package-check: pads-core packages $(wc -l <<<"$list") files (library, data, examples, benches)"
