#!/usr/bin/env bash
# Rewrites the README's list of Mitsuba plugins from `tide plugins` (the loader's table).
# Usage: scripts/update-readme-plugins.sh [TIDE (build/tide)]
set -euo pipefail
cd "$(dirname "$0")/.."
tide=${1:-build/tide}
list=$("$tide" plugins)
python3 - "$list" <<'PY'
import sys
begin, end = "<!-- tide plugins: begin -->", "<!-- tide plugins: end -->"
text = open("README.md").read()
head, rest = text.split(begin + "\n", 1)
_, tail = rest.split(end + "\n", 1)
open("README.md.tmp", "w").write(head + begin + "\n" + sys.argv[1] + "\n" + end + "\n" + tail)
PY
mv README.md.tmp README.md
