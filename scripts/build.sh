#!/usr/bin/env bash
# Configures and builds Seiche in ./build (Release), with as many jobs as there are cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
