#!/usr/bin/env bash
# The README's list of Mitsuba plugins is exactly what `tide plugins` prints from the loader's
# table (host/scene/mitsuba_plugins.cpp). Usage: readme_plugins.sh TIDE README
set -euo pipefail
tide=$1
readme=$2
begin='<!-- tide plugins: begin -->'
end='<!-- tide plugins: end -->'
grep -qxF "$begin" "$readme" && grep -qxF "$end" "$readme" ||
    { echo "FAIL: $readme lacks the lines $begin and $end"; exit 1; }
if ! diff <(sed -n "/^$begin\$/,/^$end\$/p" "$readme" | sed '1d;$d') <("$tide" plugins); then
    echo "FAIL: the README's plugin list differs from 'tide plugins' (above: < README, > tide);"
    echo "regenerate it: scripts/update-readme-plugins.sh"
    exit 1
fi
echo "the README lists the plugin table"
