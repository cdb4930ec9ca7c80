#!/usr/bin/env bash
# Quick start: install the dependencies, build, and run the main scene to its report.
# Results land in results/<scene>/ (report.md, summary.json, CSV, VTU/PVD).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
scene=${1:-prm/loadcell_static.prm}
build/seiche "$scene" --overwrite
