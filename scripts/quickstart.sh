#!/usr/bin/env bash
# Quick start: install the dependencies, build, and run the main scene (the coupled rig with
# the fluid, compared with the solid filler) to its safety assessment, then filter and plot.
# A scene whose load cells are the Craig–Bampton superelement (`Load cells/Model =
# superelement`, the main scenes' default) gets it from the load-cell reduction scene first:
# built once from the FE model (about 1 minute on an idle 2-core machine), then reused while its inputs
# (mesh, material, modes) are unchanged (input hash).
# Results land in results/<scene>/ (report.md, summary.json, CSV, VTU/PVD, PNG).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
scene=${1:-prm/platform_fluid.prm}
if grep -Eq '^ *set Model *= *superelement' "$scene"; then
  build/seiche prm/loadcell_reduction.prm --overwrite
fi
build/seiche "$scene" --overwrite
if [ "$scene" = prm/platform_fluid.prm ]; then
  /usr/bin/python3 postprocess/plot_rig.py results/platform_fluid
fi
