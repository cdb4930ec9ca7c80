#!/usr/bin/env bash
# Builds Seiche and runs the default test suite (everything not labelled `validation` or
# `stress`). Extra arguments go to ctest, e.g. `scripts/test.sh -L validation`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
if [ $# -eq 0 ]; then
  set -- -LE "validation|stress"
fi
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
