#!/usr/bin/env bash
# --memory MB: the path pool fits the budget beside the scene and the film, and the render
# reports bytes per path and the total; budgets that cannot fit give one-line errors with the
# sizes. Usage: cli_memory.sh path/to/tide
set -u
source "$(dirname "$0")/cli_lib.sh"

# 512x512: the film alone is 16 MiB.
expect_error "film beyond the budget" \
    "--memory 1.0 MiB is too small: scene .* \+ film 16.0 MiB \+ [0-9]+ bytes per path x at least 1024 paths needs 16.[0-9] MiB" \
    render cornell --spp 1 --memory 1
expect_error "--paths beyond the budget" \
    "--paths 100000 does not fit --memory 4.0 MiB: .*[0-9]+ bytes per path leaves room for [0-9]+ paths" \
    render cornell --spp 1 --width 64 --height 64 --memory 4 --paths 100000
expect_error "budget beyond the device" "exceeds the device's" \
    render cornell --spp 1 --memory 100000000

# 1 MiB at 64x64 (film 256 KiB): the pool takes the rest, and the sizes add up to the budget.
"$tide" render cornell --spp 4 --width 64 --height 64 --max-depth 3 --memory 1 >"$tmp/out" 2>&1 ||
    { echo "FAIL: render within 1 MiB"; cat "$tmp/out"; fail=1; }
line=$(grep "paths in flight" "$tmp/out")
echo "     $line"
python3 - "$line" <<'PY' || fail=1
import re, sys
m = re.search(r"paths in flight: (\d+) \((\d+) bytes per path: .*total ([\d.]+) (KiB|MiB)", sys.argv[1])
assert m, "no paths / bytes per path / total in the report"
# Just under 1 MiB prints as 1.0 MiB.
paths, per_path = int(m[1]), int(m[2])
total_kib = float(m[3]) * (1024.0 if m[4] == "MiB" else 1.0)
assert 1024 <= paths and total_kib <= 1024.0, (paths, total_kib)
assert (paths + 1) * per_path + 256 * 1024 > 1024 * 1024 - 64 * 1024, "the pool should fill the budget"
print(f"ok   1 MiB budget: {paths} paths x {per_path} bytes, total {total_kib} KiB")
PY
exit $fail
