#!/usr/bin/env bash
# Builds Seiche and runs the default test suite (everything not labelled `validation` or
# `stress`). Extra arguments go to ctest, e.g. `scripts/test.sh -L validation`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
if [ $# -eq 0 ]; then
  set -- -LE "validation|stress"
fi
# ctest runs tests side by side: OpenMP threads that sleep when idle (instead of spinning)
# keep two SPH tests from starving each other on a 2-core machine.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
