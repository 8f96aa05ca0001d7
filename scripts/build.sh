#!/usr/bin/env bash
# Configures and builds Tide into build/ (Release). Usage: scripts/build.sh [--tests] [cmake args]
# Without --tests the test suite is not built (it needs scripts/install-deps.sh --test).
set -euo pipefail
cd "$(dirname "$0")/.."
testing=OFF
if [[ "${1:-}" == "--tests" ]]; then
  testing=ON
  shift
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=$testing "$@"
cmake --build build -j "$(nproc)"
