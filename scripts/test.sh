#!/usr/bin/env bash
# Everything a fresh Debian 12 machine needs to run Tide's test suite: install the packages,
# build, run every test through CTest. Exits non-zero if any step or test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --test
scripts/build.sh --tests
cd build
ctest --output-on-failure -j "$(nproc)"
