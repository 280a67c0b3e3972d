#!/usr/bin/env bash
# `make test`: runs the given make targets in order, stops at the first that fails, and prints
# how long each took (the whole suite is kept under 30 minutes on a 2-core machine).
set -uo pipefail
cd "$(dirname "$0")/.."
declare -a rows=()
start=$SECONDS
summary() {
  echo "== make test: seconds per step (load at the end: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?'))"
  printf '   %s\n' "${rows[@]}"
  echo "   total $((SECONDS - start)) s"
}
for step in "$@"; do
  t0=$SECONDS
  make --no-print-directory "$step"
  rc=$?
  rows+=("$(printf '%-15s %5d s%s' "$step" $((SECONDS - t0)) "$([ $rc -eq 0 ] || echo "  FAILED (exit $rc)")")")
  if [ $rc -ne 0 ]; then
    summary
    exit $rc
  fi
done
summary
