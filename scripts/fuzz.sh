#!/usr/bin/env bash
# Bounded fuzzing of the input parsers and analyses (cargo-fuzz / libFuzzer, nightly toolchain).
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 30, as `make test`)
# Without a sanitizer (`-s none`): the code under test is safe Rust, so AddressSanitizer finds
# nothing libFuzzer's panic and timeout detection does not; the build is shorter and each
# second runs about twice the inputs.
# Installs cargo-fuzz if missing. Prints the executions run per target; a crash fails the run
# and leaves the input in fuzz/artifacts/<target>/: fix it, add a regression test, and keep the
# input in fuzz/regressions/<target>/ (replayed by every run).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
CARGO_FUZZ_VERSION=0.13.2
if ! rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
  echo "fuzz: the rustup nightly toolchain is required (rustup toolchain install nightly)" >&2
  exit 1
fi
if ! cargo fuzz --version 2>/dev/null | grep -q "$CARGO_FUZZ_VERSION"; then
  cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION"
fi
cd fuzz
cargo +nightly fuzz build -O -s none
for target in scenario_json catalog_csv; do
  mkdir -p "corpus/$target"
  log=$(mktemp)
  extra=()
  [ -d "regressions/$target" ] && extra=("regressions/$target")
  if ! cargo +nightly fuzz run -O -s none "$target" "corpus/$target" "seeds/$target" "${extra[@]}" -- \
      -max_total_time="$seconds" -print_final_stats=1 >"$log" 2>&1; then
    tail -40 "$log" >&2
    echo "fuzz: $target found a crash (see fuzz/artifacts/$target/)" >&2
    exit 1
  fi
  runs=$(grep -Eo 'Done [0-9]+ runs' "$log" | grep -Eo '[0-9]+' || echo "?")
  echo "fuzz: $target: $runs executions in ${seconds}s, no crash"
  rm -f "$log"
done
