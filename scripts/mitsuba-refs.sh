#!/usr/bin/env bash
# Regenerates the references of Mitsuba's render test (tests/mitsuba/refs/, committed) with
# Mitsuba 3 from PyPI in a virtual environment (.venv, made on first use, the one `tide bench peers` uses; its LLVM
# backend needs Debian's libllvm19: scripts/install-deps.sh --peers). Records Mitsuba's version
# per case in tests/mitsuba/refs/refs.json. Arguments go to tests/mitsuba/make_refs.py:
#   scripts/mitsuba-refs.sh                      every pass case of tests/mitsuba/cases.txt
#   scripts/mitsuba-refs.sh --case env-lit       one case (repeatable)
#   scripts/mitsuba-refs.sh --spp 65536          more samples (default 16384)
set -euo pipefail
cd "$(dirname "$0")/.."
venv=${TIDE_MITSUBA_VENV:-.venv}
if [[ ! -x $venv/bin/python ]]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet mitsuba numpy
fi
exec "$venv/bin/python" tests/mitsuba/make_refs.py "$@"
